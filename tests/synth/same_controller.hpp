// Two controllers equal column for column and state for state, for the tests that check that a
// change of engine configuration (partitioning, a raced process) leaves the controller as it was.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "automaton/controller.hpp"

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

}  // namespace mnemo::testing
