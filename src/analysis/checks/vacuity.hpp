// vacuous-requirement: a sentence of the user's that constrains nothing.
//
// Two kinds, both about sentences the user wrote (origin >= 0):
//  (a) implied: the task is realizable, and without a sentence with system requirements it still
//      is, with the same winning states Z, the same winning initial states (theta_e & theta_s & Z)
//      and the same moves a controller may make, those of the maximal winning strategy,
//        M = Z & rho_e & rho_s & Z'
//      (BDDs compared with and without the sentence), and each of its goals (GF J) is met by every
//      run the others allow: from an initial state, keeping both safeties, meeting every
//      environment liveness and every other goal infinitely often (no such fair cycle avoids J,
//      game_support.hpp's fair_states). The moves cannot tell a goal apart (rho_s is the same
//      without it), hence the second condition, which for goals implies the first. Then the other
//      sentences imply it.
//  (b) never triggered: no condition of the sentence can ever hold in a run the assumptions and
//      the other sentences allow. A condition is the antecedent of a top-level implication (a
//      guard: `if c then r`), or, for a sentence that made a memory proposition, the memory's
//      setting (its update is X m <-> ((set | m) & !reset), english/memory.hpp) alone: its other
//      guards read the memory, which nothing defines without the sentence. A run is here a
//      path from an initial state that keeps both safeties without the sentence and can go on
//      doing so for ever (game_support.hpp's live_states): livenesses are left out, so the check
//      only warns when not even such a run meets the condition (initial conditions: no initial
//      state does).
// A sentence found by (b) is not reported again by (a). A sentence that made a memory
// memory-never-set reports (memory_never_set.hpp) gets no finding here: its memory's setting never
// holding is one cause, and the more specific check names the memory and what it remembers; the
// Vacuity figures still say what holds, for the oracle.
#pragma once

#include <vector>

#include "analysis/checks/finding.hpp"
#include "analysis/sentence_game.hpp"

namespace mnemo::analysis {

inline constexpr const char* kVacuousRequirement = "vacuous-requirement";

// Per sentence: which kind of vacuity holds (for tests and the oracle).
struct Vacuity {
  std::vector<bool> implied;          // (a)
  std::vector<bool> never_triggered;  // (b)
};
// On a game the caller owns; leaves it with all selected.
Vacuity vacuity(SentenceGame& game);

std::vector<Finding> check_vacuity(const Problem& problem);

}  // namespace mnemo::analysis
