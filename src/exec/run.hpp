// One run of a controller as a hybrid controller: the one execution path of every face.
//
// A Run is a controller (any Strategy: explicit or symbolic), the executor (exec/executor.hpp) over
// the robot's four handlers (exec/handlers.hpp), and, when a specification is given, the runtime
// monitor (exec/monitor.hpp). It is stepped by a driver: drive() below ticks it on a simulated or a
// wall clock for `mnemo simulate` and `mnemo run`; the studio steps it by hand (pause, single step,
// speed). Each tick yields a RunStep: the trace row and what changed (memory propositions, actions,
// goals reached, violations, the assumptions the readings break). Sinks turn steps into records and
// files (RunRecorder, exec/run_recorder.hpp, for the summary and pictures; sim::TraceStream for
// trace.jsonl as it goes).
//
// What the robot is (simulated point, rosbridge, a JSON-lines child process) is the handlers'
// business; nothing here knows about faces, transports or files.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "automaton/strategy.hpp"
#include "exec/completion.hpp"
#include "exec/executor.hpp"
#include "exec/monitor.hpp"
#include "gr1/spec.hpp"

namespace mnemo {

struct PropositionChange {  // of a memory proposition, or an action
  double time = 0;
  std::string name;
  bool value = false;
  Pose pose;
  int region = -1;  // where the robot was
};

struct GoalReached {
  double time = 0;
  int goal = -1;
  std::string text;
};

// What changed at the start or in one tick.
struct RunEvents {
  std::vector<PropositionChange> memory_changes, action_changes;
  std::vector<GoalReached> goals;        // system livenesses that became true
  std::optional<Violation> violation;    // of the system's safety, by the runtime monitor
  // On the first tick of a stretch in which no move accepts the readings: the environment safety
  // assumptions the readings break (with a specification), and the warning saying what was read.
  std::vector<BrokenAssumption> broken;
  std::string warning;
};

// One tick, as the trace shows it. `values` holds every proposition by controller column: the
// sensors as read this tick, the outputs of the current state.
struct TraceRow {
  double time = 0;
  Pose pose;
  int region = -1;         // where the robot is (index into the map the model's regions name)
  int state = -1;          // the current controller state
  int chosen = -1;         // the successor being executed toward (-1: none)
  int target_region = -1;
  std::vector<bool> values;
  // Where the robot stands still in a state that waits for an environment liveness (the strategy's
  // c-step, automaton/strategy.hpp waits_for): "waiting for call (line 24) in pharmacy"; else "".
  std::string waiting;
};

struct RunStep {
  TraceRow row;
  TickReport tick;
  // The committed step's two states have the same valuation: only the goal being pursued moved on.
  bool goal_only = false;
  RunEvents events;
};

class Run {
 public:
  // `spec` (may be null) enables the monitor and the goals; its propositions must be columns of the
  // strategy. Throws std::invalid_argument when the model or the spec names a missing column.
  Run(Strategy& strategy, const ExecutionModel& model, RobotHandlers handlers, const Gr1Spec* spec = nullptr);

  // Finds the start state and sets the initial actions. Throws InputError at `where` when no state
  // of the controller matches the robot's start.
  RunEvents start(const SourceLocation& where, double time = 0);
  RunStep tick(double time);
  // Stops the robot and drops a choice not yet arrived; the controller state (memory) is kept.
  void halt() { exec_.halt(); }

  const std::vector<std::string>& columns() const { return strategy_.variables(); }
  const Executor& executor() const { return exec_; }
  const Strategy& strategy() const { return strategy_; }
  const ExecutionModel& model() const { return model_; }
  std::size_t num_goals() const { return monitor_ ? monitor_->num_goals() : 0; }
  std::string goal_text(std::size_t goal) const { return monitor_ ? monitor_->goal_text(goal) : std::string(); }
  Pose pose() const { return pose_.pose(); }
  int region() const { return pose_.region(); }

 private:
  class RecordingActuators : public ActuatorHandler {
   public:
    explicit RecordingActuators(ActuatorHandler& inner) : inner_(inner) {}
    void set(const std::string& action, bool value) override;
    std::vector<std::pair<std::string, bool>> sent;
    CompletionSensors* completions = nullptr;  // told every command (fast-slow)

   private:
    ActuatorHandler& inner_;
  };

  void note_changes(int from, int to, double time, RunEvents& events);

  Strategy& strategy_;
  ExecutionModel model_;
  PoseHandler& pose_;
  RecordingActuators actuators_;
  std::unique_ptr<CompletionSensors> completions_;  // fast-slow: the completions, sensed here
  Executor exec_;
  std::optional<RuntimeMonitor> monitor_;
  std::vector<bool> goal_active_;
  bool stuck_ = false;
  std::vector<std::string> env_liveness_;  // "call (line 24)", by index; empty without a spec
};

// Receives a run's steps, in order.
class RunSink {
 public:
  virtual ~RunSink() = default;
  virtual void on_start(const Run&, double /*time*/, const RunEvents&) {}
  virtual void on_step(const Run&, const RunStep&) = 0;
  // The driver holds the run back (`DriveOptions::hold`) from `time` on, for `reason`; called again
  // only when the reason changes. The next on_step ends the hold.
  virtual void on_hold(const Run&, double /*time*/, const std::string& /*reason*/) {}
  virtual void on_end(const Run&, double /*time*/) {}
};

struct DriveOptions {
  double rate = 20;        // ticks a second (LTLMoP's 20 Hz)
  double duration = 0;     // seconds of run time; 0: until `stop`
  bool wall_clock = false;  // sleep so that run time follows the wall clock (divided by time_scale)
  double time_scale = 1;
  const std::atomic<bool>* stop = nullptr;  // set from elsewhere (a signal handler) to end the run
  // Called before the start and before each tick with the run time (a scenario's sensors advance).
  std::function<void(double time)> before_tick;
  // A reason not to tick now (a stale pose, a lost link): the robot is halted once, the controller
  // keeps its state, and the driver waits, asking again each tick.
  std::function<std::optional<std::string>(double time)> hold;
  std::vector<RunSink*> sinks;
};

enum class DriveEnd { Duration, Stopped };

// Starts the run (InputError as Run::start) and ticks it at `rate` until `duration` or `stop`.
// Ticks at times k / rate for k = 0, 1, ... up to floor(duration * rate).
DriveEnd drive(Run& run, const SourceLocation& start_where, const DriveOptions& options);

}  // namespace mnemo
