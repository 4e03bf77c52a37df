// A live run for the studio's page: the one run loop (exec/run.hpp) over the task's controller,
// explicit (ExplicitStrategy) or symbolic (studio/symbolic_child.hpp: in a child process), the simulated robot (sim/robot.hpp) and sensors played by the page
// (sim/manual_sensors.hpp) or by a scenario file (sim/scenario.hpp), on a thread of its own.
//
// Phases: the run is created "synthesizing" and its thread first waits for the synthesis child
// (so that no server thread ever does), then builds the run and is "running"; a failed synthesis,
// an unrealizable task or a start the controller has no state for make it "failed", with the
// error the request would have had. end() kills a synthesis child still running. Subscribers hear
// each change in a "status" message (studio-api.md).
//
// Pacing: every 50 ms of wall time the run advances `speed` ticks of 1/20 s (so x1 is real time
// and x50 is 2.5 s of run time per 50 ms), then sends ONE "step" message with the last tick's row
// and every event of the batch: 20 updates a second at any speed. Commands from the page (pulse,
// set, speed, pause, resume, step, restart, stay_there) queue up and are applied at the start of
// the next period, on the run's thread, so the run's objects are never shared between threads;
// downloads take the same lock the ticks hold. The run keeps every tick for the downloads; at
// sim::kMaxTicks (or at a scenario's duration) it pauses with an "end" message until restarted.
//
// With a robot (ROBOT.json, robot/make_robot.hpp) the handlers are the robot's and the run is the
// robot loop of `mnemo run` (robot/robot_run.hpp: wait for the robot, drive on the wall clock at
// its rate, hold, shut down however it ends), on the same thread; studio/live_run_robot.cpp.
#pragma once

#include <nlohmann/json.hpp>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "automaton/controller.hpp"
#include "automaton/strategy.hpp"
#include "automaton/symbolic_controller.hpp"
#include "english/compile.hpp"
#include "exec/handlers.hpp"
#include "sim/scenario.hpp"
#include "studio/api_error.hpp"
#include "studio/child_job.hpp"
#include "synth/strategy_kind.hpp"

namespace mnemo::robot {
struct RobotConfig;
}

namespace mnemo::studio {

// A compiled task and its controller, explicit or symbolic (exactly one): what a run starts from.
struct RunPlan {
  english::CompiledTask task;
  std::optional<Controller> controller;
  std::optional<SymbolicController> symbolic;
  std::string note;  // why the controller is symbolic when the request did not ask ("" otherwise)
  StrategyKind strategy = StrategyKind::Eager;  // standard: started moves are not kept (as simulate)
};
// Compiles the task (with or without its stay-there conditions) and synthesizes it in a child
// process held in `child` (so that it can be killed); throws InputError or ApiError (unrealizable,
// failed, cancelled).
using PlanMaker = std::function<std::shared_ptr<const RunPlan>(bool stay_there, ChildSlot& child)>;

struct LiveRunOptions {
  int speed = 1;               // 1..50
  double pulse_seconds = 0.2;  // a pulse's length when the page gives none
  bool stay_there = true;
  std::optional<sim::Scenario> scenario;  // its sensors, start and duration
  std::optional<std::string> start_region;
  std::optional<Pose> start_point;
  std::size_t controller_memory_bytes = std::size_t{8} << 30;  // a symbolic controller's child
  // The robot the run drives (its sensors, pose and motion) instead of the simulated point; its
  // path is the task folder's. With it, a broken assumption ends the run unless !stop_on_violation.
  std::shared_ptr<const robot::RobotConfig> robot;
  std::string robot_file;  // its path as the request gave it
  bool stop_on_violation = true;
};

struct Download {
  std::string content_type, text;
};

class LiveRun {
 public:
  enum class Phase { Synthesizing, Running, Failed };

  // Starts the thread at once: it makes the plan, builds the first run and runs it.
  LiveRun(std::string id, PlanMaker maker, LiveRunOptions options);
  ~LiveRun();  // ends the thread
  LiveRun(const LiveRun&) = delete;
  LiveRun& operator=(const LiveRun&) = delete;

  Phase phase() const;
  // {"run", "state", "robot" (ROBOT.json's path, or null for the built-in simulator)} and, running,
  // {"columns", "sensors", "actions", "memory", "controller" ("explicit" or "symbolic"), "note",
  // "strategy"}; failed, {"status", "error"} (the HTTP status and error object of api_error.hpp).
  nlohmann::json describe() const;
  // `send` gets every message from now on (it must not block: the server queues it); a "status"
  // message and the latest "step" come at once.
  int subscribe(std::function<void(const std::string&)> send);
  void unsubscribe(int subscriber);
  // A message of the page; returns an {"type":"error","message"} text when it is malformed or
  // names an unknown sensor (nothing is queued then).
  std::optional<std::string> command(const std::string& text);
  // trace.jsonl, summary.json, map.svg, timeline.svg of the run so far; ApiError 404 otherwise.
  Download download(const std::string& file) const;
  // Sends {"type":"end","reason"} and stops the thread.
  void end(const std::string& reason);

 private:
  struct World;
  class RobotSink;
  std::unique_ptr<World> build(std::shared_ptr<const RunPlan> plan) const;
  // The synthesizing phase; false when the run failed (or was ended meanwhile).
  bool prepare();
  nlohmann::json describe_locked() const;
  void loop();
  void robot_loop();  // instead of loop() with a robot
  void apply_on_robot(const nlohmann::json& command);
  void set_robot_status(const std::string& waiting, const std::string& holding);
  // The "step" message of the last tick with the events pending since the last one (which it
  // takes); "" before the first tick.
  static std::string step_message(World& w);
  void apply(const nlohmann::json& command);
  // restart / stay_there: a new World from the plan (recompiled when stay_there changes); throws
  // InputError (no state for the start) or what the synthesis throws.
  void rebuild(const nlohmann::json& command);
  void tick_batch(int ticks);
  void broadcast(const std::string& message);
  // With `described`, the run's description too ("run": describe()), for a page that starts drawing.
  std::string status_message(bool described = false) const;

  const std::string id_;
  PlanMaker maker_;
  LiveRunOptions options_;

  mutable std::mutex world_mutex_;  // the run's objects: ticks, restarts, downloads
  std::unique_ptr<World> world_;    // once running
  Phase phase_ = Phase::Synthesizing;
  ErrorAnswer failure_;             // once failed
  ChildSlot child_;                 // the synthesis child the thread waits for

  std::mutex command_mutex_;
  std::condition_variable wake_;
  std::deque<nlohmann::json> commands_;
  bool ending_ = false;
  std::string end_reason_;

  mutable std::mutex subscriber_mutex_;
  std::map<int, std::function<void(const std::string&)>> subscribers_;
  int next_subscriber_ = 1;
  std::string last_step_;

  std::atomic<int> speed_{1};
  std::atomic<bool> paused_{false};
  // With a robot: the drive's stop flag (set by end(), a restart, a broken assumption), the restart
  // asked for, what the robot is waited for or held by, and whether the run is over.
  std::atomic<bool> drive_stop_{false};
  std::optional<nlohmann::json> restart_;  // the run's thread only
  mutable std::mutex robot_status_mutex_;
  std::string waiting_, holding_;
  std::atomic<bool> over_{false};
  std::thread thread_;
};

}  // namespace mnemo::studio
