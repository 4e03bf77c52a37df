#include "exec/monitor.hpp"

#include <algorithm>
#include <stdexcept>

namespace mnemo {

RuntimeMonitor::RuntimeMonitor(const Gr1Spec& spec, const Strategy& strategy)
    : strategy_(strategy), names_(spec.names()) {
  const auto& columns = strategy.variables();
  for (const auto& v : spec.variables) {
    auto col = std::find(columns.begin(), columns.end(), v.name);
    if (col == columns.end())
      throw std::invalid_argument("the controller has no column for the proposition '" + v.name + "'");
    column_of_.push_back(static_cast<int>(col - columns.begin()));
  }
  auto add = [&](std::vector<Checked>& into, Part part) {
    for (const auto& r : spec[part]) into.push_back({CompiledFormula(r.formula), to_infix(r.formula, names_), r.where});
  };
  add(init_, Part::SysInit);
  add(env_trans_, Part::EnvTrans);
  for (std::size_t k = 0; k < env_trans_.size(); ++k)
    if (!spec[Part::EnvTrans][k].where.text.empty()) env_trans_[k].text = spec[Part::EnvTrans][k].where.text;
  add(sys_trans_, Part::SysTrans);
  add(goals_, Part::SysLiveness);
  for (const auto& r : spec[Part::SysLiveness]) {
    goal_primed_.push_back(has_primed(r.formula));
    goal_text_.push_back(!r.where.text.empty() ? r.where.text : to_infix(r.formula, names_));
  }
}

std::vector<bool> RuntimeMonitor::spec_valuation(const std::vector<bool>& v) const {
  std::vector<bool> out(column_of_.size());
  for (std::size_t i = 0; i < column_of_.size(); ++i) out[i] = v[static_cast<std::size_t>(column_of_[i])];
  return out;
}

std::string RuntimeMonitor::describe(int state) const {
  std::string out = "state " + std::to_string(state) + ":";
  auto v = spec_valuation(state);
  for (std::size_t i = 0; i < v.size(); ++i) out += " " + names_[i] + "=" + (v[i] ? "1" : "0");
  return out;
}

std::optional<Violation> RuntimeMonitor::check_start(int state, double time) const {
  auto v = spec_valuation(state);
  for (const auto& c : init_)
    if (!c.formula(v, v)) return Violation{time, -1, state, c.text, c.where, describe(state)};
  return std::nullopt;
}

std::optional<Violation> RuntimeMonitor::check_step(int from, int to, double time) const {
  auto a = spec_valuation(from), b = spec_valuation(to);
  for (const auto& c : env_trans_)
    if (!c.formula(a, b)) return std::nullopt;
  for (const auto& c : sys_trans_)
    if (!c.formula(a, b)) return Violation{time, from, to, c.text, c.where, describe(from) + " -> " + describe(to)};
  return std::nullopt;
}

std::vector<int> RuntimeMonitor::goals_satisfied(int from, int to) const {
  auto b = spec_valuation(to);
  auto a = from < 0 ? b : spec_valuation(from);
  std::vector<int> out;
  for (std::size_t i = 0; i < goals_.size(); ++i) {
    if (from < 0 && goal_primed_[i]) continue;  // a transition goal needs a transition
    if (goal_primed_[i] ? goals_[i].formula(a, b) : goals_[i].formula(b, b)) out.push_back(static_cast<int>(i));
  }
  return out;
}

std::vector<BrokenAssumption> RuntimeMonitor::broken_assumptions(int state, const std::vector<bool>& inputs) const {
  const std::vector<bool>& now = strategy_.valuation(state);
  std::vector<bool> next = now;
  for (std::size_t k = 0; k < strategy_.num_inputs(); ++k) next[k] = inputs[k];
  const auto a = spec_valuation(now), b = spec_valuation(next);
  std::vector<BrokenAssumption> out;
  for (std::size_t k = 0; k < env_trans_.size(); ++k)
    if (!env_trans_[k].formula(a, b)) out.push_back({env_trans_[k].text, env_trans_[k].where});
  return out;
}

}  // namespace mnemo
