// Safety checks of an extracted controller, by direct evaluation of the specification's formulas
// (no BDDs): initial states, every allowed input answered, every move within rho_s. Livenesses are
// the explicit verifier's business (src/explicit).
#pragma once

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "automaton/controller.hpp"
#include "gr1/spec.hpp"

namespace mnemo {

inline std::vector<bool> inputs_of(const Gr1Spec& spec, const std::vector<bool>& v) {
  std::vector<bool> x;
  for (int k : spec.inputs()) x.push_back(v[static_cast<std::size_t>(k)]);
  return x;
}

inline void expect_safe_controller(const Gr1Spec& spec, const Controller& c, InitSemantics semantics,
                                   const std::string& what) {
  const Formula env_init = spec.conjunction(Part::EnvInit), sys_init = spec.conjunction(Part::SysInit);
  const Formula env_trans = spec.conjunction(Part::EnvTrans), sys_trans = spec.conjunction(Part::SysTrans);
  ASSERT_EQ(c.variables, spec.names()) << what;
  ASSERT_EQ(c.num_inputs, spec.inputs().size()) << what;
  const std::size_t n = spec.variables.size();
  ASSERT_LE(spec.inputs().size(), 12u) << what << ": too many inputs to enumerate";
  const std::vector<bool> none(n);
  std::set<std::vector<bool>> initial_inputs;
  for (int s : c.initial) {
    const std::vector<bool>& v = c.states.at(static_cast<std::size_t>(s)).valuation;
    EXPECT_TRUE(evaluate(env_init, v, none) && evaluate(sys_init, v, none)) << what << ": initial state " << s;
    initial_inputs.insert(inputs_of(spec, v));
  }
  if (semantics == InitSemantics::Standard) {
    // Every input allowed by env_init has an initial state.
    const std::size_t ni = spec.inputs().size();
    for (std::size_t bits = 0; bits < (std::size_t{1} << ni); ++bits) {
      std::vector<bool> v(n);
      for (std::size_t k = 0; k < ni; ++k) v[static_cast<std::size_t>(spec.inputs()[k])] = (bits >> k) & 1;
      if (evaluate(env_init, v, none)) {
        EXPECT_TRUE(initial_inputs.count(inputs_of(spec, v))) << what;
      }
    }
  }
  for (std::size_t s = 0; s < c.states.size(); ++s) {
    const ControllerState& st = c.states[s];
    std::set<std::vector<bool>> answered;
    for (int t : st.successors) {
      const std::vector<bool>& next = c.states.at(static_cast<std::size_t>(t)).valuation;
      EXPECT_TRUE(evaluate(env_trans, st.valuation, next)) << what << ": edge " << s << "->" << t;
      EXPECT_TRUE(evaluate(sys_trans, st.valuation, next)) << what << ": edge " << s << "->" << t;
      EXPECT_TRUE(answered.insert(inputs_of(spec, next)).second) << what << ": two moves for one input";
    }
    // Every next input the environment may choose is answered.
    const std::size_t ni = spec.inputs().size();
    for (std::size_t bits = 0; bits < (std::size_t{1} << ni); ++bits) {
      std::vector<bool> next(n);
      for (std::size_t k = 0; k < ni; ++k) next[static_cast<std::size_t>(spec.inputs()[k])] = (bits >> k) & 1;
      if (evaluate(env_trans, st.valuation, next)) {
        EXPECT_TRUE(answered.count(inputs_of(spec, next))) << what << ": state " << s << " misses an input";
      }
    }
  }
}

}  // namespace mnemo
