// A symbolic controller served from a child process answers as the same controller in process:
// the same start, the same moves in the same order, the same valuations and goals, on a random
// walk of the restaurant; and a child that dies makes the next call throw, not the server crash.
#include <gtest/gtest.h>

#include <signal.h>

#include <random>

#include "english/compile.hpp"
#include "studio/child_process.hpp"
#include "studio/symbolic_child.hpp"
#include "synth/run_synthesis.hpp"
#include "synth/symbolic_strategy.hpp"

namespace mnemo::studio {
namespace {

SymbolicController restaurant_controller() {
  english::CompiledTask task = english::compile_task(std::string(MNEMO_SOURCE_DIR) + "/examples/restaurant/restaurant.spec");
  RunSynthesis run = synthesize_for_run(task.spec, {InitSemantics::Robotics, true});
  EXPECT_TRUE(run.result.realizable);
  return *run.result.symbolic;
}

TEST(SymbolicChild, AnswersAsTheControllerInProcess) {
  set_child_binary(MNEMO_BINARY);
  SymbolicController controller = restaurant_controller();
  SymbolicChild child(controller, std::size_t{4} << 30);
  SymbolicStrategy local(controller);
  ASSERT_EQ(child.variables(), local.variables());
  ASSERT_EQ(child.num_inputs(), local.num_inputs());
  std::optional<int> a = child.start({}, {}), b = local.start({}, {});
  ASSERT_TRUE(a && b);
  std::mt19937_64 rng(7);
  for (int step = 0; step < 300; ++step) {
    ASSERT_EQ(child.valuation(*a), local.valuation(*b)) << "step " << step;
    ASSERT_EQ(child.rank(*a), local.rank(*b));
    std::optional<std::vector<bool>> inputs = local.random_inputs(*b, rng);
    ASSERT_TRUE(inputs);
    std::vector<int> ma = child.moves(*a, *inputs), mb = local.moves(*b, *inputs);
    ASSERT_EQ(ma.size(), mb.size());
    ASSERT_FALSE(ma.empty());
    for (std::size_t k = 0; k < ma.size(); ++k) ASSERT_EQ(child.valuation(ma[k]), local.valuation(mb[k]));
    ASSERT_EQ(child.broken_assumptions(*a, *inputs).size(), 0u);
    const std::size_t pick = rng() % ma.size();
    a = ma[pick], b = mb[pick];
  }
  std::mt19937_64 one(3), two(3);  // the child draws from the seed it is sent: the same rng, the same inputs
  EXPECT_EQ(child.random_inputs(*a, one), child.random_inputs(*a, two));
}

TEST(SymbolicChild, ADeadChildMakesTheCallThrow) {
  set_child_binary(MNEMO_BINARY);
  SymbolicChild child(restaurant_controller(), std::size_t{4} << 30);
  std::optional<int> s = child.start({}, {});
  ASSERT_TRUE(s);
  ASSERT_EQ(::kill(child.pid(), SIGKILL), 0);
  EXPECT_THROW(child.moves(*s, std::vector<bool>(child.num_inputs(), false)), std::runtime_error);
  EXPECT_THROW(child.moves(*s, std::vector<bool>(child.num_inputs(), false)), std::runtime_error);
}

}  // namespace
}  // namespace mnemo::studio
