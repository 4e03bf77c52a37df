#include "synth/gr1_fixpoint.hpp"

#include <algorithm>

namespace mnemo {

WinningRegion winning_region(const SymbolicGame& game, const FixpointOptions& options) {
  WinningRegion w;
  const std::size_t goals = game.sys_liveness.size();
  const std::size_t assumptions = game.env_liveness.size();
  std::vector<bdd> not_assumption;
  for (const bdd& a : game.env_liveness) not_assumption.push_back(!a);

  w.z = bddtrue;
  std::vector<GoalStrategy> round(goals);
  // The X of the previous round at the same (j, r, i): an upper bound for this round's (recycling).
  std::vector<std::vector<std::vector<bdd>>> previous_x(goals);
  for (;;) {
    ++w.z_iterations;
    bool changed = false;
    for (std::size_t j = 0; j < goals; ++j) {
      GoalStrategy& memory = round[j];
      memory = {};
      memory.y.push_back(bddfalse);
      std::vector<std::vector<bdd>> this_x;
      std::size_t r = 0;
      // cpre's target is (J^s_j & Z') | Y' | (!J^e_i & X'); its first half distributes over |, so the
      // parts fixed during an iteration are computed once.
      const bdd can_reach_goal = game.system_can(game.sys_liveness[j] & game.prime(w.z));
      bdd y = bddfalse;
      for (;;) {
        ++w.y_iterations;
        const bdd can_progress = can_reach_goal | game.system_can(game.prime(y));
        bdd next_y = bddfalse;
        std::vector<bdd> layer;
        for (std::size_t i = 0; i < assumptions; ++i) {
          bdd x = options.x_within_z ? w.z : bddtrue;
          if (options.recycle && !previous_x[j].empty())
            x = previous_x[j][std::min(r, previous_x[j].size() - 1)][i];
          for (;;) {
            ++w.x_iterations;
            bdd next_x = game.force(can_progress | game.system_can(not_assumption[i] & game.prime(x)));
            if (options.x_within_z) next_x &= w.z;
            if (next_x == x) break;
            x = next_x;
          }
          next_y |= x;
          if (options.keep_strategy || options.recycle) layer.push_back(x);
        }
        if (options.recycle) this_x.push_back(layer);
        if (next_y == y) break;
        y = next_y;
        ++r;
        if (options.keep_strategy) {
          memory.x.push_back(std::move(layer));
          memory.y.push_back(y);
        }
      }
      if (options.recycle) previous_x[j] = std::move(this_x);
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
