#include "exec/executor.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mnemo {

Executor::Executor(const Controller& controller, const ExecutionModel& model, RobotHandlers handlers)
    : controller_(controller), model_(model, controller), handlers_(handlers),
      readings_(controller.variables.size(), false) {
  // A malformed controller (from a hand-edited .aut, say) must fail here, not index out of range later.
  const int n = static_cast<int>(controller.states.size());
  for (const auto& st : controller.states) {
    if (st.valuation.size() != controller.variables.size())
      throw std::invalid_argument("a controller state has " + std::to_string(st.valuation.size()) + " values for " +
                                  std::to_string(controller.variables.size()) + " columns");
    for (int succ : st.successors)
      if (succ < 0 || succ >= n) throw std::invalid_argument("a controller state has a successor out of range");
  }
}

int Executor::current_region() const {
  return current_ < 0 ? -1 : model_.region(controller_.states[static_cast<std::size_t>(current_)].valuation);
}

void Executor::read_sensors() {
  for (int s : model_.sensors)
    readings_[static_cast<std::size_t>(s)] = handlers_.sensors.read(controller_.variables[static_cast<std::size_t>(s)]);
}

void Executor::start(const SourceLocation& where) {
  read_sensors();
  const int region = handlers_.pose.region();
  std::vector<std::pair<int, bool>> fixed;  // column, value the start state must have
  for (int s : model_.sensors) fixed.emplace_back(s, readings_[static_cast<std::size_t>(s)]);
  for (auto fixed_action : model_.initial_actions) fixed.push_back(fixed_action);
  auto matches = [&](int state) {
    const auto& v = controller_.states[static_cast<std::size_t>(state)].valuation;
    if (model_.region(v) != region) return false;
    for (auto [col, value] : fixed)
      if (v[static_cast<std::size_t>(col)] != value) return false;
    return true;
  };
  std::vector<int> order = controller_.initial;
  for (int s = 0; s < static_cast<int>(controller_.states.size()); ++s)
    if (std::find(controller_.initial.begin(), controller_.initial.end(), s) == controller_.initial.end()) order.push_back(s);
  int found = -1;
  for (int s : order) {
    if (!matches(s)) continue;
    const auto& v = controller_.states[static_cast<std::size_t>(s)].valuation;
    const bool fresh = std::none_of(model_.memory.begin(), model_.memory.end(),
                                    [&](int m) { return v[static_cast<std::size_t>(m)]; });
    if (found < 0) found = s;
    if (fresh) {
      found = s;
      break;
    }
  }
  if (found < 0) {
    std::string reads;
    for (auto [col, value] : fixed)
      reads += (reads.empty() ? "" : ", ") + controller_.variables[static_cast<std::size_t>(col)] + "=" + (value ? "1" : "0");
    std::vector<std::string> notes = {"the robot starts in region '" + model_.region_name(region) + "'" +
                                      (reads.empty() ? "" : " and reads " + reads)};
    notes.push_back("expected a start where the controller has a state with that region, those sensor readings "
                    "and the initial actions");
    throw InputError(where, "no state of the controller matches the robot's start", notes);
  }
  current_ = found;
  const auto& v = controller_.states[static_cast<std::size_t>(current_)].valuation;
  for (int a : model_.actions)
    handlers_.actuators.set(controller_.variables[static_cast<std::size_t>(a)], v[static_cast<std::size_t>(a)]);
}

std::vector<int> Executor::candidates() const {
  std::vector<int> out;
  for (int succ : controller_.states[static_cast<std::size_t>(current_)].successors) {
    const auto& v = controller_.states[static_cast<std::size_t>(succ)].valuation;
    bool ok = std::all_of(model_.sensors.begin(), model_.sensors.end(), [&](int s) {
      return v[static_cast<std::size_t>(s)] == readings_[static_cast<std::size_t>(s)];
    });
    if (ok && std::find(out.begin(), out.end(), succ) == out.end()) out.push_back(succ);
  }
  return out;
}

TickReport Executor::tick() {
  if (current_ < 0) throw std::logic_error("Executor::tick before start");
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
    next_ = cands.front();
    report.rechose = pending >= 0 && next_ != pending;
    next_region_ = model_.region(controller_.states[static_cast<std::size_t>(next_)].valuation);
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

void Executor::commit() {
  const auto& old_v = controller_.states[static_cast<std::size_t>(current_)].valuation;
  const auto& new_v = controller_.states[static_cast<std::size_t>(next_)].valuation;
  for (int a : model_.actions)
    if (old_v[static_cast<std::size_t>(a)] != new_v[static_cast<std::size_t>(a)])
      handlers_.actuators.set(controller_.variables[static_cast<std::size_t>(a)], new_v[static_cast<std::size_t>(a)]);
  current_ = next_;
  last_candidates_.clear();  // LTLMoP: the next tick always chooses afresh
}

}  // namespace mnemo
