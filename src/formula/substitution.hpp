// A formula with its atoms replaced: the compiler reads one task-level formula in several ways
// (regions as bits, as completions: english/compile.cpp, english/fast_slow.cpp).
#pragma once

#include <functional>
#include <unordered_map>

#include "formula/formula.hpp"

namespace mnemo {

// f with every atom replaced by atom(var, primed). One substitution rewrites a subformula shared by
// several formulas once (the memo lives as long as the object).
class AtomSubstitution {
 public:
  explicit AtomSubstitution(std::function<Formula(int, bool)> atom) : atom_(std::move(atom)) {}
  Formula operator()(const Formula& f);

 private:
  std::function<Formula(int, bool)> atom_;
  std::unordered_map<const FormulaNode*, Formula> memo_;
};

}  // namespace mnemo
