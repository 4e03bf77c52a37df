// Random maps: overlapping rectangles, convex and star-shaped polygons inside a boundary (some with
// a hole), an obstacle, and locatives over them; every decomposition checked by the oracle.
#include <gtest/gtest.h>

#include "decompose/decomposition.hpp"
#include "oracle.hpp"
#include "random_map.hpp"

namespace mnemo::decompose {
namespace {

using test::random_map;
using test::RandomMap;

// Decomposes the random map of `seed`, with and without its locatives, checks every decomposition
// by the oracle, and returns how many there were (the others are the user's errors).
int check_random_map(const RandomMap& m, unsigned seed) {
  int decomposed = 0;
  SCOPED_TRACE(std::string("seed ").append(std::to_string(seed)));
  for (bool with_locatives : {false, true}) {
    std::vector<Locative> locatives = with_locatives ? m.locatives : std::vector<Locative>{};
    Decomposition d;
    try {
      d = decompose(m.map, locatives);
    } catch (const InputError& e) {
      // A region wholly under the pillar, or r0 and r2 so placed that nothing lies between them:
      // the errors the user would see. Anything else (a map Boost could not cut) is a failure.
      const std::string& message = e.diagnostic().message;
      EXPECT_TRUE(message.find("has no area") != std::string::npos || message.find("is empty") != std::string::npos)
          << message;
      continue;
    }
    ++decomposed;
    test::check_decomposition(m.map, locatives, d, {5.0, 40});
    // Every name is there, in the contract's order.
    auto props = m.map.proposition_regions();
    for (std::size_t i = 0; i < props.size(); ++i)
      EXPECT_EQ(d.names[i].name, m.map.regions[static_cast<std::size_t>(props[i])].name);
    for (std::size_t i = 0; i < locatives.size(); ++i)
      EXPECT_EQ(d.names[props.size() + i].name, locatives[i].name());
    // Codes follow the covering names: uncovered pieces (others) last.
    for (int k = 0; k + 1 < d.piece_count(); ++k)
      EXPECT_LE(d.covered_by[static_cast<std::size_t>(k)], d.covered_by[static_cast<std::size_t>(k + 1)]);
    // Deterministic: the same input gives the same pieces.
    Decomposition again = decompose(m.map, locatives);
    EXPECT_EQ(decomposed_regions_text(again), decomposed_regions_text(d));
  }
  return decomposed;
}

int check_random_map(unsigned seed) { return check_random_map(random_map(seed), seed); }

TEST(DecomposeRandom, PiecesAreTheArrangementOfTheNames) {
  int decomposed = 0;
  for (unsigned seed = 1; seed <= 24; ++seed) decomposed += check_random_map(seed);
  EXPECT_GE(decomposed, 40);
}

// Issue #31: locatives whose references are the obstacle (near it, between it and a region), cut
// from the free space and right by the oracle's points.
TEST(DecomposeRandom, LocativesAroundTheObstacle) {
  int decomposed = 0;
  for (unsigned seed = 1; seed <= 24; ++seed) {
    RandomMap m = random_map(seed);
    m.locatives = {{Locative::Kind::Near, "pillar", "", kNearDistance, {"task.spec", 1, 1, 11, "near pillar"}},
                   {Locative::Kind::Between, "pillar", "r1", 0, {"task.spec", 2, 1, 18, "between pillar and r1"}}};
    decomposed += check_random_map(m, seed);
  }
  EXPECT_GE(decomposed, 36);
}

// Maps on which Boost's overlay went wrong without throwing: 116 and 245 got a piece whose outline
// crosses itself (found by decompose/piece_check.hpp, and right when cut again from areas moved a
// little); 80 and 320 lost most of `between` to a failed union (locative.cpp no longer takes one);
// on 76 the oracle's own overlap test failed (oracle.cpp now confirms an overlap by a point).
// Seed 181 still gets two pieces that overlap by about 0.05 % of the map.
TEST(DecomposeRandom, MapsBoostGotWrongAreRight) {
  for (unsigned seed : {76u, 80u, 116u, 245u, 320u}) EXPECT_EQ(check_random_map(seed), 2) << "seed " << seed;
}

}  // namespace
}  // namespace mnemo::decompose
