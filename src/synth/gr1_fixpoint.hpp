// The system's winning region of a GR(1) game (Piterman, Pnueli and Sa'ar, VMCAI 2006; with
// transition-based livenesses as in slugs, Ehlers and Raman, CAV 2016):
//
//   Z = nu Z. /\_j mu Y. \/_i nu X. cpre( (J^s_j & Z') | Y' | (!J^e_i & X') )
//
// The outer iteration conjoins each goal's Y into Z as soon as it is computed: every iterate still
// contains the greatest fixpoint (monotonicity) and n goals in a row that change nothing (a cycle,
// in any rotation) make a post-fixpoint, so the result is the same Z. Each iterate
// over-approximates the winning region, which lets the caller stop early once the initial states
// are lost.
//
// With `keep_strategy`, the last round (Z at its fixpoint) keeps, for every goal j, the layers
// Y_j^0 = false, Y_j^{r+1} = \/_i X_{j,r,i}, and the X_{j,r,i}: what strategy extraction needs.
#pragma once

#include <functional>
#include <vector>

#include <bdd.h>

#include "synth/symbolic_game.hpp"

namespace mnemo {

struct GoalStrategy {
  std::vector<bdd> y;               // y[r] = Y_j^r, y[0] = false; the last is the goal's whole Y_j
  std::vector<std::vector<bdd>> x;  // x[r][i] = X_{j,r,i}, for r < y.size() - 1
  // Eager layers (eager_layers.hpp): forced[r] when layer r is an attractor step, whose states
  // never wait; empty for the standard layers.
  std::vector<char> forced;
  // Eager layers ranked by the specification's move costs (gr1/spec.hpp; empty without): per layer,
  // over the current and the next state, the moves a state of the layer may take: moves_down[r]
  // into the lower layers within its distance (Y_j^r' for a waiting layer), goal_moves[r] the moves
  // whose cost its distance allows for reaching the goal (true for a waiting layer).
  std::vector<bdd> moves_down, goal_moves;
};

struct WinningRegion {
  bdd z;
  bool stopped_early = false;      // `still_winnable` said no: z is then only an over-approximation
  std::vector<GoalStrategy> goals;  // filled when keep_strategy and not stopped early
  long z_iterations = 0, y_iterations = 0, x_iterations = 0;
};

struct FixpointOptions {
  bool keep_strategy = false;
  // Start each nu X from its value at the same (j, r, i) in the previous round (Maoz and Ringert,
  // SYNT 2015). Sound: the rounds' Z and Y^r only shrink, so that value is a post-fixpoint above
  // the new greatest fixpoint, and iterating from it reaches exactly that fixpoint.
  bool recycle = true;
  // Iterate X := Z & cpre(...) instead of X := cpre(...). At the outer fixpoint every X_{j,r,i}
  // consists of winning states, so lies inside Z: the same Z, the same strategy, smaller BDDs and
  // fewer iterations on the way.
  bool x_within_z = true;
  // Called with each new Z iterate; returning false stops (the initial states are already lost).
  std::function<bool(const bdd&)> still_winnable;
};

WinningRegion winning_region(const SymbolicGame& game, const FixpointOptions& options);

}  // namespace mnemo
