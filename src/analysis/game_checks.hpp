// The fixpoints the classification is decided by, on a SymbolicGame (BDDs over current and next
// variables; targets may read both, as transition-based livenesses do).
//
// System side, each set containing the next (so the first that loses the initial states names the
// cause):
//   joint_step(Q)      = exists x' y'. rho_e & rho_s & Q   (both cooperate; an environment with no
//                        move at all leaves the system winning, as in cpre)
//   can_step           = joint_step(true)                              one step of the safety
//   can_run            = nu X. joint_step(X')                          the safety for ever
//   can_visit(goals)   = nu Z. /\_j mu Y. joint_step(J_j & Z' | Y')   livenesses ignoring the env
//   safety_winning     = nu X. cpre(X')                                the safety game
// and the full GR(1) game (synth/gr1_fixpoint.hpp).
// Environment side, the dual ones for the assumptions (the system's safety only bounds its moves):
//   env_step(Q)        = exists x' y'. rho_e & Q
//   epre(Q)            = exists x'. rho_e & forall y'. rho_s -> Q      (the environment forces Q)
//   env_can_step, env_can_run, env_can_visit: as above with env_step
//   env_safety_winning = nu X. epre(X');  env_winning = nu Z. /\_i mu Y. epre(J^e_i & Z' | Y')
// All the visiting ones are one fixpoint, Emerson and Lei's generalized Büchi condition under a
// one-step operator (checks/game_support's fair_states too):
//   generalized_buchi(J, step) = nu Z. /\_j mu Y. step(J_j & Z' | Y')
// the states from which `step` can be applied for ever meeting every J_j infinitely often; step is
// monotone, from a set over current and next variables to one over the current ones.
#pragma once

#include <functional>
#include <vector>

#include <bdd.h>

#include "gr1/spec.hpp"
#include "synth/symbolic_game.hpp"

namespace mnemo::analysis {

// Whether the system wins from the initial states the semantics demands, when it wins exactly
// from `winning` (the engine's rule, synth/synthesis.cpp).
bool system_initially_wins(const SymbolicGame& game, const bdd& winning, InitSemantics semantics);
// Whether the environment keeps its side from every initial state (env_init & sys_init): the
// system chooses where to start among them, so one losing initial state is enough to lose.
bool environment_initially_wins(const SymbolicGame& game, const bdd& winning);

using Step = std::function<bdd(const bdd& target)>;
bdd generalized_buchi(const SymbolicGame& game, const std::vector<bdd>& goals, const Step& step);

bdd joint_step(const SymbolicGame& game, const bdd& target);
bdd sys_can_run(const SymbolicGame& game);
bdd sys_can_visit(const SymbolicGame& game, const std::vector<bdd>& goals);
bdd sys_safety_winning(const SymbolicGame& game);

bdd env_step(const SymbolicGame& game, const bdd& target);
bdd epre(const SymbolicGame& game, const bdd& target);
bdd env_can_run(const SymbolicGame& game);
bdd env_can_visit(const SymbolicGame& game);
bdd env_safety_winning(const SymbolicGame& game);
bdd env_winning(const SymbolicGame& game);

// Realizability under the semantics, stopping as soon as the initial states are lost.
bool realizable(const SymbolicGame& game, InitSemantics semantics);

}  // namespace mnemo::analysis
