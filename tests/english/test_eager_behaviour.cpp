// Issue #27 on its own six-room map (tests/english/six_rooms/: lobby, hall, pharmacy below, lab,
// ward1, ward2 above): the two tasks of the issue, simulated with the eager strategy (the default)
// and with the standard one, explicit and symbolic.
//   patrol.spec      "Infinitely often call." + "Patrol lab and ward1.": with no call at all the
//                    eager robot enters lab and ward1 again and again (the standard one stays).
//   after_call.spec  "Stay in lobby until you have sensed call." + "Repeatedly visit ward2.": with
//                    a 0.2 s call every 30 s the eager robot reaches ward2 within seconds of the
//                    first call and never turns back during a motion.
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

const std::string kFolder = std::string(MNEMO_SOURCE_DIR) + "/tests/english/six_rooms/";

struct Setup {
  StrategyKind strategy = StrategyKind::Eager;
  bool stay_there = true;
  bool symbolic = false;
  bool keep_started_moves = true;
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

Outcome simulate_task(const std::string& spec, const std::string& scenario, const Setup& setup) {
  CompileOptions compile;
  compile.stay_there = setup.stay_there;
  CompiledTask task = compile_task(kFolder + spec, compile);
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
    EXPECT_GE(eager.count("ward2"), 10) << "and again and again";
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
  EXPECT_GE(both.count("ward2"), 10);
  EXPECT_EQ(both.result.rechoices_during_motion, 0);
  EXPECT_LT(no_stays.count("ward2"), both.count("ward2")) << "without the stays a call ending in motion is lost";
  EXPECT_GT(standard.result.rechoices_during_motion, 0) << "the standard rules turn back when a pulse ends";
  EXPECT_LT(standard.count("ward2"), both.count("ward2"));
}

}  // namespace
}  // namespace mnemo::english
