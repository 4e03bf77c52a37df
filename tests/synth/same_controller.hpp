// Two controllers equal column for column and state for state, for the tests that check that a
// change of engine configuration (partitioning, a raced process, the starting order) leaves the
// controller as it was.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "automaton/controller.hpp"
#include "synth/synthesis.hpp"

namespace mnemo::testing {

inline void expect_same_controller(const Controller& a, const Controller& b, const std::string& what) {
  EXPECT_EQ(a.variables, b.variables) << what;
  EXPECT_EQ(a.num_inputs, b.num_inputs) << what;
  EXPECT_EQ(a.initial, b.initial) << what;
  ASSERT_EQ(a.states.size(), b.states.size()) << what;
  for (std::size_t s = 0; s < a.states.size(); ++s) {
    EXPECT_EQ(a.states[s].valuation, b.states[s].valuation) << what << " state " << s;
    EXPECT_EQ(a.states[s].rank, b.states[s].rank) << what << " state " << s;
    EXPECT_EQ(a.states[s].successors, b.states[s].successors) << what << " state " << s;
  }
}

// The same verdict, and the same controller where there is one.
inline void expect_same_result(const SynthesisResult& a, const SynthesisResult& b, const std::string& what) {
  ASSERT_EQ(a.realizable, b.realizable) << what;
  ASSERT_EQ(a.controller.has_value(), b.controller.has_value()) << what;
  if (a.controller) expect_same_controller(*a.controller, *b.controller, what);
}

}  // namespace mnemo::testing
