// Compiled tasks under synthesis with LTLMoP's (robotics) semantics: the restaurant is realizable
// with its stays, the realizable LTLMoP examples are realizable, unsynth_simple is not.
#include <gtest/gtest.h>

#include <filesystem>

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
}

}  // namespace
}  // namespace mnemo::english
