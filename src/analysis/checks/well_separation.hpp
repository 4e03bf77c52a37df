// not-well-separated: the robot can force the environment to break its assumptions.
//
// Maoz and Ringert, "On well-separation of GR(1) specifications" (FSE 2016), as Spectra checks it:
// a specification is not well-separated when the system can force the environment to violate its
// assumptions, its safety (rho_e allows no next input, or only ones the system can answer into such
// a state) or a liveness (kept false for ever). Then a controller may "win" by making the
// environment fail instead of doing its task. Symbolically: the environment's winning region
//   W_e = env_winning = nu Z. /\_i mu Y. epre(J^e_i & Z' | Y')        (analysis/game_checks.hpp)
// misses an initial state (env_init & sys_init: "from the start") or a state reachable while both
// keep their safeties ("from a reachable state"). Whether the safety alone is lost
// (env_safety_winning) tells safety from liveness. The assumptions named are a 1-minimal core:
// assumption sentences removed one at a time (SentenceGame::select) while the rest stays not
// well-separated, the system's sentences always kept; the warning is at the first of them.
#pragma once

#include <vector>

#include "analysis/checks/finding.hpp"
#include "analysis/sentence_game.hpp"

namespace mnemo::analysis {

inline constexpr const char* kNotWellSeparated = "not-well-separated";

// Where the environment can be forced out of its assumptions, on the full specification; whether
// its safety alone is lost there (else a liveness is), and the core of assumption sentences.
enum class Separation { WellSeparated, FromStart, FromReachable };
struct SeparationVerdict {
  Separation separation = Separation::WellSeparated;
  bool safety = false;
  std::vector<int> core;  // increasing; empty when well-separated
};
// On a game the caller owns (tests run several analyses on one); leaves it with all selected.
SeparationVerdict well_separation(SentenceGame& game);

std::vector<Finding> check_well_separation(const Problem& problem);

}  // namespace mnemo::analysis
