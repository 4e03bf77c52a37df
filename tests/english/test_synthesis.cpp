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
