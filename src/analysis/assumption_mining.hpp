// Environment assumptions that make an unrealizable specification realizable, mined from the
// environment's counterstrategy (counterstrategy.hpp), each as weak as the search can make it.
//
// A candidate is a template over the task's own names (Alur, Moarref and Topcu, "Counter-strategy
// guided refinement of GR(1) temporal logic specifications", FMCAD 2013; Li, Dworkin and Seshia,
// "Mining assumptions for synthesis", MEMOCODE 2011):
//   safety    G( c1 & ... & ck -> s' = v )   "If you were in kitchen then do not order."
//   liveness  GF( s = v )                    "Infinitely often not order."
// with s a sensor and each ci a region the robot is in, or a sensor or action now (true or false).
// A safety candidate can only help if it forbids some move the counterstrategy makes from one of
// its reachable states: otherwise that counterstrategy still keeps every assumption and still wins
// (this filter is exact, and is skipped when the automaton was truncated). Every candidate kept is
// decided by the GR(1) game with it added (game_checks.hpp's realizable), and then made weaker as
// Cavezza and Alrajeh ("Interpolation-based GR(1) assumptions refinement", TACAS 2017) ask: a
// condition ci is added while the specification stays realizable, each time the one that leaves
// the environment the most moves (satcount of rho_e & !candidate over current variables and next
// inputs), so the assumption forbids as little as it can; its form with one condition (the easiest to
// read; none where no condition can be added) comes first, its weakest form right after it. When no single assumption helps, the one
// that most grows the system's winning region is taken and a second one looked for (greedy), and a
// set is kept only if each of its assumptions is needed. (slugs' --computeWeakenedSafetyAssumptions
// goes the other way, from a realizable specification: it abstracts variables out of rho_e and
// drops CNF clauses while it stays realizable; here the narrowing adds conditions, the dual of its
// dropping literals, to a candidate that already makes the task realizable.) A candidate that lets the robot force the
// environment out of its assumptions (not well separated) is no repair and is passed over. The search has a time bound; what it
// returns is what it decided, never a guess.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/counterstrategy.hpp"
#include "analysis/sentence_game.hpp"

namespace mnemo::analysis {

// One condition on the current state: the robot in a region (an index into Problem::region_names),
// or a proposition (a spec variable: sensor or action) true or false.
struct Clause {
  enum class Kind { Region, Proposition };
  Kind kind = Kind::Proposition;
  int index = -1;
  bool positive = true;
  bool operator==(const Clause&) const = default;
};

struct MinedAssumption {
  bool liveness = false;
  int sensor = -1;           // spec variable (an input)
  bool value = false;        // safety: the sensor's next value where `when` holds; liveness: met infinitely often
  std::vector<Clause> when;  // safety only: conjoined; empty: always
  bool operator==(const MinedAssumption&) const = default;
};

struct MinedRepair {
  std::vector<MinedAssumption> assumptions;
  double forbidden = 0;  // the share of the environment's moves the safeties forbid (0..1)
};

struct MiningOptions {
  std::size_t max_repairs = 2;     // safety sentences (each with its weakest form)
  std::size_t max_livenesses = 2;  // liveness sentences
  bool well_separated = true;      // keep only candidates that leave the task well separated
  int max_conditions = 3;    // conditions one safety may be narrowed to
  int max_assumptions = 2;   // assumptions one repair may add (the greedy rounds)
  double seconds = 30;       // the time bound of the whole search
};

struct MiningResult {
  std::vector<MinedRepair> repairs;  // safety-only repairs first, each group from the weakest
  long games = 0;                    // GR(1) games decided
  bool timed_out = false;
};

// Precondition: the game has every sentence selected and is unrealizable (system side).
// `counterstrategy` may be null (no filter). Leaves the game with every sentence selected.
MiningResult mine_assumptions(SentenceGame& game, const Counterstrategy* counterstrategy,
                              const MiningOptions& options = {});

// The candidate as a BDD over current variables and next inputs (safety) or current ones (liveness).
bdd assumption_bdd(const Problem& problem, const MinedAssumption& a);

}  // namespace mnemo::analysis
