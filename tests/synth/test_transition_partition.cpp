// A partitioned transition relation quantifies and restricts exactly as the monolithic one: random
// conjuncts over few variables, random targets and states, every cluster budget from one conjunct
// per cluster to one cluster.
#include <gtest/gtest.h>

#include <random>

#include "synth/bdd_manager.hpp"
#include "synth/transition_partition.hpp"

using namespace mnemo;

namespace {

// A random function of a few of the variables 0..n-1 (a random DNF of short cubes).
bdd random_function(std::mt19937& rng, int n) {
  std::uniform_int_distribution<int> var(0, n - 1), coin(0, 1), terms(1, 3), width(1, 3);
  bdd f = bddfalse;
  for (int t = terms(rng); t > 0; --t) {
    bdd c = bddtrue;
    for (int w = width(rng); w > 0; --w) c &= coin(rng) ? bdd_ithvar(var(rng)) : bdd_nithvar(var(rng));
    f |= c;
  }
  return coin(rng) ? f : !f;
}

}  // namespace

TEST(TransitionPartition, SameAsMonolithic) {
  std::mt19937 rng(2024);
  const int props = 5;  // 10 BuDDy variables
  BddManager manager(props);
  const int n = 2 * props;
  std::uniform_int_distribution<int> coin(0, 1);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<bdd> conjuncts;
    for (int k = std::uniform_int_distribution<int>(0, 6)(rng); k > 0; --k) conjuncts.push_back(random_function(rng, n));
    std::vector<int> quantified;
    for (int v = 0; v < n; ++v)
      if (rng() % 3 == 0) quantified.push_back(v);
    bdd whole = bddtrue, cube = bddtrue;
    for (const bdd& c : conjuncts) whole &= c;
    for (int v : quantified) cube &= bdd_ithvar(v);
    const bdd q = random_function(rng, n);
    for (int budget : {1, 8, 30, 1000000}) {
      TransitionPartition p(conjuncts, quantified, budget);
      EXPECT_EQ(p.exists_and(q), bdd_appex(whole, q, bddop_and, cube)) << "trial " << trial << " budget " << budget;
      EXPECT_EQ(p.forall_implies(q), bdd_appall(whole, q, bddop_imp, cube)) << "trial " << trial << " budget " << budget;
      EXPECT_EQ(p.whole(), whole) << "trial " << trial << " budget " << budget;
      // A state: every current-state (even) variable fixed at random.
      bdd state = bddtrue;
      for (int v = 0; v < n; v += 2) state &= coin(rng) ? bdd_ithvar(v) : bdd_nithvar(v);
      EXPECT_EQ(p.restricted_to(state), bdd_restrict(whole, state)) << "trial " << trial << " budget " << budget;
    }
  }
}
