// `mnemo play`'s two games (src/analysis/environment_game.hpp, robot_game.hpp), driven by scripts
// as `--script` drives them, on two small tasks written for them (data/play_errand.spec, realizable;
// data/play_alarm.spec, unrealizable) and on issue #22's no_pharmacy.spec. Each play must be
//   - legal: every accepted step keeps the assumptions and the robot's safety after the one before,
//     checked explicitly on the valuations (formula/formula.hpp), and against the counterstrategy
//     a path of it ending in a loop on which the blocked goal is never met (play_check.hpp);
//   - what the user relies on: the controller answers the sensors asked for, a refused input names
//     the assumption it breaks, a refused robot move names the sentence forbidding it, a misspelt
//     name gets "did you mean", and the play ends by itself (end of input, a loop, --max-steps).
#include <gtest/gtest.h>

#include <sstream>

#include "analysis/counterstrategy_check.hpp"
#include "analysis/environment_game.hpp"
#include "analysis/play_check.hpp"
#include "analysis/robot_game.hpp"
#include "automaton/explicit_strategy.hpp"
#include "formula/formula.hpp"
#include "synth/synthesis.hpp"

namespace mnemo::analysis {
namespace {

std::string data(const std::string& name) { return std::string(MNEMO_SOURCE_DIR) + "/tests/analysis/data/" + name; }

bool all_hold(const Gr1Spec& spec, Part part, const std::vector<bool>& a, const std::vector<bool>& b) {
  for (const auto& r : spec[part])
    if (!CompiledFormula(r.formula)(a, b)) return false;
  return true;
}

// Every accepted step legal for both players, explicitly.
void expect_legal(const Problem& p, const PlayOutcome& o) {
  ASSERT_FALSE(o.valuations.empty());
  const auto& first = o.valuations.front();
  EXPECT_TRUE(all_hold(p.spec, Part::EnvInit, first, first));
  EXPECT_TRUE(all_hold(p.spec, Part::SysInit, first, first));
  for (std::size_t k = 1; k < o.valuations.size(); ++k) {
    EXPECT_TRUE(all_hold(p.spec, Part::EnvTrans, o.valuations[k - 1], o.valuations[k])) << "step " << k;
    EXPECT_TRUE(all_hold(p.spec, Part::SysTrans, o.valuations[k - 1], o.valuations[k])) << "step " << k;
  }
}

struct Controlled {
  Controller table;
  std::unique_ptr<ExplicitStrategy> strategy;
};

Controlled controller_for(const Problem& p) {
  SynthesisOptions options;
  options.semantics = p.semantics;
  SynthesisResult r = synthesize(p.spec, options);
  Controlled c;
  if (!r.realizable || !r.controller) return c;
  c.table = std::move(*r.controller);
  c.table.num_inputs = p.spec.inputs().size();
  c.strategy = std::make_unique<ExplicitStrategy>(c.table);
  return c;
}

PlayOutcome run(Game& game, const std::string& script, std::string& transcript, std::size_t max_steps = 200) {
  std::istringstream in(script);
  std::ostringstream out;
  SessionOptions options;
  options.max_steps = max_steps;
  options.echo = true;
  PlayOutcome o = play_session(game, in, out, options);
  transcript = out.str();
  return o;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(PlayEnvironment, ControllerAnswersTheSensorsAskedAndRefusesABrokenAssumption) {
  const Problem p = load_problem(data("play_errand.spec"));
  Controlled c = controller_for(p);
  ASSERT_TRUE(c.strategy) << "play_errand.spec must be realizable";
  EnvironmentGame game(p, *c.strategy, 7);
  std::string t;
  std::string script = "alarm\nvisitor\nvisitor\nvistor\nbeep\n-\n";
  for (int k = 0; k < 30; ++k) script += "random\n";
  const PlayOutcome o = run(game, script, t);
  SCOPED_TRACE(t);
  EXPECT_EQ(o.end, PlayOutcome::End::EndOfInput);
  ASSERT_EQ(o.valuations.size(), 1u + 2u + 30u);  // the start, visitor, '-', the random ones
  expect_legal(p, o);
  const int alarm = *p.spec.find("alarm"), visitor = *p.spec.find("visitor"), beep = *p.spec.find("beep");
  EXPECT_TRUE(o.valuations[0][static_cast<std::size_t>(alarm)]);
  EXPECT_FALSE(o.valuations[0][static_cast<std::size_t>(visitor)]);
  EXPECT_TRUE(o.valuations[1][static_cast<std::size_t>(visitor)]);
  EXPECT_FALSE(o.valuations[1][static_cast<std::size_t>(alarm)]);
  EXPECT_FALSE(o.valuations[2][static_cast<std::size_t>(visitor)]);
  // The controller's answer shown in words: the robot starts in the lobby; after a visitor it heads
  // for the hall; beep follows the alarm (line 31).
  EXPECT_TRUE(has(t, "start: the environment senses alarm\n  the robot is in lobby"));
  EXPECT_TRUE(has(t, "m_visitor_hall ("));
  EXPECT_TRUE(has(t, "working toward: line 32: Visit lab"));
  for (const auto& v : std::vector<std::vector<bool>>(o.valuations.begin() + 1, o.valuations.end()))
    EXPECT_EQ(v[static_cast<std::size_t>(beep)], v[static_cast<std::size_t>(alarm)]);
  // A visitor twice in a row breaks line 30; the refused step changes nothing.
  EXPECT_TRUE(has(t, "refused: these sensors break the assumption " + data("play_errand.spec") +
                         ":30: If you were sensing visitor then do not visitor"));
  EXPECT_TRUE(has(t, "unknown sensor 'vistor' (did you mean 'visitor'?)"));
  EXPECT_TRUE(has(t, "'beep' is the robot's, not a sensor"));
  EXPECT_EQ(o.refused, 3u);
  EXPECT_TRUE(has(t, "goal reached: line 32: Visit lab"));
}

TEST(PlayEnvironment, RandomPlaysAreLegalAndMaxStepsEndsAnEndlessScript) {
  const Problem p = load_problem(data("play_errand.spec"));
  Controlled c = controller_for(p);
  ASSERT_TRUE(c.strategy);
  std::string script = "-\n";
  for (int k = 0; k < 400; ++k) script += "random\n";
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    EnvironmentGame game(p, *c.strategy, seed);
    std::string t;
    const PlayOutcome o = run(game, script, t, 40);
    EXPECT_EQ(o.end, PlayOutcome::End::MaxSteps);
    EXPECT_EQ(o.valuations.size(), 41u);
    EXPECT_TRUE(has(t, "The play stops after 40 steps (--max-steps)."));
    expect_legal(p, o);
  }
}

TEST(PlayEnvironment, QuitEndsCleanly) {
  const Problem p = load_problem(data("play_errand.spec"));
  Controlled c = controller_for(p);
  ASSERT_TRUE(c.strategy);
  EnvironmentGame game(p, *c.strategy, 1);
  std::string t;
  const PlayOutcome o = run(game, "help\nquit\nalarm\n", t);
  EXPECT_TRUE(o.quit);
  EXPECT_TRUE(o.valuations.empty());
  EXPECT_TRUE(has(t, "moves: the names of the sensors to be true"));
}

// The user as the robot: the blocked goal is named, and every play ends by itself in a loop of the
// counterstrategy that play_check accepts.
void expect_real_play(const Problem& p, const RobotGame& game, const PlayOutcome& o) {
  expect_legal(p, o);
  const auto cs_check = check_counterstrategy(p.spec, game.counterstrategy().automaton, p.semantics);
  EXPECT_TRUE(cs_check.ok) << cs_check.problem;
  ASSERT_EQ(o.end, PlayOutcome::End::Loop);
  BestPlay play;
  play.goal = o.goal;
  play.loop_start = o.loop_start;
  for (std::size_t k = 0; k < o.valuations.size(); ++k) {
    PlayStep s;
    s.valuation = o.valuations[k];
    s.state = o.states[k];
    play.steps.push_back(s);
  }
  const PlayCheck check = check_play(p.spec, play, &game.counterstrategy().automaton, o.goal, p.semantics);
  EXPECT_TRUE(check.ok) << check.problem;
}

TEST(PlayRobot, AMoveTheSentencesForbidIsRefusedNamingThem) {
  const Problem p = load_problem(data("play_alarm.spec"));
  RobotGame game(p, 3);
  std::ostringstream out;
  ASSERT_TRUE(game.begin(out));
  EXPECT_TRUE(has(out.str(), "The environment will keep the robot from 'line 31: Visit lab'"));
  // Step by step: wherever the environment senses the alarm next, leaving is refused by line 29;
  // and a move into the pharmacy is always refused by line 28.
  bool saw_alarm = false, going = true;
  for (int k = 0; k < 50 && going; ++k) {
    const std::string said = out.str();
    const std::size_t at = said.rfind("the environment now senses ");
    ASSERT_NE(at, std::string::npos) << said;
    const bool alarm = said.compare(at + 27, 5, "alarm") == 0;
    std::ostringstream reply;
    const std::string here = p.region_of(game.outcome().valuations.back());
    if (alarm && here != "lab") {
      EXPECT_TRUE(game.move({here == "hall" ? "lobby" : "hall", "beep"}, reply));
      EXPECT_TRUE(has(reply.str(), "refused: alarm was sensed, so the robot stays where it is (line 29: If you are sensing "
                                   "alarm then stay there)"))
          << reply.str();
      saw_alarm = true;
    }
    if (here == "hall") {
      std::ostringstream refused;
      EXPECT_TRUE(game.move({"pharmacy", alarm ? "beep" : "-"}, refused));
      EXPECT_TRUE(has(refused.str(), "pharmacy is forbidden by line 28: Always not pharmacy")) << refused.str();
    }
    going = game.move({"random"}, out);
  }
  EXPECT_FALSE(going) << "the play must end by itself";
  EXPECT_TRUE(saw_alarm) << out.str();
  EXPECT_TRUE(has(out.str(), "whatever the robot does it never achieves 'line 31: Visit lab'"));
  expect_real_play(p, game, game.outcome());
}

TEST(PlayRobot, ScriptedPlayOnNoPharmacy) {
  const Problem p = load_problem(data("no_pharmacy.spec"));
  RobotGame game(p, 1);
  std::string t;
  const PlayOutcome o = run(game, "pharmacy\nlab\nhal\nm_pharmacy\nhall\nlab\nhall\nlab\nhall\nlab\n", t);
  SCOPED_TRACE(t);
  EXPECT_TRUE(has(t, "refused: pharmacy is forbidden by line 24: Always not pharmacy"));
  EXPECT_TRUE(has(t, "refused: the robot cannot get from lobby to lab in one step"));
  EXPECT_TRUE(has(t, "unknown region or action 'hal' (did you mean 'hall'?)"));
  EXPECT_GE(o.refused, 3u);
  EXPECT_TRUE(has(t, "never achieves 'line 25: Visit pharmacy'"));
  expect_real_play(p, game, o);
}

TEST(PlayRobot, RandomPlaysEndInALoop) {
  for (const char* name : {"play_alarm.spec", "no_pharmacy.spec", "lab_once.spec"}) {
    const Problem p = load_problem(data(name));
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      RobotGame game(p, seed);
      std::string script, t;
      for (int k = 0; k < 300; ++k) script += "random\n";
      const PlayOutcome o = run(game, script, t);
      SCOPED_TRACE(std::string(name) + "\n" + t);
      expect_real_play(p, game, o);
    }
  }
}

}  // namespace
}  // namespace mnemo::analysis
