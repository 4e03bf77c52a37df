// The executor's rules on hand-made controllers over two rooms: the re-choice on a sensor change
// during a motion (forgetting), the motionless commit, the preference for a real transition, the
// start state, and the monitor on a controller that breaks its specification.
#include <gtest/gtest.h>

#include <cmath>

#include "automaton/explicit_strategy.hpp"
#include "exec/monitor.hpp"
#include "fixtures.hpp"
#include "sim/simulate.hpp"

namespace mnemo::sim {
namespace {

using test::StateSpec;

// `order` for a moment (0.5 s to 0.6 s) while the robot, in r1, heads for r2 (about 2 s away).
Scenario short_order() {
  return parse_scenario(R"({"duration": 6, "speed": 20, "start": {"x": 60, "y": 50},
                            "events": [{"sensor": "order", "from": 0.5, "to": 0.6}]})",
                        "order.json");
}

int count_set(const SimulationResult& r, const std::string& name) {
  int n = 0;
  for (const auto& c : r.memory_changes) n += c.name == name && c.value;
  return n;
}

TEST(Executor, ASensorChangeDuringMotionMakesItChooseAgainAndForget) {
  // State 0: in r1, nothing remembered; patrol to r2 (1), or, seeing an order, go to r2 remembering it (2).
  auto c = test::order_controller({{false, false, false, {1, 2}},
                                   {false, false, true, {1}},
                                   {true, true, true, {3}},
                                   {false, true, true, {3}}});
  auto r = simulate(c, test::order_model(), test::two_rooms(), short_order());
  EXPECT_EQ(r.rechoices_during_motion, 2);  // to state 2 at 0.5 s, back to state 1 at 0.6 s
  EXPECT_EQ(count_set(r, "m_order"), 0) << "the order should be forgotten: the executor reproduces Problem 2";
  ASSERT_EQ(r.commits.size(), 1u);
  EXPECT_EQ(r.commits[0].to, 1);
  EXPECT_GT(r.commits[0].time, 0.6);
}

TEST(Executor, AMotionlessTransitionCommitsAtOnceSoTheStayThereRemembers) {
  // As above, but seeing the order makes the robot stay in r1 (state 2) while remembering it.
  auto c = test::order_controller({{false, false, false, {1, 2}},
                                   {false, false, true, {1}},
                                   {true, true, false, {3}},
                                   {false, true, true, {3}}});
  auto r = simulate(c, test::order_model(), test::two_rooms(), short_order());
  ASSERT_EQ(count_set(r, "m_order"), 1);
  EXPECT_DOUBLE_EQ(r.memory_changes[0].time, 0.5) << "committed in the tick it was chosen";
  ASSERT_GE(r.commits.size(), 2u);
  EXPECT_EQ(r.commits[0].to, 2);
  EXPECT_EQ(r.commits[1].to, 3);  // then on to r2, remembering
  EXPECT_EQ(r.trace.back().region, 1);
}

TEST(Executor, PrefersARealTransitionToTheSelfLoop) {
  auto c = test::order_controller({{false, false, false, {0, 1}}, {false, false, true, {1}}});
  auto r = simulate(c, test::order_model(), test::two_rooms(), parse_scenario(R"({"duration": 10})", "s.json"));
  ASSERT_EQ(r.commits.size(), 1u);
  EXPECT_EQ(r.commits[0].to, 1);
  EXPECT_EQ(r.trace.back().region, 1);
}

// The summary's distance is the path through the poses the run loop saw: the start, then every
// tick's row (what a real robot's run has too); from (60, 50) into r2 is at least the 40 to the face.
TEST(Executor, TheDistanceIsThePathThroughThePosesTheRunSaw) {
  auto c = test::order_controller({{false, false, false, {1}}, {false, false, true, {1}}});
  auto r = simulate(c, test::order_model(), test::two_rooms(),
                    parse_scenario(R"({"duration": 6, "speed": 20, "start": {"x": 60, "y": 50}})", "s.json"));
  ASSERT_EQ(r.trace.back().region, 1);
  double path = 0;
  Pose at{60, 50};
  for (const TraceRow& row : r.trace) {
    path += std::hypot(row.pose.x - at.x, row.pose.y - at.y);
    at = row.pose;
  }
  EXPECT_NEAR(r.distance, path, 1e-9);
  EXPECT_GE(r.distance, 40);
  EXPECT_LE(r.distance, 60);
}

TEST(Executor, StaysOnTheSelfLoopWhenItIsTheOnlyCandidate) {
  auto c = test::order_controller({{false, false, false, {0}}});
  auto r = simulate(c, test::order_model(), test::two_rooms(), parse_scenario(R"({"duration": 2})", "s.json"));
  EXPECT_TRUE(r.commits.empty());
  EXPECT_EQ(r.trace.back().state, 0);
  EXPECT_DOUBLE_EQ(r.distance, 0);
}

TEST(Executor, NoMatchingStartStateIsAClearError) {
  auto c = test::order_controller({{false, false, false, {0}}});
  auto sc = parse_scenario("{\n  \"start\": {\"region\": \"r2\"}\n}", "start.json");
  try {
    simulate(c, test::order_model(), test::two_rooms(), sc);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic().where.file, "start.json");
    EXPECT_EQ(e.diagnostic().where.line, 2);
    EXPECT_NE(render(e.diagnostic()).find("r2"), std::string::npos);
  }
}

TEST(Executor, TheStartMatchesTheSensorReadings) {
  // Two initial states in r1, one per reading of order: the robot reading order starts in the second.
  auto c = test::order_controller({{false, false, false, {0, 1}}, {true, true, false, {1}}}, {0, 1});
  auto r = simulate(c, test::order_model(), test::two_rooms(),
                    parse_scenario(R"({"duration": 1, "sensors": {"order": true}})", "s.json"));
  EXPECT_EQ(r.trace.front().state, 1);
}

TEST(Executor, ReadingsNoSuccessorAcceptsAreReportedAndWaitedOut) {
  auto c = test::order_controller({{false, false, false, {0}}});  // assumes order never comes
  auto r = simulate(c, test::order_model(), test::two_rooms(), short_order());
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("no successor"), std::string::npos);
  EXPECT_EQ(r.trace.back().state, 0);
}

TEST(Executor, AMalformedControllerIsRefusedNotRun) {
  auto c = test::order_controller({{false, false, false, {5}}});  // successor out of range
  EXPECT_THROW(simulate(c, test::order_model(), test::two_rooms(), short_order()), std::invalid_argument);
  c = test::order_controller({{false, false, false, {0}}});
  c.states[0].valuation.pop_back();
  EXPECT_THROW(simulate(c, test::order_model(), test::two_rooms(), short_order()), std::invalid_argument);
  ExecutionModel m = test::order_model();
  m.memory = {"m_odrer"};
  EXPECT_THROW(simulate(c, m, test::two_rooms(), short_order()), std::invalid_argument);
}

Gr1Spec order_spec() {
  Gr1Spec spec;
  spec.variables = {{"order", Owner::Env}, {"m_order", Owner::Sys}, {"bit0", Owner::Sys}};
  // m_order' <-> (order' | m_order), and a goal: be in r2.
  spec[Part::SysTrans].push_back({f_iff(f_atom(1, true), f_or(f_atom(0, true), f_atom(1))),
                                  {"order.spec", 7, 1, 5, "Do memo_order if and only if ..."}, 0});
  spec[Part::SysInit].push_back({f_not(f_atom(1)), {"order.spec", 3, 1, 1, ""}, -1});
  spec[Part::SysLiveness].push_back({f_atom(2), {"order.spec", 8, 1, 1, "visit r2"}, 1});
  return spec;
}

TEST(Monitor, FlagsAStepThatBreaksTheSafetyWithTimeAndStates) {
  // State 2 forgets the order it remembered: m_order falls with order false.
  auto c = test::order_controller({{false, false, false, {1}},
                                   {true, true, true, {2}},
                                   {false, false, false, {2}}});
  Gr1Spec spec = order_spec();
  SimulationOptions opts;
  opts.spec = &spec;
  auto r = simulate(c, test::order_model(), test::two_rooms(),
                    parse_scenario(R"({"duration": 8, "speed": 20, "start": {"x": 60, "y": 50},
                                      "events": [{"sensor": "order", "from": 0.1, "to": 3}]})",
                                   "s.json"),
                    opts);
  ASSERT_EQ(r.violations.size(), 1u);
  const auto& v = r.violations[0];
  EXPECT_EQ(v.from_state, 1);
  EXPECT_EQ(v.to_state, 2);
  EXPECT_GE(v.time, 3.0);
  EXPECT_EQ(v.where.line, 7);
  EXPECT_NE(v.states.find("m_order=1"), std::string::npos);
  ASSERT_FALSE(r.goals.empty());
  EXPECT_EQ(r.goals[0].text, "visit r2");
}

TEST(Monitor, AcceptsACorrectController) {
  auto c = test::order_controller({{false, false, false, {1, 2}},
                                   {false, false, true, {1}},
                                   {true, true, false, {3}},
                                   {false, true, true, {3}}});
  Gr1Spec spec = order_spec();
  SimulationOptions opts;
  opts.spec = &spec;
  auto r = simulate(c, test::order_model(), test::two_rooms(), short_order(), opts);
  EXPECT_TRUE(r.violations.empty());
  ExplicitStrategy strategy(c);
  RuntimeMonitor m(spec, strategy);
  EXPECT_FALSE(m.check_step(0, 2, 0).has_value());
  EXPECT_TRUE(m.check_step(2, 1, 0).has_value());  // remembered, then forgotten
}

}  // namespace
}  // namespace mnemo::sim
