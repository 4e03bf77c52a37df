// The core of an unsynthesizable specification: a 1-minimal set of the user's sentences that is
// still unsynthesizable (removing any one of them makes the rest synthesizable), with the
// background (region topology, valid codes) always kept.
//
// Delta debugging (Zeller and Hildebrandt, "Simplifying and isolating failure-inducing input",
// TSE 2002: ddmin) over the sentences, keeping "still broken": for the system side the game is
// unrealizable (decided with the engine's early stop, which is quick exactly when the answer is
// "still unrealizable"); for the environment side its assumptions still cannot be kept. Every subset
// is checked on one SentenceGame, so requirements are encoded once. Only sentences that can matter
// enter the search: on the system side, sentences with no requirement are left out first.
#pragma once

#include <vector>

#include "analysis/sentence_game.hpp"

namespace mnemo::analysis {

struct Core {
  std::vector<int> sentences;  // indices into Problem::sentences, increasing
  long checks = 0;             // sub-specifications decided
};

// `environment_side`: minimize for the environment's broken assumptions instead of unrealizability.
// Precondition: the whole specification is broken on that side. Leaves the game with all selected.
Core find_core(SentenceGame& game, bool environment_side);

}  // namespace mnemo::analysis
