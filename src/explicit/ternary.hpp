// Three-valued (Kleene) evaluation of a formula under a partial valuation, for the verifier's
// searches: it enumerates valuations variable by variable and abandons a branch as soon as a formula
// is decided, so that specifications with dozens of inputs verify without enumerating 2^n inputs.
// Guarantee: a result of True (False) means every completion of the partial valuation makes the
// formula true (false); Unknown promises nothing (Kleene logic is sound, not complete).
#pragma once

#include <cstdint>
#include <vector>

#include "formula/formula.hpp"

namespace mnemo {

enum class Truth : std::int8_t { False = 0, True = 1, Unknown = 2 };

// A partial valuation of one state: one entry per variable.
using PartialValuation = std::vector<Truth>;

// The formula flattened once (like CompiledFormula) and evaluated many times.
class TernaryFormula {
 public:
  explicit TernaryFormula(const Formula& f);
  Truth operator()(const PartialValuation& current, const PartialValuation& next) const;

 private:
  std::vector<FormulaStep> steps_;
  mutable std::vector<Truth> value_;
};

// f with every unprimed atom replaced by its value in `current`, constants folded: what is left of a
// transition formula once the present state is known (usually far smaller).
Formula fix_current(const Formula& f, const std::vector<bool>& current);

}  // namespace mnemo
