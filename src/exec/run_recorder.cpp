#include "exec/run_recorder.hpp"

#include <cmath>

namespace mnemo {

void RunRecorder::keep(const RunEvents& events) {
  auto& r = result;
  r.action_changes.insert(r.action_changes.end(), events.action_changes.begin(), events.action_changes.end());
  r.memory_changes.insert(r.memory_changes.end(), events.memory_changes.begin(), events.memory_changes.end());
  r.goals.insert(r.goals.end(), events.goals.begin(), events.goals.end());
  if (events.violation) r.violations.push_back(*events.violation);
  if (!events.warning.empty()) r.warnings.push_back(events.warning);
}

void RunRecorder::on_start(const Run& run, double, const RunEvents& events) {
  result.columns = run.columns();
  result.model = run.model();
  result.num_goals = run.num_goals();
  result.distance = 0;
  last_pose_ = run.pose();
  keep(events);
}

void RunRecorder::on_step(const Run&, const RunStep& step) {
  keep(step.events);
  if (step.tick.rechose) ++result.rechoices_during_motion;
  if (step.tick.committed) result.commits.push_back({step.row.time, step.tick.from, step.tick.to, step.goal_only});
  result.trace.push_back(step.row);
  result.distance += std::hypot(step.row.pose.x - last_pose_.x, step.row.pose.y - last_pose_.y);
  last_pose_ = step.row.pose;
}

void RunRecorder::on_hold(const Run&, double time, const std::string& reason) {
  result.warnings.push_back("t=" + std::to_string(time) + ": held: " + reason);
}

}  // namespace mnemo
