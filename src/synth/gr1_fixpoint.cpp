#include "synth/gr1_fixpoint.hpp"

namespace mnemo {

WinningRegion winning_region(const SymbolicGame& game, const FixpointOptions& options) {
  WinningRegion w;
  const std::size_t goals = game.sys_liveness.size();
  const std::size_t assumptions = game.env_liveness.size();
  std::vector<bdd> not_assumption;
  for (const bdd& a : game.env_liveness) not_assumption.push_back(!a);

  w.z = bddtrue;
  std::vector<GoalStrategy> round(goals);
  for (;;) {
    ++w.z_iterations;
    bool changed = false;
    for (std::size_t j = 0; j < goals; ++j) {
      GoalStrategy& memory = round[j];
      memory = {};
      if (options.keep_strategy) memory.y.push_back(bddfalse);
      // Reaching goal j on the way into Z.
      const bdd goal_then_z = game.sys_liveness[j] & game.prime(w.z);
      bdd y = bddfalse;
      for (;;) {
        ++w.y_iterations;
        const bdd progress = goal_then_z | game.prime(y);
        bdd next_y = bddfalse;
        std::vector<bdd> layer;
        for (std::size_t i = 0; i < assumptions; ++i) {
          bdd x = bddtrue;
          for (;;) {
            ++w.x_iterations;
            bdd next_x = game.cpre(progress | (not_assumption[i] & game.prime(x)));
            if (next_x == x) break;
            x = next_x;
          }
          next_y |= x;
          if (options.keep_strategy) layer.push_back(x);
        }
        if (next_y == y) break;
        y = next_y;
        if (options.keep_strategy) {
          memory.x.push_back(std::move(layer));
          memory.y.push_back(y);
        }
      }
      const bdd next_z = w.z & y;
      if (next_z != w.z) {
        changed = true;
        w.z = next_z;
        if (options.still_winnable && !options.still_winnable(w.z)) {
          w.stopped_early = true;
          return w;
        }
      }
    }
    if (!changed) break;
  }
  if (options.keep_strategy) w.goals = std::move(round);
  return w;
}

}  // namespace mnemo
