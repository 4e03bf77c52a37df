// The play `mnemo explain` tells (src/analysis/best_play.hpp, issue #22), on the three tasks of the
// issue and on the unrealizable cases of LTLMoP's unsynth_simple.spec (skipped without the shared
// corpus). Each play is
//   - real: legal for both players at every step, a path of the counterstrategy ending in one of its
//     loops (or dead ends), the named goal false all along the loop (play_check.hpp, explicit), the
//     counterstrategy itself checked by counterstrategy_check.hpp;
//   - a best effort: no answer the robot could have taken (the counterstrategy's successors, or
//     every output the safety allows after a passive environment's move, enumerated here from the
//     specification) is closer to the goal than the one it took; so it never stands still when a
//     closer move is allowed;
//   - an explanation: it cites every sentence of the core at least once.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/counterstrategy_check.hpp"
#include "analysis/explain.hpp"
#include "analysis/play.hpp"
#include "analysis/play_check.hpp"
#include "formula/formula.hpp"
#include "support/temp_folder.hpp"
#include "unsynth_cases.hpp"

namespace mnemo::analysis {
namespace {

std::string story_of(const Explanation& e) {
  std::string story;
  for (const auto& line : e.play) story += line + "\n";
  return story;
}

// The answers the robot had after step k-1 of the play.
std::vector<std::vector<bool>> answers_at(const Problem& p, const Explanation& e, std::size_t k) {
  const BestPlay& play = *e.best_play;
  std::vector<std::vector<bool>> out;
  if (!play.passive) {
    const Controller& a = e.counterstrategy->automaton;
    for (int s : a.states[static_cast<std::size_t>(play.steps[k - 1].state)].successors) {
      std::vector<bool> v(static_cast<std::size_t>(p.spec.num_vars()));
      for (int x = 0; x < p.spec.num_vars(); ++x)
        v[static_cast<std::size_t>(x)] =
            a.states[static_cast<std::size_t>(s)].valuation[static_cast<std::size_t>(*a.column(p.spec.variables[static_cast<std::size_t>(x)].name))];
      out.push_back(v);
    }
    return out;
  }
  std::vector<CompiledFormula> rho;
  for (const auto& r : p.spec[Part::SysTrans]) rho.emplace_back(r.formula);
  const std::vector<int> outputs = p.spec.outputs();
  std::vector<bool> w = play.steps[k].valuation;
  for (unsigned long m = 0; m < (1UL << outputs.size()); ++m) {
    for (std::size_t b = 0; b < outputs.size(); ++b) w[static_cast<std::size_t>(outputs[b])] = (m >> b) & 1;
    if (std::all_of(rho.begin(), rho.end(), [&](const CompiledFormula& f) { return f(play.steps[k - 1].valuation, w); }))
      out.push_back(w);
  }
  return out;
}

long score(int d) { return d < 0 ? 1L << 40 : d; }

// Everything the issue asks of a play, for one explained problem.
void expect_a_believable_play(const Problem& p, const Explanation& e) {
  ASSERT_TRUE(e.best_play);
  const BestPlay& play = *e.best_play;
  const std::string story = story_of(e);
  EXPECT_EQ(play.passive, e.classification.cause == Cause::SysLivenessUnsat) << story;
  EXPECT_FALSE(play.truncated) << story;
  ASSERT_FALSE(play.steps.empty()) << story;
  // Real.
  ASSERT_TRUE(e.counterstrategy);
  const CounterstrategyCheck cs_check = check_counterstrategy(p.spec, e.counterstrategy->automaton, p.semantics);
  EXPECT_TRUE(cs_check.ok) << cs_check.problem;
  const PlayCheck check = check_play(p.spec, play, play.passive ? nullptr : &e.counterstrategy->automaton, named_goal(play), p.semantics);
  EXPECT_TRUE(check.ok) << check.problem << "\n" << story;
  EXPECT_TRUE(play.dead_end || play.loop_start >= 0) << story;
  if (play.loop_start >= 0) {
    EXPECT_GE(named_goal(play), 0) << story;
    if (!e.classification.goals.empty()) {
      EXPECT_EQ(named_goal(play), e.classification.goals.front()) << story;
    }
  }
  // A best effort.
  SentenceGame game(p);
  for (std::size_t k = 1; k < play.steps.size(); ++k) {
    const long taken = score(play.steps[k].distance);
    const int goal = play.steps[k].goal;
    if (play.passive || !e.classification.goals.empty()) {
      EXPECT_TRUE(play.passive ? goal == play.goal : goal >= 0);
    }
    EXPECT_EQ(play.steps[k].distance, relaxed_distance(game, goal, play.steps[k].valuation));
    for (const auto& w : answers_at(p, e, k)) {
      EXPECT_GE(score(relaxed_distance(game, goal, w)), taken)
          << "step " << k << (play.steps[k].stands_still ? " stands still" : " moves") << " though a closer answer was allowed\n"
          << story;
    }
  }
  // An explanation: every core sentence cited.
  std::set<int> cited;
  auto add = [&](const std::vector<Citation>& cs) {
    for (const auto& c : cs) cited.insert(c.sentence);
  };
  add(play.start);
  add(play.dead_end_why);
  for (const auto& s : play.steps) add(s.why);
  if (int g = named_goal(play); g >= 0) cited.insert(p.spec[Part::SysLiveness][static_cast<std::size_t>(g)].origin);
  ASSERT_TRUE(e.core);
  for (int s : e.core->sentences)
    EXPECT_TRUE(cited.count(s)) << "the play never cites line " << p.sentences[static_cast<std::size_t>(s)].where.line << ": "
                                << p.sentences[static_cast<std::size_t>(s)].text << "\n" << story;
}

const std::string kData = std::string(MNEMO_SOURCE_DIR) + "/tests/analysis/data/";

TEST(BestPlay, ForbiddenRegionNamesItsSentence) {
  Problem p = load_problem(kData + "no_pharmacy.spec");
  Explanation e = explain(p);
  ASSERT_EQ(cause_id(e.classification.cause), std::string("sys-liveness-unsat"));
  expect_a_believable_play(p, e);
  const std::string story = story_of(e);
  // The robot goes as near as it may (the hall), and is told why not further.
  EXPECT_NE(story.find("goes to hall"), std::string::npos) << story;
  EXPECT_NE(story.find("pharmacy is forbidden by line 24: Always not pharmacy"), std::string::npos) << story;
  EXPECT_NE(story.find("never achieves 'Visit pharmacy' (line 25)"), std::string::npos) << story;
}

TEST(BestPlay, MemoryThatBlocksNamesItsSentence) {
  Problem p = load_problem(kData + "lab_once.spec");
  Explanation e = explain(p);
  ASSERT_EQ(cause_id(e.classification.cause), std::string("sys-liveness-unsat"));
  expect_a_believable_play(p, e);
  const std::string story = story_of(e);
  // The robot reaches the lab once, then may not go back.
  EXPECT_NE(story.find("goes to lab"), std::string::npos) << story;
  EXPECT_NE(story.find("the robot has visited lab at least once, so line 25 forbids lab from now on"), std::string::npos) << story;
  EXPECT_NE(story.find("never achieves 'Repeatedly visit lab' (line 26)"), std::string::npos) << story;
}

TEST(BestPlay, TheCheckerIsNoRubberStamp) {
  Problem p = load_problem(kData + "lab_once.spec");
  Explanation e = explain(p);
  ASSERT_TRUE(e.best_play);
  const int goal = named_goal(*e.best_play);
  ASSERT_TRUE(check_play(p.spec, *e.best_play, nullptr, goal, p.semantics).ok);
  // A step in the lab again, which line 25 forbids.
  BestPlay back = *e.best_play;
  ASSERT_GE(back.steps.size(), 4u);
  back.steps.back().valuation = back.steps[2].valuation;
  EXPECT_FALSE(check_play(p.spec, back, nullptr, goal, p.semantics).ok);
  // No loop at the end.
  BestPlay open = *e.best_play;
  open.steps.pop_back();
  EXPECT_FALSE(check_play(p.spec, open, nullptr, goal, p.semantics).ok);
  // A loop said to keep a goal false that it meets: the first sentence's memory is set all along.
  EXPECT_FALSE(check_play(p.spec, *e.best_play, nullptr, 0, p.semantics).ok);
  // Against a counterstrategy: a play that is not its path.
  EXPECT_FALSE(check_play(p.spec, *e.best_play, &e.counterstrategy->automaton, goal, p.semantics).ok);
}

using BestPlayFiles = test_support::TempFolder;

TEST_F(BestPlayFiles, StayThereNamesTheSensorAndTheSentence) {
  // The restaurant without its kitchen assumption (the example's last sentence).
  const std::string example = std::string(MNEMO_SOURCE_DIR) + "/examples/restaurant/";
  std::ifstream in(example + "restaurant.spec");
  std::ostringstream out;
  bool dropped = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "If you were in kitchen then do not order.") {
      dropped = true;
      continue;
    }
    out << line << "\n";
  }
  ASSERT_TRUE(dropped);
  std::ofstream(dir_ / "restaurant.spec") << out.str();
  std::filesystem::copy_file(example + "restaurant.regions", dir_ / "restaurant.regions");
  Problem p = load_problem((dir_ / "restaurant.spec").string());
  Explanation e = explain(p);
  ASSERT_EQ(cause_id(e.classification.cause), std::string("sys-liveness-unreal"));
  expect_a_believable_play(p, e);
  const std::string story = story_of(e);
  EXPECT_NE(story.find("order was sensed, so the robot stays where it is (line 40: After each time you have sensed order, go to kitchen)"),
            std::string::npos)
      << story;
  EXPECT_NE(story.find("never achieves 'After the first time you have sensed truck, go to loading_dock' (line 36)"), std::string::npos)
      << story;
  // The same play for tools.
  auto j = nlohmann::json::parse(explanation_json(p, e));
  const auto& steps = j["play_steps"]["steps"];
  ASSERT_EQ(steps.size(), e.best_play->steps.size());
  EXPECT_EQ(steps[0]["region"], "entrance");
  EXPECT_TRUE(steps[0]["memory"].contains("m_truck"));
  EXPECT_TRUE(steps[0]["inputs"].contains("order"));
  EXPECT_EQ(j["play_steps"]["named_goal"]["line"], 36);
  bool cites_40 = false;
  for (const auto& s : steps)
    for (const auto& c : s["cited"]) cites_40 = cites_40 || c["line"] == 40;
  EXPECT_TRUE(cites_40);
}

TEST_F(BestPlayFiles, UnsynthCorpusCases) {
  const std::string original = std::string(MNEMO_SHARED_DIR) + "/corpus/ltlmop/unsynth/unsynth_simple.spec";
  if (!std::filesystem::exists(original)) GTEST_SKIP() << "no shared corpus at " << MNEMO_SHARED_DIR;
  int told = 0;
  for (const auto& c : testing::cut_unsynth_cases(original, dir_)) {
    SCOPED_TRACE(c.name);
    Problem p = load_problem(c.path);
    Explanation e = explain(p);
    if (is_environment_side(e.classification.cause)) continue;
    ++told;
    expect_a_believable_play(p, e);
  }
  EXPECT_EQ(told, 6);
}

}  // namespace
}  // namespace mnemo::analysis
