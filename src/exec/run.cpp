#include "exec/run.hpp"

#include <chrono>
#include <cmath>
#include <thread>

namespace mnemo {

void Run::RecordingActuators::set(const std::string& action, bool value) {
  inner_.set(action, value);
  sent.emplace_back(action, value);
  if (completions) completions->commanded(action, value);
}

Run::Run(Strategy& strategy, const ExecutionModel& model, RobotHandlers handlers, const Gr1Spec* spec)
    : strategy_(strategy), model_(model), pose_(handlers.pose), actuators_(handlers.actuators),
      completions_(model.fast_slow.enabled ? std::make_unique<CompletionSensors>(handlers.sensors, handlers.pose, model)
                                           : nullptr),
      exec_(strategy, model_,
            {completions_ ? *completions_ : handlers.sensors, actuators_, handlers.pose, handlers.motion}) {
  actuators_.completions = completions_.get();
  if (spec) monitor_.emplace(*spec, strategy);
  goal_active_.assign(num_goals(), false);
  if (spec)
    for (const Requirement& r : (*spec)[Part::EnvLiveness])
      env_liveness_.push_back(to_infix(r.formula, spec->names()) +
                              (r.where.line > 0 ? " (line " + std::to_string(r.where.line) + ")" : std::string()));
}

void Run::note_changes(int from, int to, double time, RunEvents& events) {
  const Pose where = pose_.pose();
  const int region = pose_.region();
  for (const auto& [name, value] : actuators_.sent) events.action_changes.push_back({time, name, value, where, region});
  actuators_.sent.clear();
  const auto& after = strategy_.valuation(to);
  for (int m : exec_.model().memory) {
    const auto c = static_cast<std::size_t>(m);
    const bool before = from >= 0 && strategy_.valuation(from)[c];
    if (before != after[c]) events.memory_changes.push_back({time, strategy_.variables()[c], after[c], where, region});
  }
  if (!monitor_) return;
  std::vector<bool> now(num_goals(), false);
  for (int g : monitor_->goals_satisfied(from, to)) now[static_cast<std::size_t>(g)] = true;
  for (std::size_t g = 0; g < now.size(); ++g)
    if (now[g] && !goal_active_[g]) events.goals.push_back({time, static_cast<int>(g), monitor_->goal_text(g)});
  goal_active_ = now;
  events.violation = from < 0 ? monitor_->check_start(to, time) : monitor_->check_step(from, to, time);
}

RunEvents Run::start(const SourceLocation& where, double time) {
  if (completions_) completions_->set_time(time);
  exec_.start(where);
  RunEvents events;
  note_changes(-1, exec_.current_state(), time, events);
  return events;
}

RunStep Run::tick(double time) {
  RunStep step;
  if (completions_) completions_->set_time(time);
  step.tick = exec_.tick();
  const ResolvedModel& cols = exec_.model();
  if (step.tick.stuck && !stuck_) {
    std::string reads;
    for (int s : cols.sensors)
      reads += " " + strategy_.variables()[static_cast<std::size_t>(s)] + "=" +
               (exec_.readings()[static_cast<std::size_t>(s)] ? "1" : "0");
    if (monitor_) step.events.broken = monitor_->broken_assumptions(exec_.current_state(), exec_.readings());
    std::string breaks;
    for (const auto& b : step.events.broken)
      breaks += (breaks.empty() ? "; they break " : ", ") +
                (b.where.line > 0 ? b.where.file + ":" + std::to_string(b.where.line) + ": " : std::string()) +
                b.requirement;
    step.events.warning = "t=" + std::to_string(time) + ": no successor of state " + std::to_string(exec_.current_state()) +
                          " accepts the readings" + reads + " (the environment broke its assumptions" + breaks +
                          "); waiting";
  }
  stuck_ = step.tick.stuck;
  if (step.tick.committed) {
    step.goal_only = strategy_.valuation(step.tick.from) == strategy_.valuation(step.tick.to);
    note_changes(step.tick.from, step.tick.to, time, step.events);
  }
  TraceRow& row = step.row;
  row.time = time;
  row.pose = pose_.pose();
  row.region = pose_.region();
  row.state = exec_.current_state();
  row.chosen = exec_.chosen_state();
  row.target_region = exec_.target_region();
  row.values = strategy_.valuation(row.state);
  for (int s : cols.sensors) row.values[static_cast<std::size_t>(s)] = exec_.readings()[static_cast<std::size_t>(s)];
  const int waits = strategy_.waits_for(row.state);
  if (waits >= 0 && !step.tick.stuck && (row.target_region < 0 || row.target_region == row.region)) {
    const auto i = static_cast<std::size_t>(waits);
    row.waiting = "waiting for " + (i < env_liveness_.size() ? env_liveness_[i] : "environment liveness " + std::to_string(i)) +
                  " in " + cols.region_name(row.region);
  }
  return step;
}

DriveEnd drive(Run& run, const SourceLocation& start_where, const DriveOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double scale = options.time_scale > 0 ? options.time_scale : 1;
  auto stopped = [&] { return options.stop && options.stop->load(); };
  auto wait_for = [&](double t) {
    if (!options.wall_clock) return;
    const auto until = wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(t / scale));
    // Short sleeps, so that a stop request is seen within a tenth of a second even at slow rates.
    while (!stopped() && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_until(std::min(until, std::chrono::steady_clock::now() + std::chrono::milliseconds(100)));
  };
  if (options.before_tick) options.before_tick(0);
  RunEvents first = run.start(start_where, 0);
  for (RunSink* sink : options.sinks) sink->on_start(run, 0, first);

  const long long last = options.duration > 0
                             ? static_cast<long long>(std::floor(options.duration * options.rate + 1e-9))
                             : -1;
  double t = 0;
  std::optional<std::string> held;  // the reason of the hold in force
  DriveEnd end = DriveEnd::Duration;
  for (long long k = 0; last < 0 || k <= last; ++k) {
    t = static_cast<double>(k) / options.rate;
    wait_for(t);
    if (stopped()) {
      end = DriveEnd::Stopped;
      break;
    }
    if (options.before_tick) options.before_tick(t);
    if (options.hold) {
      if (auto reason = options.hold(t)) {
        if (!held) run.halt();
        if (held != reason)
          for (RunSink* sink : options.sinks) sink->on_hold(run, t, *reason);
        held = reason;
        continue;
      }
    }
    held.reset();
    RunStep step = run.tick(t);
    for (RunSink* sink : options.sinks) sink->on_step(run, step);
  }
  for (RunSink* sink : options.sinks) sink->on_end(run, t);
  return end;
}

}  // namespace mnemo
