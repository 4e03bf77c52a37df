#include "exec/executor.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mnemo {

Executor::Executor(Strategy& strategy, const ExecutionModel& model, RobotHandlers handlers)
    : strategy_(strategy), model_(model, strategy.variables(), strategy.num_inputs()), handlers_(handlers),
      readings_(strategy.variables().size(), false) {}

int Executor::current_region() const { return current_ < 0 ? -1 : model_.region(valuation(current_)); }

void Executor::read_sensors() {
  for (int s : model_.sensors)
    readings_[static_cast<std::size_t>(s)] = handlers_.sensors.read(strategy_.variables()[static_cast<std::size_t>(s)]);
}

void Executor::start(const SourceLocation& where) {
  read_sensors();
  const int region = handlers_.pose.region();
  std::vector<std::pair<int, bool>> fixed;  // column, value the start state must have
  for (int s : model_.sensors) fixed.emplace_back(s, readings_[static_cast<std::size_t>(s)]);
  for (auto fixed_action : model_.initial_actions) fixed.push_back(fixed_action);
  std::optional<int> found;
  if (auto code = model_.region_code(region)) {
    std::vector<std::pair<int, bool>> with_region = fixed;
    with_region.insert(with_region.end(), code->begin(), code->end());
    found = strategy_.start(with_region, model_.memory);
  }
  if (!found) {
    std::string reads;
    for (auto [col, value] : fixed)
      reads += (reads.empty() ? "" : ", ") + strategy_.variables()[static_cast<std::size_t>(col)] + "=" + (value ? "1" : "0");
    std::vector<std::string> notes = {"the robot starts in region '" + model_.region_name(region) + "'" +
                                      (reads.empty() ? "" : " and reads " + reads)};
    notes.push_back("expected a start where the controller has a state with that region, those sensor readings "
                    "and the initial actions");
    throw InputError(where, "no state of the controller matches the robot's start", notes);
  }
  current_ = *found;
  const auto& v = valuation(current_);
  for (int a : model_.actions)
    handlers_.actuators.set(strategy_.variables()[static_cast<std::size_t>(a)], v[static_cast<std::size_t>(a)]);
}

std::vector<int> Executor::candidates() const { return strategy_.moves(current_, readings_); }

TickReport Executor::tick() {
  if (current_ < 0) throw std::logic_error("Executor::tick before start");
  if (model_.fast_slow) return tick_fast_slow();
  TickReport report;
  read_sensors();
  std::vector<int> cands = candidates();
  if (cands.empty()) {
    report.stuck = true;  // LTLMoP logs and waits for readings the controller knows
    return report;
  }
  if (cands != last_candidates_) {
    const int pending = next_ >= 0 && next_ != current_ && !arrived_ ? next_ : -1;
    last_candidates_ = cands;
    if (cands.size() > 1) std::erase(cands, current_);
    const int kept = pending >= 0 && model_.keep_started_moves ? same_outputs(cands, pending) : -1;
    next_ = kept >= 0 ? kept : cands.front();
    report.rechose = pending >= 0 && kept < 0 && next_ != pending;
    next_region_ = model_.region(valuation(next_));
    arrived_ = false;
    report.chose = true;
  }
  if (!arrived_) arrived_ = handlers_.motion.goto_region(current_region(), next_region_);
  if (arrived_ && next_ != current_) {
    report.committed = true;
    report.from = current_;
    report.to = next_;
    commit();
  }
  return report;
}

int Executor::same_outputs(const std::vector<int>& cands, int pending) const {
  const auto& want = valuation(pending);
  const auto from = static_cast<std::ptrdiff_t>(strategy_.num_inputs());
  for (int c : cands) {
    const auto& v = valuation(c);
    if (std::equal(v.begin() + from, v.end(), want.begin() + from, want.end())) return c;
  }
  return -1;
}

void Executor::halt() {
  if (current_ < 0) return;
  const int here = current_region();
  handlers_.motion.goto_region(here, here);  // from == to stops the robot
  next_ = -1;
  next_region_ = -1;
  arrived_ = false;
  last_candidates_.clear();
}

void Executor::commit() {
  const auto& old_v = valuation(current_);
  const auto& new_v = valuation(next_);
  for (int a : model_.actions)
    if (old_v[static_cast<std::size_t>(a)] != new_v[static_cast<std::size_t>(a)])
      handlers_.actuators.set(strategy_.variables()[static_cast<std::size_t>(a)], new_v[static_cast<std::size_t>(a)]);
  current_ = next_;
  last_candidates_.clear();  // LTLMoP: the next tick always chooses afresh
}

}  // namespace mnemo
