// BuDDy's global state: one manager at a time, re-initialized cleanly, its errors as exceptions.
#include <gtest/gtest.h>

#include "synth/bdd_manager.hpp"

using namespace mnemo;

TEST(BddManager, OneAtATimeAndReinitializable) {
  for (int round = 0; round < 3; ++round) {
    BddManager m(3);
    EXPECT_THROW(BddManager second(1), std::logic_error);
    bdd a = bdd_ithvar(BddManager::unprimed(0)), b = bdd_ithvar(BddManager::primed(2));
    EXPECT_EQ((a & b) | (a & !b), a);
  }
}

TEST(BddManager, ErrorsBecomeExceptions) {
  BddManager m(2);
  EXPECT_THROW(bdd_ithvar(99), BddError);
  // Still usable afterwards.
  bdd a = bdd_ithvar(0);
  EXPECT_EQ(a & !a, bddfalse);
}

TEST(BddManager, ManyNodesGrowTheTableAndReorderQuietly) {
  testing::internal::CaptureStdout();
  {
    BddManager m(40);
    // A function that is small in one variable order and exponential in the declared one
    // (x_k <-> x_{k+20}) forces collections and reorderings.
    bdd f = bddtrue;
    for (int k = 0; k < 20; ++k)
      f &= bdd_biimp(bdd_ithvar(BddManager::unprimed(k)), bdd_ithvar(BddManager::unprimed(k + 20)));
    EXPECT_GT(m.garbage_collections(), 0);
    EXPECT_GE(m.peak_table_nodes(), 5000);
  }
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
}

// The work measure benchmarks compare by, since seconds drift with the machine: the same operations
// in a fresh manager produce the same number of nodes, and more operations produce more.
TEST(BddManager, ProducedNodesRepeatForTheSameWork) {
  auto work = [](int pairs) {
    BddManager m(40);
    const long before = m.produced_nodes();
    bdd f = bddtrue;
    for (int k = 0; k < pairs; ++k)
      f &= bdd_biimp(bdd_ithvar(BddManager::unprimed(k)), bdd_ithvar(BddManager::unprimed(k + 20)));
    return m.produced_nodes() - before;
  };
  const long once = work(12);
  EXPECT_GT(once, 0);
  EXPECT_EQ(work(12), once);
  EXPECT_GT(work(16), once);
}

// An initial order places each proposition's pair of levels, the primed copy right below; the
// numbering of variables stays. An order that is not a permutation is refused, and BuDDy is left
// free for the next manager.
TEST(BddManager, StartsFromTheGivenOrder) {
  {
    BddManager m(3, {2, 0, 1});
    EXPECT_EQ(bdd_var2level(BddManager::unprimed(2)), 0);
    EXPECT_EQ(bdd_var2level(BddManager::primed(2)), 1);
    EXPECT_EQ(bdd_var2level(BddManager::unprimed(0)), 2);
    EXPECT_EQ(bdd_var2level(BddManager::primed(1)), 5);
    bdd a = bdd_ithvar(BddManager::unprimed(0)), c = bdd_ithvar(BddManager::primed(2));
    EXPECT_EQ(bdd_var(a & c), BddManager::primed(2));  // the topmost variable is now c's
  }
  for (const std::vector<int>& wrong : std::vector<std::vector<int>>{{0, 1}, {0, 1, 1}, {0, 1, 3}, {0, 1, 2, 0}})
    EXPECT_THROW(BddManager m(3, wrong), std::invalid_argument);
  BddManager after(3);
  EXPECT_EQ(bdd_var2level(BddManager::unprimed(2)), 4);
}
