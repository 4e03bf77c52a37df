// The game checks of `mnemo check` (issue 19): not-well-separated, vacuous-requirement and
// stay-blocks-goal, each on tasks that must trigger it (the line asserted) and tasks that must not;
// the restaurant and every realizable task of the LTLMoP corpus get no false warning of the first
// two kinds (the one that is right is named, with why).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/checks/checks.hpp"
#include "analysis/checks/stay_blocks_goal.hpp"
#include "analysis/checks/vacuity.hpp"
#include "analysis/checks/well_separation.hpp"
#include "analysis/game_checks.hpp"
#include "analysis/sentence_game.hpp"
#include "support/temp_folder.hpp"

namespace mnemo::analysis {
namespace {

const std::string kData = std::string(MNEMO_SOURCE_DIR) + "/tests/analysis/data/";
const std::string kExamples = std::string(MNEMO_SOURCE_DIR) + "/examples/";

std::string describe(const std::vector<Finding>& found) {
  std::string out;
  for (const Finding& f : found) out += render(f.diagnostic);
  return out;
}

// The 1-based line of `file` that is `text` (after leading blanks), the first after the line
// `after` when one is given; 0 when none is.
int line_of(const std::string& file, const std::string& text, const std::string& after = "") {
  std::ifstream in(file);
  int n = 0;
  bool started = after.empty();
  for (std::string line; std::getline(in, line);) {
    ++n;
    const std::string trimmed = line.substr(std::min(line.find_first_not_of(' '), line.size()));
    if (started && trimmed == text) return n;
    started = started || trimmed == after;
  }
  return 0;
}

std::vector<int> lines(const std::vector<Finding>& found) {
  std::vector<int> out;
  for (const Finding& f : found) out.push_back(f.diagnostic.where.line);
  return out;
}

bool is_realizable(const Problem& p) {
  SentenceGame sg(p);
  return realizable(sg.game(), p.semantics);
}

TEST(NotWellSeparated, FromAReachableStateNamesTheAssumptions) {
  const std::string file = kData + "not_separated.slugsin";
  Problem p = load_problem(file);
  {
    SentenceGame sg(p);
    EXPECT_EQ(well_separation(sg).separation, Separation::FromReachable);
  }
  auto found = check_well_separation(p);
  ASSERT_EQ(found.size(), 1u) << describe(found);
  const Finding& f = found[0];
  EXPECT_EQ(f.check, "not-well-separated");
  EXPECT_EQ(f.diagnostic.severity, Severity::Warning);
  EXPECT_EQ(f.diagnostic.where.file, file);
  EXPECT_EQ(f.diagnostic.where.line, line_of(file, "| ! y ! x'"));
  EXPECT_EQ(f.diagnostic.message, "the robot can force the environment to break its liveness assumptions from a state it can reach");
  // The core: both assumptions (without either the environment keeps its side), not the robot's.
  ASSERT_EQ(f.sentences.size(), 2u);
  EXPECT_EQ(p.sentences[static_cast<std::size_t>(f.sentences[0])].where.line, line_of(file, "| ! y ! x'"));
  EXPECT_EQ(p.sentences[static_cast<std::size_t>(f.sentences[1])].where.line, line_of(file, "x", "[ENV_LIVENESS]"));
  ASSERT_GE(f.diagnostic.notes.size(), 2u);
  EXPECT_NE(f.diagnostic.notes[0].find("assumption involved: " + file + ":"), std::string::npos);
}

TEST(NotWellSeparated, FromTheStartWhenTheEnvironmentIsLeftNoMove) {
  const std::string file = kData + "env_stuck.slugsin";
  Problem p = load_problem(file);
  auto found = check_well_separation(p);
  ASSERT_EQ(found.size(), 1u) << describe(found);
  EXPECT_EQ(found[0].diagnostic.where.line, line_of(file, "! y"));
  EXPECT_EQ(found[0].diagnostic.message, "the robot can force the environment to break its safety assumptions from the start");
  EXPECT_EQ(found[0].check, "not-well-separated");
  EXPECT_EQ(found[0].sentences.size(), 1u);
}

TEST(NotWellSeparated, SilentWhereTheEnvironmentKeepsItsSide) {
  for (const std::string& file : {kExamples + "alarm_memory.slugsin", kExamples + "restaurant/restaurant.spec",
                                 kExamples + "tutorial/house.spec", kData + "implied_safety.slugsin"}) {
    Problem p = load_problem(file);
    {
      SentenceGame sg(p);
      EXPECT_EQ(well_separation(sg).separation, Separation::WellSeparated) << file;
    }
    EXPECT_TRUE(check_well_separation(p).empty()) << describe(check_well_separation(p));
  }
}

TEST(VacuousRequirement, ASafetyImpliedByAnother) {
  const std::string file = kData + "implied_safety.slugsin";
  Problem p = load_problem(file);
  auto found = check_vacuity(p);
  ASSERT_EQ(found.size(), 1u) << describe(found);
  EXPECT_EQ(found[0].check, "vacuous-requirement");
  EXPECT_EQ(found[0].diagnostic.where.line, line_of(file, "| y' x'"));
  EXPECT_NE(found[0].diagnostic.message.find("implied by the others"), std::string::npos);
}

TEST(VacuousRequirement, AConditionTheAssumptionsRuleOut) {
  const std::string file = kData + "vacuous_guard.spec";
  Problem p = load_problem(file);
  ASSERT_TRUE(is_realizable(p));
  auto found = check_vacuity(p);
  ASSERT_EQ(found.size(), 1u) << describe(found);
  EXPECT_EQ(found[0].diagnostic.where.line, line_of(file, "If you are sensing alarm then do light."));
  EXPECT_NE(found[0].diagnostic.message.find("condition of this sentence can never hold"), std::string::npos);
  ASSERT_GT(found[0].diagnostic.where.line, 0);
  // Without the assumption the alarm may sound, and the sentence asks something.
  std::vector<bool> keep(p.sentences.size(), true);
  for (std::size_t s = 0; s < keep.size(); ++s) keep[s] = p.sentences[s].text != "Always not alarm";
  Problem without = p;
  without.spec = restrict_to(p, keep);
  EXPECT_TRUE(check_vacuity(without).empty()) << describe(check_vacuity(without));
}

TEST(VacuousRequirement, AMemoryTheAssumptionsNeverSetIsToldOnceByMemoryNeverSet) {
  const std::string file = kData + "vacuous_memory.spec";
  Problem p = load_problem(file);
  const int line = line_of(file, "After each time you have sensed alarm, go to lab.");
  {
    SentenceGame sg(p);
    const Vacuity v = vacuity(sg);  // the sentence is never triggered (kind b), and it alone ...
    for (std::size_t s = 0; s < p.sentences.size(); ++s)
      EXPECT_EQ(v.never_triggered[s], p.sentences[s].where.line == line) << p.sentences[s].text;
  }
  // ... for the one cause memory-never-set tells, naming the memory: one finding for the sentence.
  EXPECT_TRUE(check_vacuity(p).empty()) << describe(check_vacuity(p));
  const std::vector<Finding> all = run_checks(p);
  ASSERT_EQ(all.size(), 1u) << describe(all);
  EXPECT_EQ(all[0].check, "memory-never-set");
  EXPECT_EQ(all[0].diagnostic.where.line, line);
  EXPECT_EQ(all[0].diagnostic.message, "memory proposition 'm_alarm_lab' is never set");
}

TEST(VacuousRequirement, AGuardThatNeverHoldsIsStillToldByIt) {
  // No memory involved: memory-never-set has nothing to say, so the whole of mnemo check tells it.
  const std::string file = kData + "vacuous_guard.spec";
  const std::vector<Finding> all = run_checks(load_problem(file));
  ASSERT_EQ(all.size(), 1u) << describe(all);
  EXPECT_EQ(all[0].check, "vacuous-requirement");
  EXPECT_EQ(all[0].diagnostic.where.line, line_of(file, "If you are sensing alarm then do light."));
}

TEST(VacuousRequirement, SilentOnTasksWhoseSentencesAllMatter) {
  for (const std::string& file : {kExamples + "alarm_memory.slugsin", kExamples + "restaurant/restaurant.spec",
                                 kExamples + "tutorial/house.spec", kData + "not_separated.slugsin"}) {
    Problem p = load_problem(file);
    EXPECT_TRUE(check_vacuity(p).empty()) << describe(check_vacuity(p));
  }
}

class StayBlocksGoal : public test_support::TempFolder {
 protected:
  // examples/<dir><name>.spec without the line `drop`, beside its map in a folder of the test's;
  // "" when the line is not there.
  std::string without(const std::string& dir, const std::string& name, const std::string& drop) {
    std::ifstream in(kExamples + dir + name + ".spec");
    std::ostringstream out;
    bool dropped = false;
    for (std::string line; std::getline(in, line);) {
      if (line == drop) {
        dropped = true;
        continue;
      }
      out << line << "\n";
    }
    if (!dropped) return "";
    std::filesystem::create_directories(dir_ / name);
    const std::string file = (dir_ / name / (name + ".spec")).string();
    std::ofstream(file) << out.str();
    for (const auto& e : std::filesystem::directory_iterator(kExamples + dir))
      if (e.path().extension() == ".regions") std::filesystem::copy_file(e.path(), dir_ / name / e.path().filename());
    return file;
  }
};

TEST_F(StayBlocksGoal, TheTutorialsHouseWithoutItsBellAssumption) {
  // The tutorial's comment: the bell could ring on every step the robot leaves the office, and each
  // ring makes the robot stay where it is.
  const std::string file = without("tutorial/", "house", "If you were in office then do not bell.");
  ASSERT_FALSE(file.empty());
  Problem p = load_problem(file);
  auto found = check_stay_blocks_goal(p);
  ASSERT_EQ(found.size(), 1u) << describe(found);
  EXPECT_EQ(found[0].diagnostic.where.line, line_of(file, "After each time you have sensed bell, go to office."));
}

TEST_F(StayBlocksGoal, TheRestaurantWithoutItsKitchenAssumption) {
  // explain tells this story (test_best_play.cpp): an order sensed in the kitchen sets nothing and
  // its stay keeps the robot there; alternating with a customer's stay holds it for ever.
  const std::string file = without("restaurant/", "restaurant", "If you were in kitchen then do not order.");
  ASSERT_FALSE(file.empty());
  Problem p = load_problem(file);
  auto found = check_stay_blocks_goal(p);
  ASSERT_FALSE(found.empty());
  // The order's stay alone: without it the task is realizable (the customer's stay is harmless
  // once the order's is gone).
  std::vector<int> expected = {line_of(file, "After each time you have sensed order, go to kitchen.")};
  EXPECT_EQ(lines(found), expected) << describe(found);
  ASSERT_FALSE(found[0].diagnostic.notes.empty());
  EXPECT_NE(found[0].diagnostic.notes[0].find("starts remembering that you have sensed order"), std::string::npos)
      << describe(found);
  for (const Finding& f : found) {
    EXPECT_EQ(f.check, "stay-blocks-goal");
    bool names_a_goal = false;
    for (const auto& note : f.diagnostic.notes) names_a_goal = names_a_goal || note.find("goal kept from being reached: ") == 0;
    EXPECT_TRUE(names_a_goal) << describe(found);
  }
}

TEST(StayBlocksGoalSilent, WithTheAssumptionOrWithoutSensedMemories) {
  for (const std::string& file : {kExamples + "restaurant/restaurant.spec", kExamples + "tutorial/house.spec",
                                 kData + "lab_once.spec", kData + "no_pharmacy.spec", kExamples + "alarm_memory.slugsin"}) {
    Problem p = load_problem(file);
    EXPECT_TRUE(check_stay_blocks_goal(p).empty()) << describe(check_stay_blocks_goal(p));
  }
}

TEST(GameChecks, AreInTheListMnemoCheckRuns) {
  std::vector<std::string> ids;
  for (const CheckInfo& c : all_checks()) ids.push_back(c.id);
  for (const char* id : {"not-well-separated", "vacuous-requirement", "stay-blocks-goal"})
    EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end()) << id;
}

TEST(GameChecks, CorpusTasksThatAreRightGetNoFalseWarning) {
  const std::string root = std::string(MNEMO_SHARED_DIR) + "/corpus/ltlmop";
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "no LTLMoP corpus at " << root;
  int realizable_tasks = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".spec") continue;
    const std::string file = e.path().string();
    Problem p = load_problem(file);
    if (!is_realizable(p)) continue;
    ++realizable_tasks;
    SCOPED_TRACE(file);
    EXPECT_TRUE(check_well_separation(p).empty()) << describe(check_well_separation(p));
    auto vacuous = check_vacuity(p);
    if (e.path().filename() == "iRobotCreatewithpickup.spec") {
      // Right: "if you are sensing (abort and confirmationmode) then stay there" reads the next
      // state, and confirmationmode is reset on abort (line 77), so the two never hold together.
      ASSERT_EQ(vacuous.size(), 1u) << describe(vacuous);
      EXPECT_EQ(vacuous[0].diagnostic.where.line, line_of(file, "if you are sensing (abort and confirmationmode) then stay there"));
      EXPECT_NE(vacuous[0].diagnostic.message.find("can never hold"), std::string::npos);
      continue;
    }
    EXPECT_TRUE(vacuous.empty()) << describe(vacuous);
  }
  EXPECT_GE(realizable_tasks, 6);
}

}  // namespace
}  // namespace mnemo::analysis
