// The verifier's one search: is there a valuation of some free variables that a formula allows and
// that no candidate state matches? (Every allowed initial input must have an initial state; every
// allowed next input must have a successor.) Depth-first over the free variables, one at a time,
// with three-valued evaluation: a branch ends as soon as the formula is false there (nothing to
// cover) or no candidate agrees with it and the formula is already true (a counterexample). So the
// work grows with the number of candidates, not with 2^(free variables).
#pragma once

#include <optional>
#include <vector>

#include "explicit/ternary.hpp"

namespace mnemo {

struct CoverQuery {
  const TernaryFormula* formula = nullptr;
  PartialValuation current, next;  // the fixed variables known, the free ones Unknown
  struct Free {
    int var;
    bool primed;  // a variable of `next` (else of `current`)
  };
  std::vector<Free> free;
  // Valuations (indexed like the specification's variables) of the states that cover an assignment
  // when they agree with it on every free variable.
  std::vector<const std::vector<bool>*> candidates;
};

// An assignment to the free variables (in the order of query.free) that the formula allows (true, or
// undecided when it reads variables that are neither fixed nor free) and no candidate covers; none
// when every allowed assignment is covered.
std::optional<std::vector<bool>> find_uncovered(CoverQuery query);

}  // namespace mnemo
