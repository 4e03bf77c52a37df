// A controller as a run sees it: explicit (a Controller's table, automaton/controller.hpp) or
// symbolic (the fixpoint's BDDs, each move computed when it is needed: synth/symbolic_strategy.hpp).
//
// The executor, `mnemo execute`, `mnemo run` and the studio drive every controller through this one
// interface, so that a task whose explicit controller would not fit in memory runs all the same.
// States are small integers: an explicit controller's own state numbers; a symbolic controller
// numbers the states (valuation, goal) in the order a run meets them, so that traces read alike.
//
// A move is canonical: on a specification that has both, the explicit controller mnemo extracts and
// the symbolic one make the same moves for the same inputs (the symbolic controller computes the
// extraction's choice for one input instead of for all of them).
#pragma once

#include <cstddef>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "diag/diagnostic.hpp"

namespace mnemo {

// An environment safety assumption that next inputs break, in the user's words where it has them
// (a symbolic controller's file keeps its assumptions; exec/monitor.hpp finds them in a spec).
struct BrokenAssumption {
  std::string requirement;  // the sentence's text, else the formula in infix
  SourceLocation where;
};

class Strategy {
 public:
  virtual ~Strategy() = default;

  // Column order: inputs first, then outputs (as Controller::variables).
  virtual const std::vector<std::string>& variables() const = 0;
  virtual std::size_t num_inputs() const = 0;

  // A state's valuation, indexed like variables(); valid until the strategy is destroyed.
  virtual const std::vector<bool>& valuation(int state) const = 0;
  // The goal (index of the system liveness) the state works towards, as the .aut rank says it.
  virtual std::string rank(int state) const = 0;

  // The state a run starts in: among the initial states whose valuation has the `fixed` values
  // (column, value), the first with every column of `prefer_false` false, else the first; in the
  // controller's order (an explicit controller's initial states, then, for one read from a file
  // that does not say which are initial, its other states; a symbolic one's in lexicographic order
  // of the valuations, as extraction numbers them). nullopt when no state matches.
  virtual std::optional<int> start(const std::vector<std::pair<int, bool>>& fixed,
                                   const std::vector<int>& prefer_false) = 0;

  // The moves from `state` when the environment's next inputs are `inputs` (the first num_inputs()
  // entries are read; longer vectors are allowed), in the controller's order, without repeats.
  // Empty when no move accepts them: the environment broke its safety assumption.
  virtual std::vector<int> moves(int state, const std::vector<bool>& inputs) = 0;

  // Next inputs drawn uniformly among those the environment's safety assumption allows from `state`
  // (as the controller knows them: an explicit one by its successors' inputs, a symbolic one by
  // counting rho_e's satisfying inputs, without enumerating them); nullopt when it allows none.
  virtual std::optional<std::vector<bool>> random_inputs(int state, std::mt19937_64& rng) = 0;

  // The environment safety requirements that next inputs `inputs` from `state` break, where the
  // controller carries them (a symbolic one does; an explicit table does not: empty, and a caller
  // with the specification asks exec/monitor.hpp instead).
  virtual std::vector<BrokenAssumption> broken_assumptions(int /*state*/, const std::vector<bool>& /*inputs*/) const {
    return {};
  }

  // The environment liveness (its index) the state waits for: its move on some input waited for
  // it (strategy_step.hpp's c-step), -1 when none did or the controller does not say.
  virtual int waits_for(int /*state*/) const { return -1; }

  // "explicit" or "symbolic", for messages and traces.
  virtual const char* kind() const = 0;
};

}  // namespace mnemo
