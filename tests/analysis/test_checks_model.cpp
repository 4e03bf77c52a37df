// The model-level checks of `mnemo check` (issue 19): unreachable-region, unused-proposition,
// memory-never-set, trivial-controller and losing-initial-states, each on a small task that must
// trigger it (the line asserted) and tasks that must not; the restaurant gets none of them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "analysis/checks/checks.hpp"
#include "analysis/checks/losing_initial_states.hpp"
#include "analysis/checks/memory_never_set.hpp"
#include "analysis/checks/trivial_controller.hpp"
#include "analysis/checks/unreachable_region.hpp"
#include "analysis/checks/unused_proposition.hpp"
#include "io/slugsin.hpp"
#include "support/temp_folder.hpp"

namespace mnemo::analysis {
namespace {

const std::string kData = std::string(MNEMO_SOURCE_DIR) + "/tests/analysis/data/";
const std::string kExamples = std::string(MNEMO_SOURCE_DIR) + "/examples/";

// A task over tests/analysis/data/wing.regions (lobby - hall - lab in a row, the pharmacy below the
// hall), its Spec: starting at line kSpecLine + 1.
constexpr int kSpecLine = 30;
std::string wing_task(const std::string& spec, const std::string& sensors = "", const std::string& actions = "",
                      const std::string& parser = "structured", const std::string& options = "") {
  std::string t = "# a test task\n"                          // 1
                  "======== SETTINGS ========\n"             // 2
                  "\n"                                       // 3
                  "Actions:\n" +                             // 4
                  actions +                                  // 5, 6 (two lines, or none)
                  "\n"
                  "CompileOptions:\n"
                  "parser: " + parser + "\n"
                  "decompose: False\n" +
                  options +
                  "\n"
                  "RegionFile:\n"
                  "wing.regions\n"
                  "\n"
                  "Sensors:\n" +
                  sensors + "\n"
                  "======== SPECIFICATION ========\n"
                  "\n"
                  "Spec:\n";
  // Pad so that the Spec: header is line kSpecLine whatever the declarations.
  const std::size_t header = t.rfind("Spec:\n");
  int line = 1;
  for (std::size_t k = 0; k < header; ++k) line += t[k] == '\n';
  return t.insert(header, std::string(static_cast<std::size_t>(kSpecLine - line), '\n')) + spec;
}

class ModelChecks : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::copy_file(kData + "wing.regions", dir_ / "wing.regions",
                               std::filesystem::copy_options::overwrite_existing);
  }
  Problem load(const std::string& name, const std::string& text) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    return load_problem(p);
  }
  test_support::TempDir temp_{"mnemo-checks-model"};
  const std::filesystem::path& dir_ = temp_.dir();
};

std::string describe(const std::vector<Finding>& found) {
  std::string out;
  for (const Finding& f : found) out += render(f.diagnostic);
  return out;
}

std::vector<Finding> of(const std::vector<Finding>& all, const std::string& check) {
  std::vector<Finding> out;
  for (const Finding& f : all)
    if (f.check == check) out.push_back(f);
  return out;
}

TEST_F(ModelChecks, TaskFileLinesAreWhereTheTestSaysTheyAre) {
  const std::string text = wing_task("Robot starts in lobby.\n", "alarm, 1\nfire, 1\n", "beep, 1\ncamera, 1\n");
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_GT(lines.size(), static_cast<std::size_t>(kSpecLine));
  EXPECT_EQ(lines[kSpecLine - 1], "Spec:");
  EXPECT_EQ(lines[kSpecLine], "Robot starts in lobby.");
  EXPECT_EQ(lines[4], "beep, 1");
  EXPECT_EQ(lines[5], "camera, 1");
}

TEST_F(ModelChecks, RestaurantGetsNone) {
  Problem p = load_problem(kExamples + "restaurant/restaurant.spec");
  const std::vector<Finding> found = run_checks(p);
  for (const char* id : {kUnreachableRegion, kUnusedProposition, kMemoryNeverSet, kTrivialController, kLosingInitialStates})
    EXPECT_TRUE(of(found, id).empty()) << id << "\n" << describe(found);
}

TEST_F(ModelChecks, UnreachableRegionCutOffBySentences) {
  // Forbidding the hall cuts the lab off (line 23) and, with the start (line 21), the pharmacy;
  // the hall itself is forbidden outright, which the user knows.
  Problem p = load("cut.spec", wing_task("Robot starts in lobby.\nVisit lobby.\nAlways not hall.\n"));
  EXPECT_EQ(unreachable_regions(p), (std::vector<std::string>{"hall", "lab", "pharmacy"}));
  const std::vector<Finding> found = check_unreachable_region(p);
  ASSERT_EQ(found.size(), 2u) << describe(found);
  for (const Finding& f : found) {
    EXPECT_EQ(f.check, "unreachable-region");
    EXPECT_EQ(f.diagnostic.severity, Severity::Warning);
    EXPECT_EQ(f.diagnostic.where.line, kSpecLine + 3) << describe(found);
    EXPECT_EQ(f.sentences, (std::vector<int>{0, 2})) << describe(found);
  }
  EXPECT_NE(found[0].diagnostic.message.find("region 'lab' can never be reached"), std::string::npos);
  EXPECT_NE(found[1].diagnostic.message.find("'pharmacy'"), std::string::npos);
}

TEST_F(ModelChecks, UnreachableRegionWithOnePropositionPerRegion) {
  Problem p = load("cut.spec", wing_task("Robot starts in lobby.\nVisit lobby.\nAlways not hall.\n", "", "", "structured",
                                         "use_region_bit_encoding: False\n"));
  ASSERT_TRUE(p.one_per_region);
  EXPECT_EQ(unreachable_regions(p), (std::vector<std::string>{"hall", "lab", "pharmacy"}));
  const std::vector<Finding> found = check_unreachable_region(p);
  ASSERT_EQ(found.size(), 2u) << describe(found);
  EXPECT_EQ(found[0].diagnostic.where.line, kSpecLine + 3);
}

TEST_F(ModelChecks, UnreachableRegionNotForAConnectedMapOrAForbiddenRegion) {
  Problem open = load("open.spec", wing_task("Robot starts in lobby.\nVisit lab.\n"));
  EXPECT_TRUE(unreachable_regions(open).empty());
  EXPECT_TRUE(check_unreachable_region(open).empty());
  // "Always not pharmacy": unreachable, but said outright.
  Problem forbidden = load_problem(kData + "no_pharmacy.spec");
  EXPECT_EQ(unreachable_regions(forbidden), (std::vector<std::string>{"pharmacy"}));
  EXPECT_TRUE(check_unreachable_region(forbidden).empty()) << describe(check_unreachable_region(forbidden));
}

TEST_F(ModelChecks, UnreachableRegionOfTheMapItselfIsAtTheStart) {
  // examples/grammar/memory.spec: without decomposition the garden and the office touch no room
  // the robot can start from (the map's free space is not a region then).
  Problem p = load_problem(kExamples + "grammar/memory.spec");
  const std::vector<Finding> found = check_unreachable_region(p);
  ASSERT_EQ(found.size(), 2u) << describe(found);
  for (const Finding& f : found) EXPECT_EQ(f.sentences.size(), 1u);
  EXPECT_EQ(found[0].diagnostic.where.line, p.sentences[0].where.line);
}

TEST_F(ModelChecks, UnusedPropositionsAtTheirDeclaration) {
  Problem p = load("unused.spec", wing_task("Robot starts in lobby.\nIf you are sensing alarm then do beep.\nVisit lab.\n",
                                            "alarm, 1\nfire, 1\nsmoke, 0\n", "beep, 1\ncamera, 1\n"));
  const std::vector<Finding> found = check_unused_proposition(p);
  ASSERT_EQ(found.size(), 2u) << describe(found);
  // In declaration order: the sensors, then the actions; each at its name.
  EXPECT_EQ(found[0].diagnostic.message, "sensor 'fire' is never read by any sentence");
  EXPECT_EQ(found[0].diagnostic.where.text, "fire, 1");
  EXPECT_EQ(found[0].diagnostic.where.column, 1);
  EXPECT_EQ(found[0].diagnostic.where.length, 4);
  EXPECT_EQ(found[1].diagnostic.message, "action 'camera' is never required or forbidden by any sentence");
  EXPECT_EQ(found[1].diagnostic.where.line, 6);
  EXPECT_EQ(found[1].diagnostic.where.text, "camera, 1");
  EXPECT_TRUE(check_unused_proposition(load_problem(kExamples + "restaurant/restaurant.spec")).empty());
}

TEST_F(ModelChecks, UnusedInputOfASlugsinAtItsLine) {
  const std::string path = (dir_ / "u.slugsin").string();
  std::ofstream(path) << "[INPUT]\na\nc\n[OUTPUT]\nb\n[SYS_TRANS]\n| ! a' b'\n";
  Problem p = load_problem(path);
  const std::vector<Finding> found = check_unused_proposition(p);
  ASSERT_EQ(found.size(), 1u) << describe(found);
  EXPECT_EQ(found[0].diagnostic.where.line, 3);
  EXPECT_NE(found[0].diagnostic.message.find("input 'c'"), std::string::npos);
  std::ofstream(path) << "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n| ! a' b'\n";
  EXPECT_TRUE(check_unused_proposition(load_problem(path)).empty());
}

TEST_F(ModelChecks, MemoryNeverSetWhenItsSensorIsAssumedOff) {
  Problem p = load("never.spec",
                   wing_task("Robot starts in lobby.\nEnv starts with false.\nAlways not alarm.\n"
                             "After the first time you have sensed alarm, go to lab.\nVisit lobby.\n",
                             "alarm, 1\n", "", "memory"));
  ASSERT_FALSE(p.memories.empty());
  // Both memories of line 24: the alarm's, and the lab's after it (which waits for the alarm's).
  const std::vector<Finding> found = check_memory_never_set(p);
  ASSERT_EQ(found.size(), 2u) << describe(found);
  for (const Finding& f : found) {
    EXPECT_EQ(f.diagnostic.where.line, kSpecLine + 4);
    EXPECT_EQ(f.sentences, std::vector<int>{3});
  }
  EXPECT_EQ(found[0].diagnostic.message, "memory proposition 'm_alarm' is never set");
  EXPECT_EQ(found[0].check, "memory-never-set");
  EXPECT_NE(found[0].diagnostic.notes[0].find("remember that you have sensed alarm"), std::string::npos);
  // The same without the assumption: the alarm may come, and the memory is set.
  Problem set = load("set.spec", wing_task("Robot starts in lobby.\nEnv starts with false.\n"
                                           "After the first time you have sensed alarm, go to lab.\nVisit lobby.\n",
                                           "alarm, 1\n", "", "memory"));
  EXPECT_TRUE(check_memory_never_set(set).empty()) << describe(check_memory_never_set(set));
}

TEST_F(ModelChecks, TrivialWhenTheRobotNeverHasToMove) {
  Problem p = load("still.spec", wing_task("Robot starts in lobby.\nVisit lobby.\n"));
  const Triviality t = triviality(p);
  EXPECT_TRUE(t.realizable);
  EXPECT_TRUE(t.never_moves);
  EXPECT_FALSE(t.goals_always_hold);  // the robot may go to the hall, away from its goal
  const std::vector<Finding> found = check_trivial_controller(p);
  ASSERT_EQ(found.size(), 1u) << describe(found);
  EXPECT_EQ(found[0].diagnostic.where.line, kSpecLine + 2);
  EXPECT_NE(found[0].diagnostic.message.find("never has to move"), std::string::npos);

  Problem moves = load("moves.spec", wing_task("Robot starts in lobby.\nVisit lab.\n"));
  EXPECT_FALSE(triviality(moves).never_moves);
  EXPECT_FALSE(triviality(moves).goals_always_hold);
  EXPECT_TRUE(check_trivial_controller(moves).empty());
  // Unrealizable: nothing to call trivial.
  EXPECT_TRUE(check_trivial_controller(load_problem(kData + "no_pharmacy.spec")).empty());
}

TEST_F(ModelChecks, TrivialWhenEveryGoalAlwaysHolds) {
  // c must flip at every step (line 10), so outputs cannot stay constant; b is never true (lines 7
  // and 9), so the goal !b (line 12) holds from the start on.
  const std::string path = (dir_ / "g.slugsin").string();
  std::ofstream(path) << "[INPUT]\na\n[OUTPUT]\nb\nc\n[SYS_INIT]\n! b\n[SYS_TRANS]\n! b'\n^ c c'\n[SYS_LIVENESS]\n! b\n";
  Problem p = load_problem(path);
  const Triviality t = triviality(p);
  EXPECT_TRUE(t.realizable);
  EXPECT_FALSE(t.never_moves);
  EXPECT_TRUE(t.goals_always_hold);
  const std::vector<Finding> found = check_trivial_controller(p);
  ASSERT_EQ(found.size(), 1u) << describe(found);
  EXPECT_EQ(found[0].diagnostic.where.line, 12);
  EXPECT_EQ(found[0].diagnostic.message,
            "every goal holds from the start on: no goal asks anything of the robot");
  EXPECT_EQ(found[0].check, "trivial-controller");
  // A goal that holds at the start only is work later: b may turn true.
  std::ofstream(path) << "[INPUT]\na\n[OUTPUT]\nb\nc\n[SYS_INIT]\n! b\n[SYS_TRANS]\n^ c c'\n[SYS_LIVENESS]\n! b\n";
  EXPECT_FALSE(triviality(load_problem(path)).goals_always_hold);
}

// Line 6: b starts false; line 8: b whenever a, so a start with a loses and one without wins.
const char* kLosing = "[INPUT]\na\n[OUTPUT]\nb\n[SYS_INIT]\n! b\n[SYS_TRANS]\n| ! a b\n";

TEST_F(ModelChecks, LosingInitialStatesWithAnExample) {
  const std::string path = (dir_ / "l.slugsin").string();
  std::ofstream(path) << kLosing;
  Problem p = load_problem(path);
  const LosingStarts l = losing_starts(p);
  EXPECT_EQ(l.allowed, 2);
  EXPECT_EQ(l.losing, 1);
  const std::vector<Finding> found = check_losing_initial_states(p);
  ASSERT_EQ(found.size(), 1u) << describe(found);
  EXPECT_EQ(found[0].diagnostic.where.line, 6);
  EXPECT_EQ(found[0].diagnostic.message, "the robot loses from 1 of the 2 initial states the task allows");
  EXPECT_EQ(found[0].check, "losing-initial-states");
  ASSERT_FALSE(found[0].diagnostic.notes.empty());
  EXPECT_NE(found[0].diagnostic.notes[0].find("for example a = 1, b = 0"), std::string::npos) << found[0].diagnostic.notes[0];
}

TEST_F(ModelChecks, LosingInitialStatesInPlaces) {
  // The robot starts anywhere but the lab; from the pharmacy it cannot reach the lab without the
  // hall, which it may not cross: the pharmacy start loses, the others win.
  Problem p = load("where.spec", wing_task("Robot starts in lobby or hall or pharmacy.\nVisit lab.\n"
                                           "If you were in pharmacy then always not hall.\n"));
  const std::vector<Finding> found = check_losing_initial_states(p);
  ASSERT_EQ(found.size(), 1u) << describe(found);
  EXPECT_EQ(found[0].diagnostic.where.line, kSpecLine + 1);
  EXPECT_NE(found[0].diagnostic.message.find("from 1 of the 3 initial states"), std::string::npos) << describe(found);
  EXPECT_NE(found[0].diagnostic.notes[0].find("for example in pharmacy, sensing nothing"), std::string::npos)
      << describe(found);
}

TEST_F(ModelChecks, NoLosingInitialStatesWhenAllWinOrAllLose) {
  const std::string path = (dir_ / "w.slugsin").string();
  std::ofstream(path) << "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n| ! a' b'\n";  // b answers a from the next step
  EXPECT_TRUE(check_losing_initial_states(load_problem(path)).empty());
  std::ofstream(path) << "[INPUT]\na\n[OUTPUT]\nb\n[SYS_INIT]\n! b\n[SYS_TRANS]\nb\n";  // every start loses
  EXPECT_TRUE(check_losing_initial_states(load_problem(path)).empty());
}

}  // namespace
}  // namespace mnemo::analysis
