// A live run on a robot (LiveRunOptions::robot): the robot loop of `mnemo run` (robot/robot_run.hpp)
// on the run's thread, its steps, holds and log lines sent to the page.
//
// The run first waits for the robot (status "waiting": what is missing) within the bound
// `mnemo run` uses, then drives it on the wall clock at ROBOT.json's rate from where the robot is.
// The page's commands are applied before each tick: pause holds the run with the robot stopped,
// resume goes on, restart and stay_there end the drive (the robot shut down), rebuild the run (a
// new link to the robot) and wait again. However the drive ends (end(), a restart, a broken
// assumption with stop_on_violation, an error) the robot is shut down: stopped, every action at
// its safe value.
#include <chrono>

#include <fmt/format.h>

#include "studio/live_run.hpp"
#include "studio/live_world.hpp"

namespace mnemo::studio {

using nlohmann::json;

namespace {

const std::string kPaused = "paused from the page";

json one_event(const char* kind, double time, const std::string& text) {
  return json{{"type", "events"}, {"t", time},
              {"events", json::array({{{"kind", kind}, {"name", ""}, {"value", true}, {"t", time}, {"text", text}}})}};
}

}  // namespace

// Records the run as the downloads need it and sends the page a step at most every 50 ms (the
// events of the ticks between go with it), holds and log lines at once.
class LiveRun::RobotSink : public RunSink {
 public:
  RobotSink(LiveRun& live, World& world) : live_(live), w_(world) {}

  void on_start(const Run& run, double time, const RunEvents& events) override {
    std::lock_guard lock(live_.world_mutex_);
    w_.recorder.on_start(run, time, events);
    add_events(w_.pending_events, events);
  }
  void on_step(const Run& run, const RunStep& step) override {
    std::string message;
    {
      std::lock_guard lock(live_.world_mutex_);
      w_.recorder.on_step(run, step);
      add_events(w_.pending_events, step.events);
      w_.time = step.row.time;
      ++w_.ticks;
      w_.last = step;
      const auto now = std::chrono::steady_clock::now();
      if (now - sent_ >= std::chrono::milliseconds(50)) {
        message = step_message(w_);
        sent_ = now;
      }
    }
    if (!message.empty()) send_step(message);
    if (held_) {
      held_ = false;
      live_.set_robot_status("", "");
    }
    if (!step.events.warning.empty() && live_.options_.stop_on_violation) {
      std::string what;
      for (const BrokenAssumption& b : step.events.broken)
        what += (what.empty() ? ": " : "; ") + (b.where.line > 0 ? fmt::format("line {}: ", b.where.line) : "") + b.requirement;
      stopped = fmt::format("t={:.2f}: the environment broke the task's assumptions{}; the robot is stopped", step.row.time, what);
      live_.drive_stop_ = true;
    }
  }
  void on_hold(const Run&, double time, const std::string& reason) override {
    flush();
    held_ = true;
    live_.set_robot_status("", reason == kPaused ? "" : reason);
    if (reason != kPaused) live_.broadcast(one_event("hold", time, "holding: " + reason + "; the robot is stopped").dump());
  }
  void on_end(const Run&, double) override { flush(); }
  void log(const std::string& line) {
    double time = 0;
    {
      std::lock_guard lock(live_.world_mutex_);
      time = w_.time;
    }
    live_.broadcast(one_event("log", time, line).dump());
  }

  std::string stopped;  // why the run stopped itself (a broken assumption), or ""

 private:
  void flush() {  // the last tick, so that the page shows where the robot stopped
    std::string message;
    {
      std::lock_guard lock(live_.world_mutex_);
      message = step_message(w_);
      sent_ = std::chrono::steady_clock::now();
    }
    if (!message.empty()) send_step(message);
  }
  void send_step(const std::string& message) {
    {
      std::lock_guard lock(live_.subscriber_mutex_);
      live_.last_step_ = message;
    }
    live_.broadcast(message);
  }

  LiveRun& live_;
  World& w_;
  std::chrono::steady_clock::time_point sent_{};
  bool held_ = false;
};

void LiveRun::set_robot_status(const std::string& waiting, const std::string& holding) {
  {
    std::lock_guard lock(robot_status_mutex_);
    if (waiting == waiting_ && holding == holding_) return;
    waiting_ = waiting;
    holding_ = holding;
  }
  broadcast(status_message());
}

void LiveRun::apply_on_robot(const json& c) {
  const std::string t = c["type"];
  if (t == "pause") paused_ = true;
  if (t == "resume") paused_ = false;
  if (t == "restart" || t == "stay_there") {
    restart_ = c;
    drive_stop_ = true;
  }
  broadcast(status_message());
}

void LiveRun::robot_loop() {
  const robot::RobotConfig& config = *options_.robot;
  std::string reason;  // why the run ended by itself
  for (;;) {
    World* w = nullptr;
    {
      std::lock_guard lock(world_mutex_);
      w = world_.get();
    }
    set_robot_status("connecting", "");
    auto missing = robot::wait_for_robot(*w->device, config, &drive_stop_,
                                         [&](const std::string& what) { set_robot_status(what, ""); });
    set_robot_status("", "");
    if (missing) {
      w->device->shutdown();
      reason = "the robot is not ready: " + *missing;
      break;
    }
    RobotSink sink(*this, *w);
    DriveOptions o;
    o.rate = w->robot_setup.rate;
    o.duration = w->robot_setup.duration;
    o.wall_clock = true;
    o.time_scale = config.time_scale;  // 1 but for a sim robot whose file says otherwise
    o.stop = &drive_stop_;
    o.before_tick = [&](double) {
      std::deque<json> batch;
      {
        std::lock_guard lock(command_mutex_);
        batch.swap(commands_);
      }
      for (const json& c : batch) apply_on_robot(c);
    };
    o.hold = [&](double) -> std::optional<std::string> {
      if (paused_) return kPaused;
      return std::nullopt;
    };
    o.sinks = {&sink};
    DriveEnd end = DriveEnd::Stopped;
    try {
      end = robot::drive_robot(*w->run, *w->device, w->robot_setup.start_where, o, [&](const std::string& line) { sink.log(line); });
    } catch (const InputError& e) {  // no controller state for where the robot is and what it reads
      broadcast(json{{"type", "error"}, {"message", e.diagnostic().message}, {"rendered", render(e.diagnostic(), "mnemo")}}.dump());
      reason = e.diagnostic().message;
      break;
    } catch (const std::exception& e) {  // a symbolic controller's child that died or hung
      reason = std::string("the controller failed: ") + e.what();
      break;
    }
    if (!sink.stopped.empty()) {
      reason = sink.stopped;
      break;
    }
    if (end == DriveEnd::Duration) {
      reason = "the scenario's duration is over";
      break;
    }
    {
      std::lock_guard lock(command_mutex_);
      if (ending_ || !restart_) break;
      drive_stop_ = false;
    }
    const json c = *restart_;
    restart_.reset();
    try {
      rebuild(c);  // a new link to the robot
    } catch (const InputError& e) {
      broadcast(json{{"type", "error"}, {"message", e.diagnostic().message}, {"rendered", render(e.diagnostic(), "mnemo")}}.dump());
      reason = "the restart failed: " + e.diagnostic().message;
      break;
    } catch (const std::exception& e) {
      broadcast(json{{"type", "error"}, {"message", e.what()}}.dump());
      reason = std::string("the restart failed: ") + e.what();
      break;
    }
    broadcast(status_message());
  }
  {
    std::lock_guard lock(command_mutex_);
    if (ending_) reason = end_reason_;
  }
  over_ = true;
  set_robot_status("", "");
  broadcast(status_message());
  broadcast(json{{"type", "end"}, {"reason", reason}}.dump());
}

}  // namespace mnemo::studio
