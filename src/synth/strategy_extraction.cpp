#include "synth/strategy_extraction.hpp"

#include <deque>
#include <functional>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace mnemo {

namespace {

// Truth of a BDD over current-state variables at a full valuation: one walk down the diagram.
bool holds(const bdd& f, const std::vector<bool>& v) {
  BDD node = f.id();
  while (node > 1) {
    int var = bdd_var(node);
    node = v[static_cast<std::size_t>(var / 2)] ? bdd_high(node) : bdd_low(node);
  }
  return node == 1;
}

// Calls visit(bits) for every assignment of `vars` (BuDDy variables, in this order) satisfying f, in
// lexicographic order with 0 before 1. Variables of f not in `vars` are existentially free.
void for_each_assignment(const bdd& f, const std::vector<int>& vars,
                         const std::function<void(const std::vector<bool>&)>& visit) {
  std::vector<bool> bits(vars.size());
  std::function<void(const bdd&, std::size_t)> walk = [&](const bdd& g, std::size_t k) {
    if (g == bddfalse) return;
    if (k == vars.size()) return visit(bits);
    bits[k] = false;
    walk(bdd_restrict(g, bdd_nithvar(vars[k])), k + 1);
    bits[k] = true;
    walk(bdd_restrict(g, bdd_ithvar(vars[k])), k + 1);
  };
  walk(f, 0);
}

// The least assignment of `vars` (in this order, 0 preferred) satisfying f; f must be satisfiable.
std::vector<bool> least_assignment(bdd f, const std::vector<int>& vars) {
  std::vector<bool> bits(vars.size());
  for (std::size_t k = 0; k < vars.size(); ++k) {
    bdd low = bdd_restrict(f, bdd_nithvar(vars[k]));
    if (low != bddfalse) {
      f = low;
    } else {
      bits[k] = true;
      f = bdd_restrict(f, bdd_ithvar(vars[k]));
    }
  }
  return bits;
}

bdd cube_of(const std::vector<int>& vars, const std::vector<bool>& bits) {
  bdd c = bddtrue;
  for (std::size_t k = 0; k < vars.size(); ++k) c &= bits[k] ? bdd_ithvar(vars[k]) : bdd_nithvar(vars[k]);
  return c;
}

class Extractor {
 public:
  Extractor(const SymbolicGame& game, const WinningRegion& region) : game_(game), region_(region) {
    const Gr1Spec& spec = game.spec;
    for (int k : spec.inputs()) {
      inputs_.push_back(BddManager::unprimed(k));
      next_inputs_.push_back(BddManager::primed(k));
    }
    for (int k : spec.outputs()) {
      outputs_.push_back(BddManager::unprimed(k));
      next_outputs_.push_back(BddManager::primed(k));
    }
    for (int k = 0; k < spec.num_vars(); ++k) all_.push_back(BddManager::unprimed(k));
    next_z_ = game.prime(region.z);
    for (const GoalStrategy& g : region.goals) {
      std::vector<bdd> ys;
      for (const bdd& y : g.y) ys.push_back(game.prime(y));
      next_y_.push_back(std::move(ys));
      std::vector<std::vector<bdd>> xs;
      for (const auto& layer : g.x) {
        std::vector<bdd> primed;
        for (const bdd& x : layer) primed.push_back(game.prime(x));
        xs.push_back(std::move(primed));
      }
      next_x_.push_back(std::move(xs));
    }
    controller_.variables = spec.names();
    controller_.num_inputs = spec.inputs().size();
    by_goal_.resize(region.goals.size());
  }

  Controller run(InitSemantics semantics) {
    add_initial_states(semantics);
    for (std::size_t s = 0; s < controller_.states.size(); ++s) expand(static_cast<int>(s));
    return std::move(controller_);
  }

 private:
  void add_initial_states(InitSemantics semantics) {
    if (semantics == InitSemantics::Robotics) {
      for_each_assignment(game_.env_init & game_.sys_init, all_,
                          [&](const std::vector<bool>& v) { controller_.initial.push_back(state(v, 0)); });
      return;
    }
    const bdd winning_start = game_.sys_init & region_.z;
    for_each_assignment(game_.env_init, inputs_, [&](const std::vector<bool>& x) {
      bdd choices = bdd_restrict(winning_start, cube_of(inputs_, x));
      std::vector<bool> y = least_assignment(choices, outputs_);
      controller_.initial.push_back(state(join(x, y), 0));
    });
  }

  // Valuation indexed like the specification's variables, from input and output bits.
  std::vector<bool> join(const std::vector<bool>& x, const std::vector<bool>& y) const {
    std::vector<bool> v(x);
    v.insert(v.end(), y.begin(), y.end());
    return v;
  }

  int state(const std::vector<bool>& v, std::size_t goal) {
    auto [it, fresh] = by_goal_[goal].emplace(v, static_cast<int>(controller_.states.size()));
    if (fresh) {
      controller_.states.push_back({v, std::to_string(goal), {}});
      goal_of_.push_back(goal);
    }
    return it->second;
  }

  void expand(int id) {
    const std::vector<bool> v = controller_.states[static_cast<std::size_t>(id)].valuation;
    const std::size_t j = goal_of_[static_cast<std::size_t>(id)];
    const GoalStrategy& g = region_.goals[j];
    std::size_t r = 0;
    while (r + 1 < g.y.size() && !holds(g.y[r + 1], v)) ++r;
    if (r + 1 >= g.y.size()) throw std::logic_error("strategy extraction: state outside Y_j");
    std::size_t i = 0;
    while (i < g.x[r].size() && !holds(g.x[r][i], v)) ++i;
    if (i == g.x[r].size()) throw std::logic_error("strategy extraction: state outside every X_{j,r,i}");

    const bdd here = cube_of(all_, v);
    const bdd moves = bdd_restrict(game_.sys_trans, here);
    const bdd to_goal = moves & bdd_restrict(game_.sys_liveness[j], here) & next_z_;
    const bdd to_lower = moves & next_y_[j][r];
    const bdd to_same = moves & bdd_restrict(!game_.env_liveness[i], here) & next_x_[j][r][i];
    const std::size_t next_goal = (j + 1) % region_.goals.size();

    std::vector<int> successors;
    for_each_assignment(bdd_restrict(game_.env_trans, here), next_inputs_, [&](const std::vector<bool>& x) {
      const bdd input = cube_of(next_inputs_, x);
      std::size_t goal = j;
      bdd options = bdd_restrict(to_goal, input);
      if (options != bddfalse) {
        goal = next_goal;
      } else {
        options = bdd_restrict(to_lower, input);
        if (options == bddfalse) options = bdd_restrict(to_same, input);
      }
      if (options == bddfalse) throw std::logic_error("strategy extraction: no move for an input");
      successors.push_back(state(join(x, least_assignment(options, next_outputs_)), goal));
    });
    controller_.states[static_cast<std::size_t>(id)].successors = std::move(successors);
  }

  const SymbolicGame& game_;
  const WinningRegion& region_;
  std::vector<int> inputs_, outputs_, next_inputs_, next_outputs_, all_;
  bdd next_z_;
  std::vector<std::vector<bdd>> next_y_;
  std::vector<std::vector<std::vector<bdd>>> next_x_;
  Controller controller_;
  std::vector<std::unordered_map<std::vector<bool>, int>> by_goal_;  // (valuation, goal) -> state
  std::vector<std::size_t> goal_of_;                                 // per state
};

}  // namespace

Controller extract_controller(const SymbolicGame& game, const WinningRegion& region, InitSemantics semantics) {
  return Extractor(game, region).run(semantics);
}

}  // namespace mnemo
