// An explicit controller from the fixpoint's last round (gr1_fixpoint.hpp).
//
// A state is (v, j): a valuation v of all propositions and the goal j being worked towards. Its rank
// is the least r with v in Y_j^{r+1} and then the least i with v in X_{j,r,i}. For every next input
// x' with rho_e(v, x') the outputs y' come from the first option that is possible:
//   a. rho_s & J^s_j & Z'         -> goal (j+1) mod n
//   b. rho_s & Y_j^r'             -> goal j, lower rank
//   c. rho_s & !J^e_i & X_{j,r,i}' -> goal j, rank r, assumption i' <= i
// One of them is, because v is in X_{j,r,i} = cpre(a | b | c-targets). Why this wins: every state
// reached lies in Z or in some Y_j (a lands in Z, a subset of every Y_j; b and c stay in Y_j). Between
// two goals the pair (r, i) never grows lexicographically (b lowers r; in c the target is not in
// Y_j^r, so its rank is r again, and its least i' is at most i), so it settles, after which every
// step is a c-step of one i: the transition violates J^e_i for ever, and the environment has broken
// its assumption. Otherwise a-steps come infinitely often and each goal is met in turn.
//
// The cell and the choice are strategy_step.hpp's, the code the symbolic controller
// (symbolic_strategy.hpp) computes one input's move with, so that both make the same moves.
//
// The choice is canonical, independent of BDD variable order (reordering stays on): inputs are
// enumerated in lexicographic order of the declared propositions, and y' is the least valuation
// (each output 0 where possible, in declared order). States are numbered in BFS order from the
// initial states; only reachable states are built.
//
// Cost: states agreeing on their rank and on what rho_s, rho_e and the two livenesses read of them
// have the same successors, so the BDD work and the successor lookups are done once per such class
// (amba_02: 1 903 classes for 54 065 states and 3.8 million edges); states are packed bit keys.
//
// Size: a controller branches on every admissible next input, so some realizable specifications have
// no explicit controller that fits in memory (arbiter15: 2^15 successors a state). Extraction stops
// with ControllerTooLarge once it has built more than `max_size` states and transitions together,
// instead of growing until the kernel kills the process.
#pragma once

#include <cstddef>

#include "automaton/controller.hpp"
#include "synth/gr1_fixpoint.hpp"
#include "synth/symbolic_game.hpp"
#include "synth/synthesis.hpp"  // ControllerTooLarge

namespace mnemo {

// The layers are the region's: standard, or eager when eager_layers.hpp made them so.
Controller extract_controller(const SymbolicGame& game, const WinningRegion& region, InitSemantics semantics,
                              std::size_t max_size);

}  // namespace mnemo
