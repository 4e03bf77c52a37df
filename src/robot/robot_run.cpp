#include "robot/robot_run.hpp"

#include <algorithm>
#include <chrono>

#include "robot/sim_robot.hpp"

namespace mnemo::robot {

namespace {

// Passes the transport's log on before the face's sinks hear of what the robot went through.
class LogSink : public RunSink {
 public:
  LogSink(Robot& robot, const std::function<void(const std::string&)>& log) : robot_(robot), log_(log) {}
  void on_start(const Run&, double, const RunEvents&) override { flush(); }
  void on_step(const Run&, const RunStep&) override { flush(); }
  void on_hold(const Run&, double, const std::string&) override { flush(); }
  void on_end(const Run&, double) override { flush(); }
  void flush() {
    for (const std::string& line : robot_.take_log())
      if (log_) log_(line);
  }

 private:
  Robot& robot_;
  const std::function<void(const std::string&)>& log_;
};

}  // namespace

RobotRunSetup robot_run_setup(const RobotConfig& config, Robot& robot, ExecutionModel& model) {
  RobotRunSetup s;
  s.rate = config.rate;
  s.start_where = SourceLocation::whole_file(config.path);
  for (const auto& d : config.durations) model.fast_slow.action_seconds[d.action] = d.seconds;
  for (const auto& [action, done] : model.fast_slow.action_done)
    if (config.sensor(done)) model.fast_slow.reported.push_back(done);
  if (auto* sim_robot = dynamic_cast<SimRobot*>(&robot)) {
    sim::apply_scenario(sim_robot->scenario(), model);
    s.rate = sim_robot->rate();
    s.duration = sim_robot->scenario().duration;
    s.start_where = sim_robot->scenario().start_where;
  }
  return s;
}

double ready_seconds(const RobotConfig& config) { return std::max(5.0, 5 * config.timeout_s); }

std::optional<std::string> wait_for_robot(Robot& robot, const RobotConfig& config, const std::atomic<bool>* stop,
                                          const std::function<void(const std::string&)>& waiting) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(ready_seconds(config));
  std::optional<std::string> missing, told;
  for (;;) {
    if (stop && stop->load()) return std::nullopt;
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    // Slices of a fifth of a second: a stop request (a deleted run, Ctrl-C) is seen that soon.
    missing = robot.wait_ready(std::clamp(left, 0.0, 0.2));
    if (!missing || left <= 0.2) return missing;
    if (missing != told && waiting) waiting(*missing);
    told = missing;
  }
}

DriveEnd drive_robot(Run& run, Robot& robot, const SourceLocation& start_where, DriveOptions options,
                     const std::function<void(const std::string&)>& log) {
  LogSink log_sink(robot, log);
  options.sinks.insert(options.sinks.begin(), &log_sink);
  auto face_tick = std::move(options.before_tick);
  options.before_tick = [&](double t) {
    robot.before_tick(t);
    if (face_tick) face_tick(t);
  };
  auto face_hold = std::move(options.hold);
  bool face_held = false;
  options.hold = [&](double t) -> std::optional<std::string> {
    if (auto why = robot.hold(t)) return why;
    std::optional<std::string> why = face_hold ? face_hold(t) : std::nullopt;
    if (why && !face_held) robot.stop();  // the executor halts a moving robot only; stop it whatever it does
    face_held = why.has_value();
    return why;
  };
  DriveEnd end = DriveEnd::Stopped;
  try {
    end = drive(run, start_where, options);
  } catch (...) {
    robot.shutdown();
    log_sink.flush();
    throw;
  }
  robot.shutdown();
  log_sink.flush();
  return end;
}

}  // namespace mnemo::robot
