#include "synth/strategy_step.hpp"

namespace mnemo {

bdd least_outputs(bdd f, const std::vector<int>& output_vars, const bdd& outputs_cube) {
  for (int y : output_vars) {
    const bdd zero_possible = bdd_appex(f, bdd_nithvar(y), bddop_and, outputs_cube);
    f &= bdd_imp(zero_possible, bdd_nithvar(y));
  }
  return f;
}

CanonicalChoice canonical_choice(const LocalOptions& local, const OptionTargets& targets, const bdd& next_outputs,
                                 const std::vector<int>& next_output_vars) {
  const bdd to_goal = local.moves & local.goal_here & targets.next_z;
  const bdd to_lower = local.moves & targets.next_lower;
  const bdd to_same = local.moves & local.unfair_here & targets.next_same;
  CanonicalChoice out;
  out.goal_possible = bdd_exist(to_goal, next_outputs);
  const bdd lower_possible = bdd_exist(to_lower, next_outputs);
  const bdd otherwise_same = bdd_apply(to_same, lower_possible, bddop_diff);
  const bdd otherwise_lower = bdd_apply(to_lower | otherwise_same, out.goal_possible, bddop_diff);
  out.waits = bdd_apply(bdd_exist(otherwise_same, next_outputs), out.goal_possible, bddop_diff);
  out.choice = least_outputs(local.env_here & (to_goal | otherwise_lower), next_output_vars, next_outputs);
  return out;
}

}  // namespace mnemo
