// The layers of an eager GR(1) strategy: for every goal j, with Z the winning region (at its
// fixpoint), a chain Y_j^0 = false ⊆ Y_j^1 ⊆ ... = Z whose rounds alternate two kinds:
//
//   forced:   Y^{r+1} = Y^r | (Z & cpre((J^s_j & Z') | Y^r'))          (one attractor step)
//             repeated while it grows; every X_{j,r,i} of such a layer is Y^{r+1};
//   waiting:  X_{j,r,i} = nu X. Z & cpre((J^s_j & Z') | Y^r' | (!J^e_i & X')), Y^{r+1} = \/_i X
//             (the standard round), taken only once the attractor of Y^r is closed.
//
// So the states from which the system can force its goal without any environment liveness (the
// attractor of J^s_j within Z, Y after the first forced rounds) are ranked by the number of steps
// to it, and strategy_step.hpp's choice (goal first, then a lower rank) walks them there whatever
// the environment does: never waiting where a forced-progress move exists. A state that needs the
// environment's help is ranked by forced steps to the nearest waiting layer, so the robot goes to
// where that help suffices soonest and waits there (cooperative, in the sense of Ehlers, Könighofer
// and Bloem, IROS 2015, but without assuming anything of the environment: the strategy stays
// winning). Slugs' --biasForAction (Ehlers and Raman) adds an attractor step before each waiting
// round too, but towards the last layer only; here the first attractor is towards the goal itself.
//
// The chain satisfies what extraction's proof needs of the standard layers (strategy_extraction.hpp):
// nested, every X_{j,r,i} within cpre((J^s_j & Z') | Y^r' | (!J^e_i & X_{j,r,i}')) at the states of
// rank r; and it ends in the same Y_j = Z (a least fixpoint reached through smaller steps), so the
// verdict and the winning region are the standard ones. Cost: one more pass over the goals with Z
// fixed (bench/strategies.cpp measures it).
#pragma once

#include <vector>

#include "synth/gr1_fixpoint.hpp"
#include "synth/symbolic_game.hpp"

namespace mnemo {

// Replaces region.goals by the eager layers of every goal; region.z must be the fixpoint.
void make_eager(const SymbolicGame& game, WinningRegion& region);

}  // namespace mnemo
