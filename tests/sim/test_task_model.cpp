// The compiled restaurant (examples/restaurant) in the executor's terms: every column accounted for.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "english/compile.hpp"
#include "exec/task_model.hpp"
#include "ltlmop/region_map.hpp"
#include "sim/report.hpp"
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
  // A step that changes no proposition only moves on to the next goal; the summary counts them apart
  // from the steps that move the robot, switch an action or set a memory.
  std::size_t goal_only = 0;
  for (const sim::Commit& c : r.commits) {
    const bool same = synth.controller->states[static_cast<std::size_t>(c.from)].valuation ==
                      synth.controller->states[static_cast<std::size_t>(c.to)].valuation;
    EXPECT_EQ(c.goal_only, same) << "commit at " << c.time;
    goal_only += same ? 1 : 0;
    if (!c.goal_only) continue;
    for (const auto& m : r.memory_changes) EXPECT_NE(m.time, c.time) << m.name << " changed in a goal-only step";
    for (const auto& a : r.action_changes) EXPECT_NE(a.time, c.time) << a.name << " switched in a goal-only step";
  }
  EXPECT_GT(goal_only, 0u);
  EXPECT_LT(goal_only, r.commits.size());
  auto summary = nlohmann::json::parse(sim::summary_json(r, map));
  EXPECT_EQ(summary.at("commits").get<std::size_t>(), r.commits.size());
  EXPECT_EQ(summary.at("commits_goal_only").get<std::size_t>(), goal_only);
  std::cout << "[ restaurant ] 600 simulated s in " << r.wall_seconds << " s, " << r.commits.size() << " steps, "
            << r.memory_changes.size() << " memory changes, " << r.warnings.size() << " warnings\n";
}

}  // namespace
}  // namespace mnemo
