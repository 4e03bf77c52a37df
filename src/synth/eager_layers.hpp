// The layers of an eager GR(1) strategy: for every goal j, with Z the winning region (at its
// fixpoint), a chain Y_j^0 = false ⊆ Y_j^1 ⊆ ... = Z whose rounds alternate two kinds:
//
//   forced:   W_k = Y | (Z & cpre((J^s_j & Z' & C_{<=k}) | \/_c (C_c & W_{k-c}')))   k = 1, 2, ...
//             with Y the layers so far (W_m = Y for m <= 0) and C_c the moves of cost c (gr1/spec.hpp
//             MoveCost: the map's distances; without costs every move costs 1 and W_k is the k-th
//             attractor step); a layer for each k at which W grows; every X_{j,r,i} of it is W_k;
//   waiting:  X_{j,r,i} = nu X. Z & cpre((J^s_j & Z') | Y^r' | (!J^e_i & X')), Y^{r+1} = \/_i X
//             (the standard round), taken only once the attractor of Y^r is closed.
//
// So the states from which the system can force its goal without any environment liveness (the
// attractor of J^s_j within Z, Y after the first forced rounds) are ranked by the least total cost
// within which the system can force the goal whatever the environment does (a min-max shortest
// path: with the map's distances, the shortest route, not the fewest steps). With costs a forced
// layer keeps the moves its states may take (GoalStrategy::moves_down, goal_moves: a move of cost c
// into W_{k-c}, or to the goal at a cost <= k), and strategy_step.hpp's choice (goal first, then a
// lower rank) takes only those: every move keeps to a cheapest route and lowers the rank, never
// waiting where a forced-progress move exists. Every cost is >= 1, so the rank falls at each step.
// A state that needs the environment's help is ranked by forced cost to the nearest waiting layer:
// the robot goes to the nearest place where it may wait for that help and waits there
// (cooperative, in the sense of Ehlers, Könighofer and Bloem, IROS 2015, but without assuming
// anything of the environment: the strategy stays winning). It does not yet choose the waiting
// place from which the help brings the goal soonest (docs/strategies.md says what was tried).
// Slugs' --biasForAction (Ehlers and Raman) adds an attractor step before each waiting
// round too, but towards the last layer only; here the first attractor is towards the goal itself.
//
// The chain satisfies what extraction's proof needs of the standard layers (strategy_extraction.hpp):
// nested, every X_{j,r,i} within cpre((J^s_j & Z') | Y^r' | (!J^e_i & X_{j,r,i}')) at the states of
// rank r; and it ends in the same Y_j = Z (a least fixpoint reached through smaller steps), so the
// verdict and the winning region are the standard ones. Cost: one more pass over the goals with Z
// fixed, and with costs up to 11 rounds a step of the longest route (the costs are 1..11:
// ltlmop/move_lengths.hpp); bench/strategies.cpp measures it.
#pragma once

#include <vector>

#include "synth/gr1_fixpoint.hpp"
#include "synth/symbolic_game.hpp"

namespace mnemo {

// Replaces region.goals by the eager layers of every goal; region.z must be the fixpoint.
void make_eager(const SymbolicGame& game, WinningRegion& region);

}  // namespace mnemo
