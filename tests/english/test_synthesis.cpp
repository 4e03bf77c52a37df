// Compiled tasks under synthesis with LTLMoP's (robotics) semantics: the restaurant is realizable
// with its stays, the realizable LTLMoP examples are realizable, unsynth_simple is not.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "english/compile.hpp"
#include "synth/synthesis.hpp"
#include "task_files.hpp"

namespace mnemo::english {
namespace {

bool realizable(const CompiledTask& t) { return synthesize(t.spec, {InitSemantics::Robotics, false}).realizable; }

TEST(Synthesis, RestaurantIsRealizableWithTheStays) {
  std::string dir = testing::restaurant_dir();
  EXPECT_TRUE(realizable(compile_task(dir + "/restaurant.spec")));
  EXPECT_TRUE(realizable(compile_task(dir + "/restaurant.spec", {std::nullopt, false})));
  EXPECT_TRUE(realizable(compile_task(dir + "/restaurant_explicit.spec")));
}

// Problem 2: with the stays, every step of the controller in which the memory of an order turns
// true is motionless, so LTLMoP's executor commits it at once; without them some are not.
int moving_settings(const CompiledTask& t, const std::string& memory, const std::string& sensor) {
  SynthesisResult r = synthesize(t.spec, {InitSemantics::Robotics, true});
  EXPECT_TRUE(r.realizable);
  if (!r.controller) return -1;
  const Controller& c = *r.controller;
  int m = *c.column(memory), s = *c.column(sensor);
  std::vector<int> bits;
  for (const char* b : {"bit0", "bit1", "bit2"}) bits.push_back(*c.column(b));
  int moving = 0;
  for (const auto& from : c.states)
    for (int next : from.successors) {
      const auto& to = c.states[static_cast<std::size_t>(next)];
      if (from.valuation[static_cast<std::size_t>(m)] || !to.valuation[static_cast<std::size_t>(s)]) continue;
      for (int b : bits)
        if (from.valuation[static_cast<std::size_t>(b)] != to.valuation[static_cast<std::size_t>(b)]) {
          ++moving;
          break;
        }
    }
  return moving;
}

TEST(Synthesis, StayThereMakesTheSettingStepMotionless) {
  std::string spec = testing::restaurant_dir() + "/restaurant.spec";
  EXPECT_EQ(moving_settings(compile_task(spec), "m_order_kitchen", "order"), 0);
  EXPECT_EQ(moving_settings(compile_task(spec), "m_truck", "truck"), 0);
  EXPECT_GT(moving_settings(compile_task(spec, {std::nullopt, false}), "m_order_kitchen", "order"), 0);
}

std::string corpus(const std::string& rel) { return std::string(MNEMO_SHARED_DIR) + "/corpus/ltlmop/" + rel; }

TEST(Synthesis, CorpusVerdictsAreLtlmops) {
  if (!std::filesystem::exists(corpus(""))) GTEST_SKIP() << "no LTLMoP corpus at " << corpus("");
  for (const char* rel : {"DeliverMeals/meals.spec", "firefighting/firefighting.spec", "lineFollower/linefollower.spec",
                          "robotWaiter/robotWaiter.spec"})
    EXPECT_TRUE(realizable(compile_task(corpus(rel)))) << rel;
  EXPECT_FALSE(realizable(compile_task(corpus("unsynth/unsynth_simple.spec"))));
  // LTLMoP's hideandseek hides "between Tree and Wall", two obstacles (issue #31); older copies of
  // the corpus lack it (HideAndSeekShapedTask below is the same shape on a map of its own).
  if (std::filesystem::exists(corpus("hideandseek/hideandseek.spec"))) {
    EXPECT_TRUE(realizable(compile_task(corpus("hideandseek/hideandseek.spec"))));
  }
}

// Issue #31: hideandseek's shape, on a map written here: a parking lot, two obstacles (a tree and a
// wall) with free space between them, and a closet. The locative names the two obstacles; the task
// compiles, synthesizes, and the hiding place is free space only.
TEST(Synthesis, HideAndSeekShapedTask) {
  testing::TaskDir d;
  {
    std::ofstream map(d.path("park.regions"));
    map << "Obstacles: # Names of regions to treat as obstacles\nTree\nWall\n\n"
        << "Regions: # Name, Type, Pos X, Pos Y, Width, Height, Color R, Color G, Color B\n"
        << "boundary\trect\t0\t0\t1000\t600\t192\t192\t192\n"
        << "Parking\trect\t0\t0\t200\t200\t255\t165\t0\n"
        << "Closet\trect\t0\t400\t200\t200\t160\t32\t240\n"
        << "Tree\trect\t600\t100\t60\t60\t0\t128\t0\n"
        << "Wall\trect\t800\t100\t150\t40\t0\t0\t255\n";
  }
  std::ofstream(d.path("hide.spec"))
      << "======== SETTINGS ========\n\nActions:\nhide, 1\n\nRegionFile:\npark.regions\n\n"
      << "Sensors:\nhear_counting, 1\n\n======== SPECIFICATION ========\n\nSpec:\n"
      << "Environment starts with not hear_counting\n"
      << "Robot starts in Parking\n"
      << "Robot starts with not hide\n"
      << "If you are sensing hear_counting then visit between Tree and Wall\n"
      << "Visit Closet\n"
      << "Do hide if and only if you are in between Tree and Wall\n";
  CompiledTask t = compile_task(d.path("hide.spec"));
  EXPECT_TRUE(realizable(t));
  const int between = t.decomposition.find("between$Tree$and$Wall$");
  ASSERT_GE(between, 0);
  EXPECT_FALSE(t.decomposition.names[static_cast<std::size_t>(between)].pieces.empty());
  for (int k : t.decomposition.names[static_cast<std::size_t>(between)].pieces) {
    const auto& piece = t.decomposition.pieces.regions[static_cast<std::size_t>(t.decomposition.piece_region[static_cast<std::size_t>(k)])];
    EXPECT_FALSE(piece.obstacle);
    for (const auto& p : piece.outline) {
      EXPECT_GE(p.x, 660 - 1e-6);  // right of the tree
      EXPECT_LE(p.x, 950 + 1e-6);  // within the pair's hull
    }
  }
}

}  // namespace
}  // namespace mnemo::english
