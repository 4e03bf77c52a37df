// The compiled restaurant (examples/restaurant) in the executor's terms: every column accounted for.
#include <gtest/gtest.h>

#include "english/compile.hpp"
#include "exec/task_model.hpp"
#include "ltlmop/region_map.hpp"
#include "sim/simulate.hpp"
#include "synth/synthesis.hpp"

namespace mnemo {
namespace {

TEST(TaskModel, TheCompiledRestaurantNamesEveryColumnOnce) {
  auto task = english::compile_task(std::string(MNEMO_SOURCE_DIR) + "/examples/restaurant/restaurant.spec");
  const auto& map = task.decomposition.pieces;
  ExecutionModel m = task_execution_model(task);
  EXPECT_EQ(m.sensors, (std::vector<std::string>{"truck", "customer", "order"}));
  EXPECT_EQ(m.actions, (std::vector<std::string>{"wear_tux"}));
  EXPECT_EQ(m.memory.size(), task.memories.size());
  EXPECT_FALSE(m.memory.empty());
  ASSERT_EQ(m.region_of_code.size(), task.regions.size());
  for (std::size_t code = 0; code < task.regions.size(); ++code)
    EXPECT_EQ(map.regions[static_cast<std::size_t>(m.region_of_code[code])].name, task.regions[code]);
  EXPECT_EQ(1u << m.region_bits.size() >= task.regions.size(), true);

  Controller columns;  // a controller over the spec's columns, no states needed
  columns.variables = task.spec.names();
  columns.num_inputs = task.spec.inputs().size();
  ResolvedModel resolved(m, columns);
  EXPECT_EQ(resolved.sensors.size() + resolved.actions.size() + resolved.customs.size() + resolved.memory.size() +
                resolved.region_bits.size(),
            columns.variables.size());
}

// The synthesized restaurant on the simulated robot for ten simulated minutes of random customers,
// orders and trucks: the monitor finds no step breaking the safety, the goals keep being reached.
TEST(TaskModel, TheSynthesizedRestaurantRunsTenMinutesWithoutAViolation) {
  auto task = english::compile_task(std::string(MNEMO_SOURCE_DIR) + "/examples/restaurant/restaurant.spec");
  const auto& map = task.decomposition.pieces;
  auto synth = synthesize(task.spec, {InitSemantics::Robotics, true});
  ASSERT_TRUE(synth.realizable && synth.controller);
  auto scenario = sim::parse_scenario(R"({"duration": 600, "start": {"region": "entrance"}, "events": [
      {"sensor": "truck", "random": {"mean_gap": 120, "length": 0.5}},
      {"sensor": "customer", "random": {"mean_gap": 40, "length": 0.3}},
      {"sensor": "order", "random": {"mean_gap": 25, "length": 0.2}}]})",
                                      "random.json");
  sim::SimulationOptions options;
  options.spec = &task.spec;
  options.seed = 11;
  auto r = sim::simulate(*synth.controller, task_execution_model(task), map, scenario, options);
  EXPECT_TRUE(r.violations.empty()) << r.violations.front().requirement << " at " << r.violations.front().time;
  EXPECT_GT(r.goals.size(), 5u);
  EXPECT_GT(r.memory_changes.size(), 3u);
  std::cout << "[ restaurant ] 600 simulated s in " << r.wall_seconds << " s, " << r.commits.size() << " steps, "
            << r.memory_changes.size() << " memory changes, " << r.warnings.size() << " warnings\n";
}

}  // namespace
}  // namespace mnemo
