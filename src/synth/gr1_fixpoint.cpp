#include "synth/gr1_fixpoint.hpp"

#include <algorithm>

namespace mnemo {

namespace {

// The layers of a goal whose liveness is `true`: with every X inside Z the target of cpre is just
// Z' (Y' and X' lie inside it), so every X_{j,r,i} and Y_j equal Z & cpre(Z') after one step.
void trivial_goal(const SymbolicGame& game, std::size_t assumptions, WinningRegion& w, GoalStrategy& memory) {
  ++w.y_iterations;
  ++w.x_iterations;
  const bdd y = w.z & game.cpre(game.prime(w.z));
  memory.y = {bddfalse};
  memory.x = {};
  // As the general loop records it: a layer only where Y grew.
  if (y != bddfalse) {
    memory.y.push_back(y);
    memory.x.push_back(std::vector<bdd>(assumptions, y));
  }
}

}  // namespace

WinningRegion winning_region(const SymbolicGame& game, const FixpointOptions& options) {
  WinningRegion w;
  const std::size_t goals = game.sys_liveness.size();
  const std::size_t assumptions = game.env_liveness.size();
  std::vector<bdd> not_assumption;
  for (const bdd& a : game.env_liveness) not_assumption.push_back(!a);

  w.z = bddtrue;
  std::vector<GoalStrategy> round(goals);
  // The X of the previous round at the same (j, r, i): an upper bound for this round's (recycling).
  // When that round's Y ended with a round that changed nothing, its last layer is the fixpoint's
  // and bounds every later r as well; when it stopped at Y = Z there is no such layer.
  std::vector<std::vector<std::vector<bdd>>> previous_x(goals);
  std::vector<char> previous_has_fixpoint_layer(goals, 0);
  // Z is the fixpoint once a whole cycle of goals, in any rotation, leaves it unchanged: each Y_j
  // was then computed from this Z and contains it. Counting goals rather than rounds saves the
  // goals after the last change of a round from being confirmed twice.
  std::size_t unchanged = 0;
  while (unchanged < goals) {
    ++w.z_iterations;
    for (std::size_t j = 0; j < goals && unchanged < goals; ++j) {
      GoalStrategy& memory = round[j];
      memory = {};
      bdd y = bddfalse;
      if (options.x_within_z && game.sys_liveness[j] == bddtrue) {
        trivial_goal(game, assumptions, w, memory);
        y = memory.y.back();
      } else {
        memory.y.push_back(bddfalse);
        std::vector<std::vector<bdd>> this_x;
        std::size_t r = 0;
        // cpre's target is (J^s_j & Z') | Y' | (!J^e_i & X'); its first half distributes over |, so
        // the parts fixed during an iteration are computed once.
        const bdd can_reach_goal = game.system_can(game.sys_liveness[j] & game.prime(w.z));
        for (;;) {
          ++w.y_iterations;
          const bdd can_progress = r == 0 ? can_reach_goal : can_reach_goal | game.system_can(game.prime(y));
          bdd next_y = bddfalse;
          std::vector<bdd> layer;
          for (std::size_t i = 0; i < assumptions; ++i) {
            bdd x = options.x_within_z ? w.z : bddtrue;
            if (options.recycle && !previous_x[j].empty()) {
              if (r < previous_x[j].size()) x = previous_x[j][r][i];
              else if (previous_has_fixpoint_layer[j]) x = previous_x[j].back()[i];
            }
            if (not_assumption[i] == bddfalse) {
              // An assumption `true` leaves nothing to iterate: X = cpre(can_progress).
              ++w.x_iterations;
              x = game.force(can_progress);
              if (options.x_within_z) x &= w.z;
            } else {
              for (;;) {
                ++w.x_iterations;
                bdd next_x = game.force(can_progress | game.system_can(not_assumption[i] & game.prime(x)));
                if (options.x_within_z) next_x &= w.z;
                if (next_x == x) break;
                x = next_x;
              }
            }
            next_y |= x;
            if (options.keep_strategy || options.recycle) layer.push_back(x);
          }
          if (options.recycle) this_x.push_back(layer);
          if (next_y == y) {
            previous_has_fixpoint_layer[j] = 1;
            break;
          }
          y = next_y;
          ++r;
          if (options.keep_strategy) {
            memory.x.push_back(std::move(layer));
            memory.y.push_back(y);
          }
          // Y never leaves Z when X does not: once it is Z, it is the fixpoint, and the round that
          // would confirm it is saved.
          if (options.x_within_z && y == w.z) {
            previous_has_fixpoint_layer[j] = 0;
            break;
          }
        }
        if (options.recycle) previous_x[j] = std::move(this_x);
      }
      const bdd next_z = w.z & y;
      ++unchanged;
      if (next_z != w.z) {
        unchanged = 0;
        w.z = next_z;
        if (options.still_winnable && !options.still_winnable(w.z)) {
          w.stopped_early = true;
          return w;
        }
      }
    }
  }
  if (options.keep_strategy) w.goals = std::move(round);
  return w;
}

}  // namespace mnemo
