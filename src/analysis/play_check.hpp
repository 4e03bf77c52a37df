// An explicit check that a told play (best_play.hpp) is a real play of the specification: no BDDs,
// every formula evaluated on the valuations themselves (formula/formula.hpp CompiledFormula), as
// counterstrategy_check.hpp checks the counterstrategy the play follows.
//
// Checked: where the play says there is no start, that the initial conditions indeed leave the
// system none (some input allowed by env_init with no output keeping sys_init; in the robotics
// semantics, no valuation keeping both); otherwise the first step keeps env_init and sys_init; each later step keeps rho_e and rho_s after
// the one before (legal for both players); against a counterstrategy, each step is one of its
// states (the valuations agree by name) and each step an edge of it (the first an initial state);
// the play ends either in a loop (the last step is steps[loop_start] again) on which the named goal
// is false on every edge, or at a dead end: the environment's move keeps rho_e and no output of
// the system keeps rho_s after it. Meant for small specifications: a dead end enumerates outputs.
#pragma once

#include <string>

#include "analysis/best_play.hpp"
#include "automaton/controller.hpp"
#include "gr1/spec.hpp"

namespace mnemo::analysis {

struct PlayCheck {
  bool ok = true;
  std::string problem;  // the first problem found, in words
};

// counterstrategy: the automaton the play claims to follow, or nullptr for a passive run.
// goal: the liveness (index into spec[SysLiveness]) the loop must keep false, -1 for none.
PlayCheck check_play(const Gr1Spec& spec, const BestPlay& play, const Controller* counterstrategy, int goal,
                     InitSemantics semantics);

}  // namespace mnemo::analysis
