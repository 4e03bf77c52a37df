#include "synth/eager_layers.hpp"

#include <map>

namespace mnemo {

namespace {

// A move's cost class: the transitions (over current and next) that cost `cost`; disjoint, covering all.
struct CostClass {
  int cost = 1;
  bdd moves;
};

std::vector<CostClass> cost_classes(const Gr1Spec& spec) {
  std::map<int, bdd> by_cost;
  SymbolicGame::EncodeMemo memo;
  bdd rest = bddtrue;  // the transitions no earlier MoveCost holds on: the first that holds counts
  for (const MoveCost& c : spec.move_costs) {
    const bdd t = SymbolicGame::encode(c.transition, memo) & rest;
    rest &= !t;
    auto [it, fresh] = by_cost.emplace(1 + c.extra, t);
    if (!fresh) it->second |= t;
  }
  by_cost[1] = by_cost.count(1) ? by_cost[1] | rest : rest;
  std::vector<CostClass> out;
  for (const auto& [cost, moves] : by_cost)
    if (moves != bddfalse) out.push_back({cost, moves});
  return out;
}

// The forced rounds from Y = `base`: the states from which the system can force, whatever the
// environment does, the goal or `base` at a total cost <= k, for k = 1, 2, ...: a min-max shortest
// path (with unit costs the attractor, ranked by steps). One layer for each k at which the set grows.
bdd forced_rounds(const SymbolicGame& game, const bdd& z, const bdd& goal_into_z, const std::vector<CostClass>& classes,
                  bool keep_moves, std::size_t assumptions, bdd base, GoalStrategy& g, WinningRegion& counts) {
  struct Layer {
    long k;
    bdd next;  // the layer's set, primed
  };
  std::vector<Layer> layers;
  const bdd next_base = game.prime(base);
  auto within = [&](long m) -> const bdd& {  // the states of distance <= m, primed
    for (auto it = layers.rbegin(); it != layers.rend(); ++it)
      if (it->k <= m) return it->next;
    return next_base;
  };
  const int max_cost = classes.back().cost;
  const bdd reach_goal_any = game.system_can(goal_into_z);
  bdd y = base;
  long quiet = 0;
  for (long k = 1;; ++k) {
    ++counts.y_iterations;
    bdd down = bddfalse, goal_ok = bddfalse;
    for (const CostClass& c : classes) {
      if (c.cost > k) break;
      down |= c.moves & within(k - c.cost);
      goal_ok |= c.moves;
    }
    const bdd reach_goal = k >= max_cost ? reach_goal_any : game.system_can(goal_into_z & goal_ok);
    const bdd next = y | (z & game.force(reach_goal | game.system_can(down)));
    if (next == y) {
      if (k >= max_cost && ++quiet >= max_cost) return y;
      continue;
    }
    quiet = 0;
    y = next;
    layers.push_back({k, game.prime(y)});
    g.x.push_back(std::vector<bdd>(assumptions, y));
    g.y.push_back(y);
    g.forced.push_back(1);
    if (keep_moves) {
      g.moves_down.push_back(down);
      g.goal_moves.push_back(k >= max_cost ? bddtrue : goal_ok);
    }
  }
}

GoalStrategy eager_goal(const SymbolicGame& game, const bdd& z, const bdd& goal, const std::vector<bdd>& not_assumption,
                        const std::vector<CostClass>& classes, WinningRegion& counts) {
  GoalStrategy g;
  g.y.push_back(bddfalse);
  const bool keep_moves = classes.size() > 1;
  const bdd goal_into_z = goal & game.prime(z);
  const bdd can_reach_goal = game.system_can(goal_into_z);
  bdd y = bddfalse;
  const std::size_t assumptions = not_assumption.size();
  for (;;) {
    // Forced rounds: towards the goal and the layers below, cheapest first.
    y = forced_rounds(game, z, goal_into_z, classes, keep_moves, assumptions, y, g, counts);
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
    if (keep_moves) {
      g.moves_down.push_back(game.prime(y));
      g.goal_moves.push_back(bddtrue);
    }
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
  const std::vector<CostClass> classes = cost_classes(game.spec);
  for (std::size_t j = 0; j < game.sys_liveness.size(); ++j)
    region.goals[j] = eager_goal(game, region.z, game.sys_liveness[j], not_assumption, classes, region);
}

}  // namespace mnemo
