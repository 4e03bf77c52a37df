// `mnemo play` as a user runs it: the real binary, its moves through a pipe on standard input (or
// --script), ending cleanly at the end of the input, at `quit` or at --max-steps, exit 0; bad
// input is one located message, exit 2. The games themselves: tests/analysis/test_play.cpp.
#include <string>

#include "cli_runner.hpp"

namespace mnemo::testing {
namespace {

class CliPlay : public CliTest {
 protected:
  static std::string data(const std::string& name) {
    return std::string("'") + MNEMO_SOURCE_DIR + "/tests/analysis/data/" + name + "'";
  }
  // `cat moves.txt | mnemo play ARGS`: the moves reach the game through a pipe. (CliTest::mnemo runs
  // `mnemo WORDS > .stdout`: a harmless `mnemo --version` first, then the pipe, whose output it keeps.)
  CliRun piped(const std::string& moves, const std::string& args) const {
    write("moves.txt", moves);
    return mnemo("--version > /dev/null && cat moves.txt | '" MNEMO_BINARY "' play " + args);
  }
};

TEST_F(CliPlay, EnvironmentThroughAPipe) {
  CliRun r = piped("alarm\nvisitor\nvisitor\nrandom\nquit\nrandom\n", data("play_errand.spec"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // The moves echoed after their prompts, the controller's answers, the refusal.
  EXPECT_NE(r.out.find("start sensors> alarm\nstart: the environment senses alarm\n  the robot is in lobby"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("refused: these sensors break the assumption"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(":30: If you were sensing visitor then do not visitor"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("step 3 sensors> quit"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("step 4"), std::string::npos) << "quit ends the play: " << r.out;
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << "no terminal control codes";
}

TEST_F(CliPlay, AnEmptyInputEndsAtOnce) {
  CliRun r = mnemo("play " + data("play_errand.spec") + " < /dev/null");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("start sensors> \n(end of input)"), std::string::npos) << r.out;
}

TEST_F(CliPlay, RobotWithAScriptEndsInTheLoop) {
  write("moves.txt", "pharmacy\nhall\nlab\nhall\nlab\nhall\nlab\n");
  CliRun r = mnemo("play " + data("no_pharmacy.spec") + " --script moves.txt");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("refused: pharmacy is forbidden by line 24: Always not pharmacy"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("never achieves 'line 25: Visit pharmacy'"), std::string::npos) << r.out;
}

TEST_F(CliPlay, MaxStepsStopsAnEndlessScript) {
  std::string moves;
  for (int k = 0; k < 100; ++k) moves += "random\n";
  write("moves.txt", "-\n" + moves);
  CliRun r = mnemo("play " + data("play_errand.spec") + " --script moves.txt --max-steps 5 --seed 9");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("The play stops after 5 steps (--max-steps)."), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("step 6"), std::string::npos) << r.out;
}

TEST_F(CliPlay, BadInputIsLocated) {
  CliRun r = mnemo("play " + data("play_errand.spec") + " --script missing.txt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.txt"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cannot read the script file"), std::string::npos) << r.err;
  r = mnemo("play nowhere.spec");
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace mnemo::testing
