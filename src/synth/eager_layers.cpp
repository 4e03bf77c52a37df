#include "synth/eager_layers.hpp"

namespace mnemo {

namespace {

GoalStrategy eager_goal(const SymbolicGame& game, const bdd& z, const bdd& goal, const std::vector<bdd>& not_assumption,
                        WinningRegion& counts) {
  GoalStrategy g;
  g.y.push_back(bddfalse);
  const bdd can_reach_goal = game.system_can(goal & game.prime(z));
  bdd y = bddfalse;
  const std::size_t assumptions = not_assumption.size();
  for (;;) {
    // Forced rounds: attractor steps towards the goal and the layers below.
    for (;;) {
      ++counts.y_iterations;
      const bdd can_progress = y == bddfalse ? can_reach_goal : can_reach_goal | game.system_can(game.prime(y));
      const bdd next = y | (z & game.force(can_progress));
      if (next == y) break;
      y = next;
      g.x.push_back(std::vector<bdd>(assumptions, y));
      g.y.push_back(y);
      g.forced.push_back(1);
    }
    if (y == z) return g;
    // A waiting round: the standard one, from this Y.
    const bdd can_progress = y == bddfalse ? can_reach_goal : can_reach_goal | game.system_can(game.prime(y));
    std::vector<bdd> layer;
    bdd next_y = y;
    for (std::size_t i = 0; i < assumptions; ++i) {
      bdd x = z;
      for (;;) {
        ++counts.x_iterations;
        const bdd next_x = z & game.force(can_progress | game.system_can(not_assumption[i] & game.prime(x)));
        if (next_x == x) break;
        x = next_x;
      }
      // The layer's X holds Y^r as the standard ones do (they grow with r), so that locate_cell
      // finds a state of this rank in one of them.
      x |= y;
      next_y |= x;
      layer.push_back(x);
    }
    if (next_y == y) return g;  // cannot happen with Y = Z at the fixpoint; a safe end all the same
    y = next_y;
    g.x.push_back(std::move(layer));
    g.y.push_back(y);
    g.forced.push_back(0);
  }
}

}  // namespace

void make_eager(const SymbolicGame& game, WinningRegion& region) {
  std::vector<bdd> not_assumption;
  for (const bdd& a : game.env_liveness) not_assumption.push_back(!a);
  for (std::size_t j = 0; j < game.sys_liveness.size(); ++j)
    region.goals[j] = eager_goal(game, region.z, game.sys_liveness[j], not_assumption, region);
}

}  // namespace mnemo
