// Issue #27 on its own six-room map (tests/english/six_rooms/: lobby, hall, pharmacy below, lab,
// ward1, ward2 above): the two tasks of the issue, simulated with the eager strategy (the default)
// and with the standard one, explicit and symbolic.
//   patrol.spec      "Infinitely often call." + "Patrol lab and ward1.": with no call at all the
//                    eager robot enters lab and ward1 again and again (the standard one stays).
//   after_call.spec  "Stay in lobby until you have sensed call." + "Repeatedly visit ward2.": with
//                    a 0.2 s call every 30 s the eager robot reaches ward2 within seconds of the
//                    first call, never turns back during a motion, and stays in ward2 (each tick
//                    there meets the goal).
// The ablation: without the stay-there conditions the call is forgotten (the paper's problem 2);
// with LTLMoP's re-choice during motion (the executor without keep_started_moves) and the
// standard strategy, the pulse's end turns the robot back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "english/compile.hpp"
#include "exec/task_model.hpp"
#include "ltlmop/region_map.hpp"
#include "sim/simulate.hpp"
#include "synth/run_synthesis.hpp"
#include "synth/symbolic_strategy.hpp"
#include "automaton/explicit_strategy.hpp"

namespace mnemo::english {
namespace {

const std::string kFolder = std::string(MNEMO_SOURCE_DIR) + "/tests/english/";

struct Setup {
  StrategyKind strategy = StrategyKind::Eager;
  bool stay_there = true;
  bool symbolic = false;
  bool keep_started_moves = true;
  bool by_steps = false;  // the eager layers ranked by steps, the map's distances left out
};

struct Outcome {
  sim::SimulationResult result;
  std::vector<std::pair<double, std::string>> entries;  // rooms entered, with the times
  int count(const std::string& room) const {
    return static_cast<int>(std::count_if(entries.begin(), entries.end(), [&](const auto& e) { return e.second == room; }));
  }
  double first(const std::string& room) const {
    for (const auto& e : entries)
      if (e.second == room) return e.first;
    return -1;
  }
};

Outcome simulate_task(std::string spec, std::string scenario, const Setup& setup) {
  if (spec.find('/') == std::string::npos) spec = "six_rooms/" + spec, scenario = "six_rooms/" + scenario;
  CompileOptions compile;
  compile.stay_there = setup.stay_there;
  CompiledTask task = compile_task(kFolder + spec, compile);
  if (setup.by_steps) task.spec.move_costs.clear();
  RunSynthesisOptions options;
  options.symbolic = setup.symbolic;
  options.strategy = setup.strategy;
  RunSynthesis run = synthesize_for_run(task.spec, options);
  if (!run.result.realizable) throw std::runtime_error(spec + " should be realizable");
  ExecutionModel model = task_execution_model(task);
  model.keep_started_moves = setup.keep_started_moves;
  const ltlmop::RegionMap map(task.decomposition.pieces);
  sim::SimulationOptions sim_options;
  sim_options.spec = &task.spec;
  const sim::Scenario story = sim::read_scenario(kFolder + scenario);
  Outcome out;
  if (setup.symbolic) {
    SymbolicStrategy strategy(*run.result.symbolic);
    out.result = sim::simulate(strategy, model, map, story, sim_options);
  } else {
    ExplicitStrategy strategy(*run.result.controller);
    out.result = sim::simulate(strategy, model, map, story, sim_options);
  }
  int last = -1;
  for (const sim::TraceRow& row : out.result.trace) {
    if (row.region < 0 || row.region == last) continue;
    if (last >= 0) out.entries.emplace_back(row.time, map.regions[static_cast<std::size_t>(row.region)].name);
    last = row.region;
  }
  return out;
}

TEST(EagerBehaviour, APatrolNothingTiesToTheCallGoesOnWithNoCall) {
  for (bool symbolic : {false, true}) {
    SCOPED_TRACE(symbolic ? "symbolic" : "explicit");
    const Outcome eager = simulate_task("patrol.spec", "no_call.json", {StrategyKind::Eager, true, symbolic});
    EXPECT_TRUE(eager.result.violations.empty());
    EXPECT_GE(eager.count("lab"), 10) << "600 s with no call";
    EXPECT_GE(eager.count("ward1"), 10);
    const Outcome standard = simulate_task("patrol.spec", "no_call.json", {StrategyKind::Standard, true, symbolic, false});
    std::printf("patrol, no call, 600 s (%s): eager enters lab %d and ward1 %d times, %zu goals; standard %d and %d, %zu goals\n",
                symbolic ? "symbolic" : "explicit", eager.count("lab"), eager.count("ward1"), eager.result.goals.size(),
                standard.count("lab"), standard.count("ward1"), standard.result.goals.size());
    EXPECT_GT(eager.result.goals.size(), 2 * standard.result.goals.size() + 10);
  }
}

TEST(EagerBehaviour, Ward2IsReachedWithinSecondsOfEachShortCallAndNoMoveTurnsBack) {
  for (bool symbolic : {false, true}) {
    SCOPED_TRACE(symbolic ? "symbolic" : "explicit");
    const Outcome eager = simulate_task("after_call.spec", "calls.json", {StrategyKind::Eager, true, symbolic});
    EXPECT_TRUE(eager.result.violations.empty());
    ASSERT_FALSE(eager.entries.empty()) << "the robot never left the lobby";
    EXPECT_GE(eager.entries.front().first, 10) << "it left the lobby before the first call (10 s)";
    const double ward2 = eager.first("ward2");
    ASSERT_GE(ward2, 0) << "ward2 never reached";
    EXPECT_LT(ward2, 10 + 15) << "ward2 is two rooms from the lobby: seconds, not minutes";
    // And stays: every tick in ward2 meets the goal, and leaving would only cost a way back (the
    // eager layers rank by the map's distances: staying is the cheapest move that meets it).
    EXPECT_EQ(eager.entries.back().second, "ward2");
    EXPECT_EQ(eager.result.rechoices_during_motion, 0);
    std::printf("after the call (%s): ward2 first at %.1f s, entered %d times, %d re-choices during motion\n",
                symbolic ? "symbolic" : "explicit", ward2, eager.count("ward2"), eager.result.rechoices_during_motion);
  }
}

// The ablation of the stays and of the kept move: the robot still reaches ward2 with both; without
// the stays the call is forgotten when it ends during the first motion, and with LTLMoP's re-choice
// and the standard strategy every pulse's end makes the robot choose again during its motion.
TEST(EagerBehaviour, AblationForgettingWithoutTheStaysAndTurningBackWithTheStandardRules) {
  const Outcome both = simulate_task("after_call.spec", "calls.json", {});
  const Outcome no_stays = simulate_task("after_call.spec", "calls.json", {StrategyKind::Eager, false});
  const Outcome standard = simulate_task("after_call.spec", "calls.json", {StrategyKind::Standard, true, false, false});
  std::printf("ablation, ward2 entries in 600 s: eager with stays %d (%d re-choices), without stays %d (%d), "
              "standard strategy and re-choice %d (%d)\n",
              both.count("ward2"), both.result.rechoices_during_motion, no_stays.count("ward2"),
              no_stays.result.rechoices_during_motion, standard.count("ward2"), standard.result.rechoices_during_motion);
  EXPECT_GE(both.count("ward2"), 1);
  EXPECT_EQ(both.result.rechoices_during_motion, 0);
  EXPECT_LT(no_stays.count("ward2"), both.count("ward2")) << "without the stays a call ending in motion is lost";
  EXPECT_GT(standard.result.rechoices_during_motion, 0) << "the standard rules turn back when a pulse ends";
  EXPECT_LT(standard.count("ward2"), both.count("ward2"));
}

// The shortest route (detour/: start, b, c and dock in a row, a large yard below touching all four):
// ranked by steps the robot goes start -> yard -> dock (two steps), ranked by the map's distances
// start -> b -> c -> dock (three steps, the shorter way), and reaches the dock sooner having
// travelled less; both patrol with no violation.
TEST(EagerBehaviour, TheShortestRouteInTheMapNotTheFewestSteps) {
  for (bool symbolic : {false, true}) {
    SCOPED_TRACE(symbolic ? "symbolic" : "explicit");
    const Outcome distance = simulate_task("detour/patrol.spec", "detour/quiet.json", {StrategyKind::Eager, true, symbolic});
    const Outcome steps = simulate_task("detour/patrol.spec", "detour/quiet.json", {StrategyKind::Eager, true, symbolic, true, true});
    EXPECT_TRUE(distance.result.violations.empty());
    EXPECT_TRUE(steps.result.violations.empty());
    ASSERT_GE(distance.entries.size(), 3u);
    EXPECT_EQ(distance.entries[0].second, "b");
    EXPECT_EQ(distance.entries[1].second, "c");
    EXPECT_EQ(distance.entries[2].second, "dock");
    EXPECT_EQ(distance.count("yard"), 0);
    ASSERT_GE(steps.entries.size(), 2u);
    EXPECT_EQ(steps.entries[0].second, "yard");
    EXPECT_EQ(steps.entries[1].second, "dock");
    EXPECT_LT(distance.first("dock"), steps.first("dock"));
    EXPECT_GT(distance.result.goals.size(), steps.result.goals.size());
    std::printf("detour (%s), 120 s: by distance the dock first at %.1f s, %zu goals, %.0f units travelled; "
                "by steps at %.1f s, %zu goals, %.0f units\n",
                symbolic ? "symbolic" : "explicit", distance.first("dock"), distance.result.goals.size(),
                distance.result.distance, steps.first("dock"), steps.result.goals.size(), steps.result.distance);
  }
}

}  // namespace
}  // namespace mnemo::english
