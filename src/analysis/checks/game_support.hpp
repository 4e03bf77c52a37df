// What the game checks (well-separation, vacuity, stay-blocks-goal) share: the states a run can
// reach, the sentences of each side, the stay-there requirements of a compiled task, and the shape
// of a finding.
//
//   reachable_states(g) = mu R. (theta_e & theta_s) | (exists v. R & rho_e & rho_s)[v' := v]
//       the states some play reaches while both players keep their safeties
//   live_states(g)      = nu X. exists x' y'. rho_e & rho_s & X'
//       the states from which both safeties can be kept together for ever (runs, not dead ends)
//   fair_states(E, F)   = nu Z. /\_k mu Y. exists v'. E & (F_k & Z' | Y')
//       the states from which a path along the transitions E meets every F_k infinitely often
//       (Emerson and Lei's generalized Büchi nonemptiness, transition-based as slugs' livenesses:
//       game_checks.hpp's generalized_buchi with the step exists v'. E & Q)
// All read the game's current selection (SentenceGame::select), with rho_e and rho_s monolithic.
#pragma once

#include <string>
#include <vector>

#include <bdd.h>

#include "analysis/checks/finding.hpp"
#include "analysis/sentence_game.hpp"

namespace mnemo::analysis {

bdd reachable_states(const SymbolicGame& game);
bdd live_states(const SymbolicGame& game);
// The states reachable from `init` along transitions of rho_e & rho_s that land in `within`.
bdd reachable_within(const SymbolicGame& game, const bdd& init, const bdd& within);
bdd fair_states(const SymbolicGame& game, const bdd& edges, const std::vector<bdd>& fairness);

enum class Side { Environment, System };
// Whether sentence s has a requirement of that side (env_init/env_trans/env_liveness or the sys
// ones), per sentence.
std::vector<bool> sentences_of(const Problem& problem, Side side);

// A stay-there condition english/memory.hpp adds for a sensor-set memory m:
//   G((!m & set [& !reset]) -> stay), stay = X bits <-> bits
// found in spec[SysTrans] by that shape (the Problem keeps the memories' variables, not the flag).
struct StayRequirement {
  std::size_t requirement = 0;  // index into spec[SysTrans]
  int memory = -1;              // index into Problem::memories
  int sentence = -1;            // the sentence that made the memory
};
std::vector<StayRequirement> stay_requirements(const Problem& problem);

// "file:line: text" of sentence s, as explain cites sentences.
std::string cite(const Problem& problem, int s);

// A warning at sentence `at` (its location), about `sentences`.
Finding warning_at(const char* check, const Problem& problem, int at, std::string message,
                   std::vector<std::string> notes, std::vector<int> sentences);

}  // namespace mnemo::analysis
