// Why a specification cannot be synthesized, as LTLMoP's analysis (JTLV's GROneDebug) names the
// cases, decided by the nested checks of game_checks.hpp in this order (the first that loses the
// initial states names the cause):
//
//   system side (the specification is unrealizable)
//     sys-init-unsat            env_init & sys_init admit no initial state the semantics needs
//     sys-safety-unsat          can_step:   no step from the initial states keeps the safety
//     sys-safety-unsat-later    can_run:    the safety can be kept a few steps, never for ever
//                               (from nowhere at all)
//     sys-init-vs-safety        can_run:    the safety can be kept for ever, not from the start
//     sys-liveness-unsat        can_visit:  a liveness contradicts the safety (even when the
//                               environment helps); each goal is checked alone to blame one
//     sys-safety-unreal         safety game: the environment can force a safety violation
//     sys-liveness-unreal       the full game: the environment can prevent a liveness (goals blamed
//                               by solving the game with that goal alone)
//   environment side (checked when the specification is realizable: it may be so only because the
//   assumptions can never hold, which LTLMoP reports too), the same checks for the assumptions:
//     env-init-unsat, env-safety-unsat, env-safety-unsat-later, env-init-vs-safety,
//     env-liveness-unsat, env-safety-unreal (the system can force the environment to break its
//     safety), env-liveness-unreal (the system can prevent an environment liveness)
#pragma once

#include <string>
#include <vector>

#include "analysis/sentence_game.hpp"

namespace mnemo::analysis {

enum class Cause {
  None,
  SysInitUnsat,
  SysSafetyUnsat,
  SysSafetyUnsatLater,
  SysInitVsSafety,
  SysLivenessUnsat,
  SysSafetyUnreal,
  SysLivenessUnreal,
  EnvInitUnsat,
  EnvSafetyUnsat,
  EnvSafetyUnsatLater,
  EnvInitVsSafety,
  EnvLivenessUnsat,
  EnvSafetyUnreal,
  EnvLivenessUnreal,
};

const char* cause_id(Cause c);            // "sys-safety-unreal", for --json and tests
std::string cause_words(Cause c);         // the case in plain words
bool is_environment_side(Cause c);

struct Classification {
  bool realizable = false;
  Cause cause = Cause::None;
  // For the liveness causes: indices into spec[SysLiveness] (or EnvLiveness) of the goals to blame.
  std::vector<int> goals;
};

// Classifies the game's current selection of sentences.
Classification classify(SentenceGame& game);

// What delta debugging keeps: the system side is broken (unrealizable) / the environment side is
// (its initial condition is empty or it cannot keep its assumptions from some initial state).
bool system_side_broken(SentenceGame& game);
bool environment_side_broken(SentenceGame& game);

}  // namespace mnemo::analysis
