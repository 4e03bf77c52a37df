// Formula helpers the engine builds on (formula/formula.hpp).
#include <gtest/gtest.h>

#include "formula/formula.hpp"

using namespace mnemo;

// The engine partitions a relation along these leaves, so they must be the And tree's leaves, in
// order, and conjoined again mean the formula: every assignment of four variables agrees.
TEST(Formula, TopLevelConjunctsAreTheLeavesOfTheAndTree) {
  Formula a = f_atom(0), b = f_atom(1, true), c = f_atom(2), d = f_atom(3, true);
  Formula inner_or = f_or(c, f_and(a, d));
  Formula f = f_and(f_and(a, b), f_and(inner_or, f_not(f_and(c, d))));
  std::vector<Formula> leaves = top_level_conjuncts(f);
  ASSERT_EQ(leaves.size(), 4u);
  EXPECT_EQ(leaves[0], a);
  EXPECT_EQ(leaves[1], b);
  EXPECT_EQ(leaves[2], inner_or);  // an And below an Or is not top-level
  EXPECT_EQ(leaves[3]->op, Op::Not);
  for (int bits = 0; bits < 256; ++bits) {
    std::vector<bool> now(4), next(4);
    for (int v = 0; v < 4; ++v) {
      now[v] = (bits >> v) & 1;
      next[v] = (bits >> (v + 4)) & 1;
    }
    bool all = true;
    for (const Formula& leaf : leaves) all = all && evaluate(leaf, now, next);
    EXPECT_EQ(all, evaluate(f, now, next)) << bits;
  }
  EXPECT_EQ(top_level_conjuncts(a), std::vector<Formula>{a});
}
