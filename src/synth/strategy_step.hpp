// One move of the GR(1) strategy of Bloem et al. (JCSS 2012, Sect. 5) from the fixpoint's last
// round (gr1_fixpoint.hpp), shared by explicit extraction (strategy_extraction.hpp), which computes
// it for every next input at once, and the symbolic controller (symbolic_strategy.hpp), which
// computes it for the one input a run reads; so both make the same moves by construction.
//
// A state (v, j) lies in the cell (r, i): the least r with v in Y_j^{r+1}, then the least i with v
// in X_{j,r,i}. For a next input x' with rho_e(v, x') the outputs come from the first possible option
//   a. rho_s & J^s_j & Z'          -> goal (j+1) mod n
//   b. rho_s & Y_j^r'              -> goal j, lower rank
//   c. rho_s & !J^e_i & X_{j,r,i}'  -> goal j, same rank
// and among its outputs the least (each output 0 where possible, in declared order). In an eager
// layer ranked by move costs (eager_layers.hpp) the callers narrow a. and b. to the layer's
// goal_moves and moves_down (restricted to the state): the moves on a cheapest route. Every part of
// the choice is pointwise in x': restricting the options to one x' first gives that x''s move.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <vector>

#include <bdd.h>

#include "synth/gr1_fixpoint.hpp"

namespace mnemo {

struct StrategyCell {
  std::size_t r = 0, i = 0;
};

// Whether the states of rank r of goal strategy g may wait for an environment liveness (a standard
// layer, or an eager waiting round); an eager forced layer never does.
inline bool waiting_layer(const GoalStrategy& g, std::size_t r) { return g.forced.empty() || !g.forced[r]; }

// The cell of a state of goal strategy `g`; holds(b) says whether the state is in the set b.
// Throws std::logic_error when the state is outside Y_j (not a state of this goal's strategy).
template <class Holds>
StrategyCell locate_cell(const GoalStrategy& g, Holds&& holds) {
  if (g.y.size() < 2 || !holds(g.y.back())) throw std::logic_error("strategy: state outside Y_j");
  // The layers grow with r (Y_j^r is contained in Y_j^{r+1}): bisection, since goals can have
  // thousands of layers.
  std::size_t low = 1, high = g.y.size() - 1;  // the state is in y[high], and not in y[low - 1]
  while (low < high) {
    const std::size_t mid = (low + high) / 2;
    if (holds(g.y[mid])) high = mid;
    else low = mid + 1;
  }
  StrategyCell cell{high - 1, 0};
  const auto& layer = g.x[cell.r];
  while (cell.i < layer.size() && !holds(layer[cell.i])) ++cell.i;
  if (cell.i == layer.size()) throw std::logic_error("strategy: state outside every X_{j,r,i}");
  return cell;
}

// What a state's options read of it: rho_s, J^s_j, !J^e_i and rho_e restricted to the state (and,
// for one move, to its next input).
struct LocalOptions {
  bdd moves, goal_here, unfair_here, env_here;
};

// The primed sets the options lead into, for the state's cell.
struct OptionTargets {
  const bdd& next_z;      // Z'
  const bdd& next_lower;  // Y_j^r'
  const bdd& next_same;   // X_{j,r,i}'
};

struct CanonicalChoice {
  bdd choice;         // over (x', y'): rho_e(x') and the canonical y' of each such x'
  bdd goal_possible;  // over x': the inputs whose move is an a-step (reaches the goal)
  bdd waits;          // over x': the inputs whose move is a c-step (waits for J^e_i)
};

// `next_outputs`: the cube of the primed outputs; `next_output_vars`: them, in declared order.
CanonicalChoice canonical_choice(const LocalOptions& local, const OptionTargets& targets, const bdd& next_outputs,
                                 const std::vector<int>& next_output_vars);

// f made a function of the other variables by taking each of `output_vars` 0 where some
// completion allows it, in this order (quantifying `outputs_cube`, their cube).
bdd least_outputs(bdd f, const std::vector<int>& output_vars, const bdd& outputs_cube);

}  // namespace mnemo
