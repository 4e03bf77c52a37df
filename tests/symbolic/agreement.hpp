// Move-for-move agreement of a symbolic controller with the explicit controller extracted from the
// same fixpoint: the same start states, and from every reachable explicit state, for every next
// input, the same move (same valuation, same goal) or, where the environment's safety forbids the
// input, no move in either. Returns "" or the first difference in words.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "automaton/controller.hpp"
#include "automaton/explicit_strategy.hpp"
#include "synth/symbolic_strategy.hpp"

namespace mnemo::testing {

inline std::string bits(const std::vector<bool>& v) {
  std::string s;
  for (bool b : v) s += b ? '1' : '0';
  return s;
}

// Inputs are all enumerated up to `max_inputs_enumerated` of them; beyond, the successors' inputs.
inline std::string compare_moves(const Controller& controller, SymbolicStrategy& symbolic, std::size_t max_inputs_enumerated = 8) {
  ExplicitStrategy expl(controller);
  if (expl.variables() != symbolic.variables()) return "different variables";
  const std::size_t n_in = controller.num_inputs;
  // Start: with nothing fixed, and with each input column preferred false.
  std::map<int, int> sym_of;  // explicit state -> symbolic state
  auto same = [&](int e, int s) {
    return expl.valuation(e) == symbolic.valuation(s) && expl.rank(e) == symbolic.rank(s);
  };
  for (const std::vector<int>& prefer : std::vector<std::vector<int>>{{}, {0}, {static_cast<int>(controller.variables.size()) - 1}}) {
    auto e = expl.start({}, prefer);
    auto s = symbolic.start({}, prefer);
    if (e.has_value() != s.has_value() || (e && !same(*e, *s))) return "different start states";
  }
  std::vector<int> queue;
  for (int e : controller.initial) {
    std::vector<std::pair<int, bool>> fixed;
    for (std::size_t k = 0; k < controller.variables.size(); ++k) fixed.push_back({static_cast<int>(k), expl.valuation(e)[k]});
    auto s = symbolic.start(fixed, {});
    if (!s || !same(e, *s)) return "initial state " + std::to_string(e) + " (" + bits(expl.valuation(e)) + ") has no symbolic twin";
    sym_of[e] = *s;
    queue.push_back(e);
  }
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int e = queue[q];
    const int s = sym_of.at(e);
    // Every input where there are few, else the inputs of the successors (every admissible one).
    std::vector<std::vector<bool>> tried;
    if (n_in <= max_inputs_enumerated) {
      for (std::size_t code = 0; code < (std::size_t{1} << n_in); ++code) {
        std::vector<bool> inputs(n_in);
        for (std::size_t k = 0; k < n_in; ++k) inputs[k] = (code >> (n_in - 1 - k)) & 1;
        tried.push_back(inputs);
      }
    } else {
      for (int succ : controller.states[static_cast<std::size_t>(e)].successors)
        tried.emplace_back(expl.valuation(succ).begin(), expl.valuation(succ).begin() + static_cast<std::ptrdiff_t>(n_in));
    }
    for (std::size_t code = 0; code < tried.size(); ++code) {
      const std::vector<bool>& inputs = tried[code];
      const std::vector<int> em = expl.moves(e, inputs);
      const std::vector<int> sm = symbolic.moves(s, inputs);
      const std::string where = "from explicit state " + std::to_string(e) + " (" + bits(expl.valuation(e)) + ", goal " +
                                expl.rank(e) + ") on inputs " + bits(inputs) + ": ";
      if (em.size() != sm.size()) return where + std::to_string(em.size()) + " explicit moves, " + std::to_string(sm.size()) + " symbolic";
      if (em.empty()) continue;
      // The same draw of admissible inputs from the same seed.
      std::mt19937_64 rng_e(code * 7919 + static_cast<std::size_t>(e)), rng_s = rng_e;
      if (expl.random_inputs(e, rng_e) != symbolic.random_inputs(s, rng_s)) return where + "different random inputs";
      if (!same(em[0], sm[0]))
        return where + "explicit goes to " + bits(expl.valuation(em[0])) + " goal " + expl.rank(em[0]) + ", symbolic to " +
               bits(symbolic.valuation(sm[0])) + " goal " + symbolic.rank(sm[0]);
      if (sym_of.emplace(em[0], sm[0]).second) queue.push_back(em[0]);
      else if (sym_of.at(em[0]) != sm[0]) return where + "one explicit state is two symbolic ones";
    }
  }
  return "";
}

}  // namespace mnemo::testing
