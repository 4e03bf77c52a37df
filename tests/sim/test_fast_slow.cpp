// `fastslow: True` end to end (english/fast_slow.hpp, exec/completion.hpp, exec/fast_slow_tick.cpp):
// the formulas against what LTLMoP's specCompiler writes for the same task (hand-derived from its
// fast-slow fragments, createJTLVinput.py's createIA* and parseEnglishToLTL's fastslow branches),
// realizability, the simulator with an action that takes 2 s and moves that take their time, random
// small fast-slow tasks whose every controller the explicit verifier passes and whose runs the
// monitor finds clean, and the located errors of bad durations.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <nlohmann/json.hpp>
#include <set>

#include "english/compile.hpp"
#include "english/explain.hpp"
#include "exec/completion.hpp"
#include "exec/task_model.hpp"
#include "explicit/explicit.hpp"
#include "robot/robot_config.hpp"
#include "sim/scenario.hpp"
#include "sim/simulate.hpp"
#include "support/shell.hpp"
#include "support/temp_folder.hpp"
#include "synth/synthesis.hpp"

namespace mnemo {
namespace {

// The completions alone: an action's follows its command after the duration, restarting when the
// command changes back and forth; one the robot reports is read from the robot; where the robot is
// stays the last region while it is in none.
struct FixedSensors : SensorHandler {
  std::map<std::string, bool> values;
  bool read(const std::string& s) override { return values[s]; }
};
struct FixedPose : PoseHandler {
  int at = 0;
  Pose pose() const override { return {}; }
  int region() const override { return at; }
};

TEST(CompletionSensors, FollowTheCommandAfterTheDurationAndTheRobotWhereItIs) {
  ExecutionModel m;
  m.region_props = {"a", "b"};
  m.region_of_code = {3, 5};
  m.fast_slow.enabled = true;
  m.fast_slow.region_done = {"a_rc", "b_rc"};
  m.fast_slow.action_done = {{"light", "light_ac"}, {"arm", "arm_ac"}};
  m.fast_slow.action_seconds = {{"light", 2}};
  m.fast_slow.reported = {"arm_ac"};
  FixedSensors robot;
  FixedPose pose;
  pose.at = 3;
  CompletionSensors c(robot, pose, m);
  c.set_time(0);
  c.commanded("light", true);
  EXPECT_FALSE(c.read("light_ac"));
  c.set_time(1.5);
  c.commanded("light", false);  // back before it was done: nothing pending
  c.commanded("light", true);   // and on again: the 2 s count from now
  c.set_time(3.4);
  EXPECT_FALSE(c.read("light_ac"));
  c.set_time(3.5);
  EXPECT_TRUE(c.read("light_ac"));
  robot.values["arm_ac"] = true;  // the robot says so, whatever was commanded
  EXPECT_TRUE(c.read("arm_ac"));
  EXPECT_TRUE(c.read("a_rc"));
  EXPECT_FALSE(c.read("b_rc"));
  pose.at = -1;  // on the border: still in a
  EXPECT_TRUE(c.read("a_rc"));
  pose.at = 5;
  EXPECT_TRUE(c.read("b_rc"));
  EXPECT_FALSE(c.read("a_rc"));
}

// Tasks over the tutorial's map (hall | kitchen | office in a row), one proposition per region as
// LTLMoP names them without bits (or on bits), action `light`, sensor `bell`, in the test's folder.
class FastSlow : public test_support::TempFolder {
 protected:
  void SetUp() override {
    TempFolder::SetUp();
    std::filesystem::copy_file(std::string(MNEMO_SOURCE_DIR) + "/examples/tutorial/house.regions", path("house.regions"));
  }
  english::CompiledTask compile(const std::vector<std::string>& spec, bool bits = false) const {
    std::string text = "======== SETTINGS ========\n\nActions:\nlight, 1\n\nCompileOptions:\nparser: memory\n";
    text += std::string("use_region_bit_encoding: ") + (bits ? "True" : "False") + "\ndecompose: False\nfastslow: True\n\n";
    text += "RegionFile:\nhouse.regions\n\nSensors:\nbell, 1\n\n======== SPECIFICATION ========\n\nSpec:\n";
    for (const auto& line : spec) text += line + "\n";
    return english::compile_task(write("task.spec", text));
  }
};

// a <-> b on every valuation of their atoms where `context` holds.
bool equivalent(const Formula& a, const Formula& b, int num_vars, const Formula& context = f_true()) {
  std::set<std::pair<int, bool>> atoms;
  for (const Formula& f : {a, b, context}) for_each_atom(f, [&](int v, bool p) { atoms.insert({v, p}); });
  const std::vector<std::pair<int, bool>> list(atoms.begin(), atoms.end());
  std::vector<bool> now(static_cast<std::size_t>(num_vars)), next(static_cast<std::size_t>(num_vars));
  for (std::uint64_t m = 0; m < (std::uint64_t{1} << list.size()); ++m) {
    for (std::size_t k = 0; k < list.size(); ++k)
      (list[k].second ? next : now)[static_cast<std::size_t>(list[k].first)] = (m >> k) & 1;
    if (evaluate(context, now, next) && evaluate(a, now, next) != evaluate(b, now, next)) return false;
  }
  return true;
}

// The variables of the compiled house task, by name.
struct HouseVars {
  explicit HouseVars(const Gr1Spec& spec) : spec_(spec) {}
  Formula operator()(const std::string& name, bool primed = false) const {
    auto v = spec_.find(name);
    EXPECT_TRUE(v) << "no variable " << name;
    return f_atom(v.value_or(0), primed);
  }
  const Gr1Spec& spec_;
};

Formula exactly_one(const std::vector<Formula>& props) {
  std::vector<Formula> cases;
  for (std::size_t i = 0; i < props.size(); ++i) {
    std::vector<Formula> only;
    for (std::size_t j = 0; j < props.size(); ++j) only.push_back(i == j ? props[j] : f_not(props[j]));
    cases.push_back(f_and(only));
  }
  return f_or(cases);
}

// The background LTLMoP's specCompiler writes with fastslow and without bits, for regions hall,
// kitchen, office (hall~kitchen~office) and one action, against what mnemo compiles. LTLMoP's
// formulas as its fragments write them, in its own names (e.hall_rc, s.hall, e.light_ac).
TEST_F(FastSlow, TheFormulasAreLtlmopsForTheSameTask) {
  auto task = compile({"Robot starts in hall.", "Repeatedly visit kitchen."});
  const Gr1Spec& spec = task.spec;
  const std::string words = english::explain(task);
  EXPECT_NE(words.find("light_ac: light is done"), std::string::npos) << words;
  EXPECT_NE(words.find("where the robot is: hall_rc kitchen_rc office_rc"), std::string::npos) << words;
  HouseVars v(spec);
  const int n = spec.num_vars();
  const std::vector<std::string> rooms = {"hall", "kitchen", "office"};
  const std::vector<std::pair<int, int>> adjacent = {{0, 1}, {1, 0}, {1, 2}, {2, 1}};
  auto s = [&](int i, bool p = false) { return v(rooms[static_cast<std::size_t>(i)], p); };
  auto rc = [&](int i, bool p = false) { return v(rooms[static_cast<std::size_t>(i)] + "_rc", p); };
  std::vector<Formula> s_now, s_next, rc_now, rc_next;
  for (int i = 0; i < 3; ++i) s_now.push_back(s(i)), s_next.push_back(s(i, true)), rc_now.push_back(rc(i)), rc_next.push_back(rc(i, true));
  EXPECT_EQ(task.fast_slow.action_done, (std::vector<std::pair<std::string, std::string>>{{"light", "light_ac"}}));
  EXPECT_EQ(task.fast_slow.region_done, (std::vector<std::string>{"hall_rc", "kitchen_rc", "office_rc"}));
  for (const auto& name : {"bell", "light_ac", "hall_rc", "kitchen_rc", "office_rc"})
    EXPECT_EQ(spec.variables[static_cast<std::size_t>(*spec.find(name))].owner, Owner::Env) << name;

  // EnvInit: createIAInitialEnvRegionFragment, and "robot starts in hall" copied onto e.hall_rc.
  EXPECT_TRUE(equivalent(spec.conjunction(Part::EnvInit), f_and(exactly_one(rc_now), rc(0)), n));

  // EnvTrans: createIAEnvTopologyFragment.
  std::vector<Formula> env_trans;
  for (int i = 0; i < 3; ++i) env_trans.push_back(f_implies(f_and(rc(i), s(i)), rc(i, true)));  // [](rc_i & s_i -> rc_i')
  for (auto [i, j] : adjacent) env_trans.push_back(f_implies(f_and(rc(i), s(j)), f_or(rc(i, true), rc(j, true))));
  for (int i = 0; i < 3; ++i) {  // [](rc_i' <-> !(others'))
    std::vector<Formula> others;
    for (int k = 0; k < 3; ++k)
      if (k != i) others.push_back(rc(k, true));
    env_trans.push_back(f_iff(rc(i, true), f_not(f_or(others))));
  }
  env_trans.push_back(f_implies(f_and(v("light_ac"), v("light")), v("light_ac", true)));
  env_trans.push_back(f_implies(f_and(f_not(v("light_ac")), f_not(v("light"))), f_not(v("light_ac", true))));
  env_trans.push_back(exactly_one(rc_next));
  // Both read from states where the robot's command and place are valid codes (init and trans keep them).
  const Formula valid_now = f_and(exactly_one(s_now), exactly_one(rc_now));
  EXPECT_TRUE(equivalent(spec.conjunction(Part::EnvTrans), f_and(env_trans), n, valid_now));

  // EnvLiveness: createIASysPropImpliesEnvPropLivenessFragment. Regions: one liveness as LTLMoP's;
  // the action's: LTLMoP's disjunction, which mnemo writes once per action (one action here).
  std::vector<Formula> moves;
  for (int i = 0; i < 3; ++i) moves.push_back(f_or(f_and(s(i), rc(i, true)), f_and(s(i), f_not(s(i, true)))));
  const Formula light = v("light"), light_next = v("light", true), ac_next = v("light_ac", true);
  const Formula action = f_or({f_and(light, ac_next), f_and(f_not(light), f_not(ac_next)), f_and(light, f_not(light_next)),
                               f_and(f_not(light), light_next)});
  ASSERT_EQ(spec[Part::EnvLiveness].size(), 2u);
  EXPECT_TRUE(equivalent(spec[Part::EnvLiveness][0].formula, f_or(moves), n, valid_now));
  EXPECT_TRUE(equivalent(spec[Part::EnvLiveness][1].formula, action, n, valid_now));

  // SysInit: s.hall and the mutual exclusion (createInitialRegionFragment); mnemo adds that the robot
  // heads where it is at the start, which env_init's e.hall_rc makes the same here.
  EXPECT_TRUE(equivalent(spec.conjunction(Part::SysInit), f_and(s(0), exactly_one(s_now)), n, spec.conjunction(Part::EnvInit)));

  // SysTrans: createIASysTopologyFragment ([](rc_i' -> s_i' | neighbours') and the mutex on s').
  std::vector<Formula> sys_trans{exactly_one(s_next)};
  for (int i = 0; i < 3; ++i) {
    std::vector<Formula> next{s(i, true)};
    for (auto [a, b] : adjacent)
      if (a == i) next.push_back(s(b, true));
    sys_trans.push_back(f_implies(rc(i, true), f_or(next)));
  }
  EXPECT_TRUE(equivalent(spec.conjunction(Part::SysTrans), f_and(sys_trans), n, valid_now));

  // SysLiveness: parseLiveness, []<>(next(s.kitchen) & next(e.kitchen_rc)).
  ASSERT_EQ(spec[Part::SysLiveness].size(), 1u);
  const Formula goal = spec[Part::SysLiveness][0].formula;
  EXPECT_TRUE(equivalent(goal, f_and(s(1, has_primed(goal)), rc(1, has_primed(goal))), n));
}

// On bits the completions are LTLMoP's sbitK beside bitK, and a sentence's "stay there" is its
// createStayFormula with fastslow: next(e.sbitK) <-> next(s.bitK), head for where the robot is. The
// stay-there conditions of memories are left out: the fast-slow executor loses no memory.
TEST_F(FastSlow, OnBitsTheCompletionsAreSbitsAndStayThereHeadsWhereTheRobotIs) {
  auto task = compile(
      {"Robot starts in hall.", "After each time you have sensed bell, go to office.", "If you are sensing bell then stay there."},
      true);
  EXPECT_EQ(task.fast_slow.region_done, (std::vector<std::string>{"sbit0", "sbit1"}));
  HouseVars v(task.spec);
  const Formula stay = f_and(f_iff(v("bit0", true), v("sbit0", true)), f_iff(v("bit1", true), v("sbit1", true)));
  ASSERT_EQ(task.sentences.size(), 3u);
  const auto& stay_sentence = task.sentences[2].requirements;
  ASSERT_EQ(stay_sentence.size(), 1u);
  const Formula compiled = task.spec[stay_sentence[0].part][stay_sentence[0].index].formula;
  EXPECT_TRUE(equivalent(compiled, f_implies(v("bell", true), stay), task.spec.num_vars()));
  ASSERT_EQ(task.memories.size(), 1u);
  EXPECT_FALSE(task.memories[0].stay);
  EXPECT_EQ(task.sentences[1].requirements.size(), 3u);  // initial, update, goal: no stay-there
}

SynthesisResult synthesized(const english::CompiledTask& task) {
  auto r = synthesize(task.spec, {InitSemantics::Robotics, true});
  return r;
}

TEST_F(FastSlow, TasksAreRealizableWhereTheyShouldBe) {
  struct Case {
    std::vector<std::string> spec;
    bool realizable;
  };
  const std::vector<Case> cases = {
      {{"Robot starts in hall.", "Repeatedly visit office.", "Repeatedly visit hall."}, true},
      {{"Robot starts in hall.", "Infinitely often light.", "Infinitely often not light."}, true},
      {{"Robot starts in hall.", "After each time you have sensed bell, go to office.", "Repeatedly visit hall.",
        "If you are in office then do light."},
       true},
      // The office is only reached through the kitchen.
      {{"Robot starts in hall.", "Always not kitchen.", "Repeatedly visit office."}, false},
  };
  for (bool bits : {false, true})
    for (const auto& c : cases) {
      auto task = compile(c.spec, bits);
      auto r = synthesized(task);
      EXPECT_EQ(r.realizable, c.realizable) << c.spec[1] << (bits ? " (bits)" : "");
      if (r.realizable && r.controller) {
        auto verdict = verify_controller(task.spec, *r.controller, InitSemantics::Robotics);
        EXPECT_TRUE(verdict.ok) << verdict.violation;
      }
    }
}

sim::SimulationResult simulate_task(const english::CompiledTask& task, const Controller& controller,
                                    const std::string& scenario_text) {
  auto scenario = sim::parse_scenario(scenario_text, "scenario.json");
  sim::SimulationOptions options;
  options.spec = &task.spec;
  return sim::simulate(controller, task_execution_model(task), task.decomposition.pieces, scenario, options);
}

int column(const sim::SimulationResult& r, const std::string& name) {
  auto it = std::find(r.columns.begin(), r.columns.end(), name);
  EXPECT_NE(it, r.columns.end()) << name;
  return static_cast<int>(it - r.columns.begin());
}

// An action that takes 2 s: the trace shows the command, then, 2 s later, the completion; the
// controller keeps the command until it is complete, and the goal that wants the light on is
// reached only then.
TEST_F(FastSlow, AnActionThatTakesTwoSecondsIsCommandedThenCompleted) {
  auto task = compile({"Robot starts in hall.", "Infinitely often light.", "Infinitely often not light."});
  auto synth = synthesized(task);
  ASSERT_TRUE(synth.realizable && synth.controller);
  auto r = simulate_task(task, *synth.controller, R"({"duration": 20, "start": {"region": "hall"}, "durations": {"light": 2}})");
  EXPECT_TRUE(r.violations.empty());
  const int ac = column(r, "light_ac"), cmd = column(r, "light");
  std::vector<double> on, off, done_on, done_off;
  for (const auto& c : r.action_changes) (c.value ? on : off).push_back(c.time);
  for (std::size_t k = 1; k < r.trace.size(); ++k)
    if (r.trace[k].values[static_cast<std::size_t>(ac)] != r.trace[k - 1].values[static_cast<std::size_t>(ac)])
      (r.trace[k].values[static_cast<std::size_t>(ac)] ? done_on : done_off).push_back(r.trace[k].time);
  ASSERT_GE(on.size(), 2u);
  ASSERT_GE(done_on.size(), 2u);
  ASSERT_GE(done_off.size(), 1u);
  // Each completion comes 2 s (to within one tick) after its command; no command changes meanwhile.
  for (double t : done_on) {
    double commanded = -1;
    for (double c : on)
      if (c <= t) commanded = c;
    EXPECT_GE(t - commanded, 2.0 - 1e-9) << "completed at " << t;
    EXPECT_LE(t - commanded, 2.0 + 0.05 + 1e-9) << "completed at " << t;
    for (double c : off) EXPECT_FALSE(c > commanded && c < t) << "switched off at " << c << " before the completion at " << t;
  }
  for (const auto& row : r.trace) {
    if (!row.values[static_cast<std::size_t>(ac)]) continue;
    EXPECT_GE(row.time, done_on.front() - 1e-9);
  }
  // Off is done only after 2 s of the command off, too: "infinitely often not light" is no mere switch.
  for (double t : done_off) {
    double commanded = -1;
    for (double c : off)
      if (c <= t) commanded = c;
    EXPECT_GE(t - commanded, 2.0 - 1e-9) << "off at " << t;
    for (double c : on) EXPECT_FALSE(c > commanded && c < t) << "switched on at " << c << " before off was done at " << t;
  }
  (void)cmd;
  // The goal "infinitely often light" is reached when the light is on and done, never before.
  ASSERT_FALSE(r.goals.empty());
  for (const auto& g : r.goals) {
    if (g.text.find("not light") != std::string::npos) continue;
    EXPECT_TRUE(std::find_if(done_on.begin(), done_on.end(), [&](double t) { return std::abs(t - g.time) < 1e-9; }) != done_on.end())
        << g.text << " at " << g.time;
  }
  EXPECT_GE(r.goals.size(), 4u);  // on, off, on, off... in 20 s with 2 s each
}

// Moves take their time: the robot is only ever sent to where it is or next door, the goal is
// reached when it is in the office and told to stay, and it keeps patrolling.
TEST_F(FastSlow, MovesAreSentOnlyNextDoorAndTheGoalsAreReachedInTheRoom) {
  for (bool bits : {false, true}) {
    auto task = compile({"Robot starts in hall.", "Repeatedly visit office.", "Repeatedly visit hall."}, bits);
    auto synth = synthesized(task);
    ASSERT_TRUE(synth.realizable && synth.controller);
    auto r = simulate_task(task, *synth.controller, R"({"duration": 60, "start": {"region": "hall"}})");
    EXPECT_TRUE(r.violations.empty());
    EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
    const auto& names = r.model.region_names;
    auto name = [&](int region) { return region < 0 ? std::string("-") : names[static_cast<std::size_t>(region)]; };
    for (const auto& row : r.trace) {
      if (row.region < 0 || row.target_region < 0) continue;
      const std::string at = name(row.region), to = name(row.target_region);
      EXPECT_TRUE(at == to || at == "kitchen" || to == "kitchen") << "in " << at << ", sent to " << to << " at " << row.time;
    }
    int office = 0;
    for (const auto& g : r.goals) {
      if (g.text.find("office") == std::string::npos) continue;
      ++office;
      auto row = std::find_if(r.trace.begin(), r.trace.end(), [&](const TraceRow& t) { return t.time >= g.time - 1e-9; });
      ASSERT_NE(row, r.trace.end());
      EXPECT_EQ(name(row->region), "office") << "office goal at " << g.time;
    }
    EXPECT_GE(office, 2) << (bits ? "bits" : "one per region");
    EXPECT_EQ(r.rechoices_during_motion, 0);
  }
}

// Random small fast-slow tasks over the house: every controller passes the explicit verifier, and
// a minute of random bells finds no violation and no stuck step.
TEST_F(FastSlow, RandomTasksControllersVerifyAndRunClean) {
  const std::vector<std::string> pool = {
      "Repeatedly visit kitchen.", "Repeatedly visit office.", "Repeatedly visit hall.",
      "If you are in office then do light.", "Infinitely often light.", "Infinitely often not light.",
      "Always not office.", "After each time you have sensed bell, go to office.",
      "If you are sensing bell then do not light.", "Infinitely often not bell.",
      "If you are in kitchen then do not light.", "Visit office."};
  std::mt19937_64 rng(2013);
  int realizable = 0;
  for (int round = 0; round < 24; ++round) {
    std::vector<std::string> spec = {"Robot starts in hall."};
    for (const auto& s : pool)
      if (rng() % 3 == 0) spec.push_back(s);
    const bool bits = rng() % 2;
    auto task = compile(spec, bits);
    auto synth = synthesized(task);
    std::string text;
    for (const auto& s : spec) text += s + " ";
    if (!synth.realizable || !synth.controller) continue;
    ++realizable;
    auto verdict = verify_controller(task.spec, *synth.controller, InitSemantics::Robotics);
    EXPECT_TRUE(verdict.ok) << text << ": " << verdict.violation;
    auto r = simulate_task(task, *synth.controller, R"({"duration": 60, "start": {"region": "hall"}, "durations": {"light": 1.5},
        "events": [{"sensor": "bell", "random": {"mean_gap": 10, "length": 0.3}}]})");
    EXPECT_TRUE(r.violations.empty()) << text;
    EXPECT_TRUE(r.warnings.empty()) << text << ": " << r.warnings.front();
  }
  EXPECT_GE(realizable, 8);
}

InputError scenario_error(const english::CompiledTask& task, const std::string& text) {
  try {
    auto scenario = sim::parse_scenario(text, "bad.json");
    sim::SimulationOptions options;
    auto synth = synthesized(task);
    sim::simulate(*synth.controller, task_execution_model(task), task.decomposition.pieces, scenario, options);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << text;
  return InputError(SourceLocation{}, "none");
}

TEST_F(FastSlow, BadDurationsAreLocatedErrors) {
  auto task = compile({"Robot starts in hall.", "Infinitely often light."});
  auto negative = scenario_error(task, "{\n  \"durations\": {\"light\": -1}\n}");
  EXPECT_EQ(negative.diagnostic().where.line, 2);
  EXPECT_NE(render(negative.diagnostic()).find("at least 0"), std::string::npos) << render(negative.diagnostic());
  auto unknown = scenario_error(task, "{\n  \"durations\": {\"lihgt\": 2}\n}");
  EXPECT_EQ(unknown.diagnostic().where.line, 2);
  EXPECT_NE(render(unknown.diagnostic()).find("light"), std::string::npos) << render(unknown.diagnostic());
  auto completion = scenario_error(task, "{\n  \"sensors\": {\"light_ac\": true}\n}");
  EXPECT_EQ(completion.diagnostic().where.line, 2);
  EXPECT_NE(completion.diagnostic().message.find("completion"), std::string::npos) << completion.diagnostic().message;

  // ROBOT.json: the same key, the same errors.
  try {
    robot::parse_robot_config("{\"transport\": \"jsonl\", \"address\": \"127.0.0.1:9\",\n \"durations\": {\"light\": -0.5}}", "robot.json");
    ADD_FAILURE() << "a negative duration was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic().where.line, 2);
  }
  auto config = robot::parse_robot_config("{\"transport\": \"jsonl\", \"address\": \"127.0.0.1:9\",\n \"durations\": {\"lamp\": 1}}", "robot.json");
  try {
    robot::check_robot_config(config, task_execution_model(task));
    ADD_FAILURE() << "an unknown action was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic().where.line, 2);
  }
}

// The restaurant with `fastslow: True` synthesizes and runs ten simulated minutes without a
// violation, its goals reached again and again.
TEST_F(FastSlow, TheRestaurantSynthesizesAndRuns) {
  const std::string src = std::string(MNEMO_SOURCE_DIR) + "/examples/restaurant/";
  std::filesystem::copy_file(src + "restaurant.regions", path("restaurant.regions"));
  std::ifstream in(src + "restaurant.spec");
  std::stringstream text;
  text << in.rdbuf();
  std::string spec = text.str();
  const std::string options = "CompileOptions:\n";
  ASSERT_NE(spec.find(options), std::string::npos);
  spec.insert(spec.find(options) + options.size(), "fastslow: True\n");
  std::ofstream(path("restaurant.spec")) << spec;
  auto task = english::compile_task(path("restaurant.spec"));
  ASSERT_TRUE(task.fast_slow.on());
  auto synth = synthesized(task);
  ASSERT_TRUE(synth.realizable && synth.controller);
  auto verdict = verify_controller(task.spec, *synth.controller, InitSemantics::Robotics);
  EXPECT_TRUE(verdict.ok) << verdict.violation;
  auto r = simulate_task(task, *synth.controller, R"({"duration": 600, "start": {"region": "entrance"},
      "durations": {"wear_tux": 3},
      "events": [{"sensor": "truck", "random": {"mean_gap": 120, "length": 0.5}},
                 {"sensor": "customer", "random": {"mean_gap": 40, "length": 0.3}},
                 {"sensor": "order", "random": {"mean_gap": 25, "length": 0.2}}]})");
  // (The random orders sometimes come while the robot is in the kitchen, which the task assumes they
  // do not: the run then waits, as the standard restaurant's does.)
  EXPECT_TRUE(r.violations.empty());
  EXPECT_GT(r.goals.size(), 5u);
  EXPECT_GT(r.memory_changes.size(), 3u);
}

// The command line: `mnemo synth` writes the fast-slow controller, `mnemo verify` passes it, and
// `mnemo simulate` runs it with the scenario's durations.
TEST_F(FastSlow, SynthVerifyAndSimulateOnTheCommandLine) {
  compile({"Robot starts in hall.", "Infinitely often light.", "Repeatedly visit office.", "Repeatedly visit hall."}, true);
  const std::string mnemo = MNEMO_BINARY, spec = path("task.spec");
  int status = -1;
  std::string out = test_support::shell(mnemo + " synth " + spec + " --aut " + path("c.aut"), &status);
  ASSERT_EQ(status, 0) << out;
  out = test_support::shell(mnemo + " verify " + spec + " " + path("c.aut"), &status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("VERIFIED"), std::string::npos) << out;
  write("s.json", R"({"duration": 30, "start": {"region": "hall"}, "durations": {"light": 2}})");
  out = test_support::shell(mnemo + " simulate " + spec + " --scenario " + path("s.json") + " --out " + path("out"), &status);
  EXPECT_EQ(status, 0) << out;
  std::ifstream trace(path("out/trace.jsonl"));
  std::string line;
  bool commanded = false, completed = false;
  while (std::getline(trace, line)) {
    commanded = commanded || line.find("\"light\":true") != std::string::npos;
    completed = completed || line.find("\"light_ac\":true") != std::string::npos;
  }
  EXPECT_TRUE(commanded && completed);
}

// `mnemo run` on a robot (the sim transport, through the robot's handlers): ROBOT.json's duration
// of the light is the time between the command and its completion in the trace.
TEST_F(FastSlow, RunOnARobotTakesTheDurationFromRobotJson) {
  compile({"Robot starts in hall.", "Infinitely often light.", "Infinitely often not light."});
  write("s.json", R"({"duration": 10, "start": {"region": "hall"}})");
  write("robot.json", "{\"transport\": \"sim\", \"scenario\": \"s.json\", \"time_scale\": 50,\n \"durations\": {\"light\": 1.5}}");
  int status = -1;
  const std::string out = test_support::shell(std::string(MNEMO_BINARY) + " run " + path("task.spec") + " --robot " +
                                                  path("robot.json") + " --out " + path("run"),
                                              &status);
  ASSERT_EQ(status, 0) << out;
  std::ifstream trace(path("run/trace.jsonl"));
  std::string line;
  std::vector<std::pair<double, std::pair<bool, bool>>> changes;  // time, (light, light_ac)
  while (std::getline(trace, line)) {
    auto row = nlohmann::json::parse(line);
    const std::pair<bool, bool> now{row["props"]["light"].get<bool>(), row["props"]["light_ac"].get<bool>()};
    if (changes.empty() || changes.back().second != now) changes.push_back({row["t"].get<double>(), now});
  }
  int completions = 0;
  double commanded = changes.empty() ? 0 : changes[0].first;  // when the command last changed
  for (std::size_t k = 1; k < changes.size(); ++k) {
    if (changes[k].second.first != changes[k - 1].second.first) commanded = changes[k].first;
    if (changes[k].second.second == changes[k - 1].second.second) continue;
    ++completions;
    EXPECT_EQ(changes[k].second.second, changes[k].second.first) << "done toward the command at " << changes[k].first;
    EXPECT_NEAR(changes[k].first - commanded, 1.5, 0.05 + 1e-9) << "completion at " << changes[k].first;
  }
  EXPECT_GE(completions, 4);
}

}  // namespace
}  // namespace mnemo
