#include "analysis/play_check.hpp"

#include <algorithm>
#include <functional>

#include "formula/formula.hpp"

namespace mnemo::analysis {

namespace {

bool all_hold(const std::vector<CompiledFormula>& fs, const std::vector<bool>& a, const std::vector<bool>& b) {
  return std::all_of(fs.begin(), fs.end(), [&](const CompiledFormula& f) { return f(a, b); });
}

std::vector<CompiledFormula> compile(const Gr1Spec& spec, Part p) {
  std::vector<CompiledFormula> out;
  for (const auto& r : spec[p]) out.emplace_back(r.formula);
  return out;
}

// Every valuation of `vars` over base, passed to visit until it returns true; whether it did.
bool any_assignment(std::vector<bool> base, const std::vector<int>& vars, const std::function<bool(const std::vector<bool>&)>& visit) {
  for (unsigned long m = 0; m < (1UL << vars.size()); ++m) {
    for (std::size_t k = 0; k < vars.size(); ++k) base[static_cast<std::size_t>(vars[k])] = (m >> k) & 1;
    if (visit(base)) return true;
  }
  return false;
}

}  // namespace

PlayCheck check_play(const Gr1Spec& spec, const BestPlay& play, const Controller* cs, int goal, InitSemantics semantics) {
  auto fail = [](std::string why) { return PlayCheck{false, std::move(why)}; };
  const auto env_init = compile(spec, Part::EnvInit), sys_init = compile(spec, Part::SysInit);
  const auto env_trans = compile(spec, Part::EnvTrans), sys_trans = compile(spec, Part::SysTrans);
  const std::size_t n = static_cast<std::size_t>(spec.num_vars());
  const std::vector<bool> none(n, false);
  if (play.no_start) {
    if (!play.steps.empty()) return fail("a play with no start has steps");
    const std::vector<int> inputs = spec.inputs(), outputs = spec.outputs();
    if (inputs.size() + outputs.size() > 20) return {};
    const bool startable = semantics == InitSemantics::Robotics
        ? any_assignment(none, inputs, [&](const std::vector<bool>& x) {
            return any_assignment(x, outputs, [&](const std::vector<bool>& v) { return all_hold(env_init, v, none) && all_hold(sys_init, v, none); });
          })
        : !any_assignment(none, inputs, [&](const std::vector<bool>& x) {
            return all_hold(env_init, x, none) &&
                   !any_assignment(x, outputs, [&](const std::vector<bool>& v) { return all_hold(sys_init, v, none); });
          });
    return startable ? fail("the play says there is no start, but the system has one") : PlayCheck{};
  }
  if (play.steps.empty()) return play.truncated ? PlayCheck{} : fail("the play has no start");
  const auto& steps = play.steps;
  for (const auto& s : steps)
    if (s.valuation.size() != n) return fail("a step's valuation has the wrong size");
  if (!all_hold(env_init, steps[0].valuation, none) || !all_hold(sys_init, steps[0].valuation, none))
    return fail("the start breaks an initial condition");
  for (std::size_t k = 1; k < steps.size(); ++k) {
    const std::string at = "step " + std::to_string(k);
    if (!all_hold(env_trans, steps[k - 1].valuation, steps[k].valuation)) return fail(at + ": the environment's move breaks its safety");
    if (!all_hold(sys_trans, steps[k - 1].valuation, steps[k].valuation)) return fail(at + ": the robot's answer breaks its safety");
  }
  if (cs) {
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const int s = steps[k].state;
      if (s < 0 || s >= static_cast<int>(cs->states.size())) return fail("step " + std::to_string(k) + " is no state of the counterstrategy");
      for (std::size_t v = 0; v < n; ++v) {
        auto c = cs->column(spec.variables[v].name);
        if (!c || cs->states[static_cast<std::size_t>(s)].valuation.at(static_cast<std::size_t>(*c)) != steps[k].valuation[v])
          return fail("step " + std::to_string(k) + " is not the counterstrategy's state " + std::to_string(s));
      }
      if (k == 0 ? std::find(cs->initial.begin(), cs->initial.end(), s) == cs->initial.end()
                 : [&] {
                     const auto& succ = cs->states[static_cast<std::size_t>(steps[k - 1].state)].successors;
                     return std::find(succ.begin(), succ.end(), s) == succ.end();
                   }())
        return fail("step " + std::to_string(k) + " is no move of the counterstrategy");
    }
  }
  if (play.dead_end) {
    const auto& here = steps.back().valuation;
    if (play.dead_end_move.size() != n || !all_hold(env_trans, here, play.dead_end_move))
      return fail("the environment's move at the dead end breaks its safety");
    const std::vector<int> outputs = spec.outputs();
    if (outputs.size() > 20) return {};
    std::vector<bool> w = play.dead_end_move;
    for (unsigned long m = 0; m < (1UL << outputs.size()); ++m) {
      for (std::size_t k = 0; k < outputs.size(); ++k) w[static_cast<std::size_t>(outputs[k])] = (m >> k) & 1;
      if (all_hold(sys_trans, here, w)) return fail("the dead end is none: the robot has an answer");
    }
    if (cs && !cs->states[static_cast<std::size_t>(steps.back().state)].successors.empty())
      return fail("the dead end has successors in the counterstrategy");
    return {};
  }
  if (play.loop_start < 0) return play.truncated ? PlayCheck{} : fail("the play ends in neither a loop nor a dead end");
  const std::size_t from = static_cast<std::size_t>(play.loop_start);
  if (from + 1 >= steps.size()) return fail("the loop has no step");
  if (steps[from].valuation != steps.back().valuation || (cs && steps[from].state != steps.back().state))
    return fail("the last step is not steps[loop_start] again: no loop");
  if (goal >= 0) {
    const CompiledFormula j(spec[Part::SysLiveness].at(static_cast<std::size_t>(goal)).formula);
    for (std::size_t k = from; k + 1 < steps.size(); ++k)
      if (j(steps[k].valuation, steps[k + 1].valuation)) return fail("the loop meets the goal it is said to keep false");
  }
  return {};
}

}  // namespace mnemo::analysis
