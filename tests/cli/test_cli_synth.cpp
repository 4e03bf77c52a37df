// `mnemo synth` and `mnemo verify` end to end, as a user runs them: results, exit codes, the files
// written, and that a controller mnemo writes is one mnemo verifies.
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "io/aut.hpp"

using mnemo::testing::CliTest;
using mnemo::testing::CliRun;

namespace {

// Realizable under standard semantics only: the system must pick b initially, since b holds always.
const char* kNeedsStandard = "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\nb\n[SYS_LIVENESS]\n| a ! a\n";
// The system must copy the next input into b, and b must eventually stay false: the environment
// wins by raising a infinitely often.
const char* kUnrealizable = "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n! ^ a' b'\n[SYS_LIVENESS]\n! b\n";

}  // namespace

TEST_F(CliTest, RealizableExamplesExitZeroAndWriteNothingUnasked) {
  for (const char* name : {"two_rooms.slugsin", "alarm_memory.slugsin"}) {
    CliRun r = mnemo("synth " + example(name));
    EXPECT_EQ(r.exit_code, 0) << name << r.err;
    EXPECT_EQ(r.out, "RESULT: realizable\n");
    EXPECT_EQ(r.err, "");
  }
  EXPECT_EQ(file_count(), 0u);
}

TEST_F(CliTest, UnrealizableExitsOneAndWritesNoFile) {
  write("u.slugsin", kUnrealizable);
  CliRun r = mnemo("synth u.slugsin --aut u.aut --json u.json --dot u.dot");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.out.rfind("RESULT: unrealizable\n", 0), 0u) << r.out;  // an explanation may follow
  EXPECT_EQ(file_count(), 1u);  // only the spec itself
  r = mnemo("synth u.slugsin --realizability-only");
  EXPECT_EQ(r.exit_code, 1);
}

TEST_F(CliTest, SemanticsOptionDecidesWhichInitialStatesCount) {
  write("s.slugsin", kNeedsStandard);
  EXPECT_EQ(mnemo("synth s.slugsin").exit_code, 0);
  EXPECT_EQ(mnemo("synth s.slugsin --semantics standard").exit_code, 0);
  CliRun r = mnemo("synth s.slugsin --semantics robotics");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out.rfind("RESULT: unrealizable\n", 0), 0u) << r.out;  // an explanation may follow
}

TEST_F(CliTest, WrittenControllerVerifies) {
  CliRun r = mnemo("synth " + example("alarm_memory.slugsin") + " --aut c.aut --json c.json --dot c.dot");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "RESULT: realizable\n");
  ASSERT_TRUE(exists("c.aut") && exists("c.json") && exists("c.dot"));
  mnemo::Controller c = mnemo::parse_aut(read("c.aut"), "c.aut");
  EXPECT_GT(c.states.size(), 0u);
  EXPECT_EQ(c.variables, (std::vector<std::string>{"alarm", "kitchen", "heard_alarm"}));

  nlohmann::json j = nlohmann::json::parse(read("c.json"));
  EXPECT_EQ(j["nodes"].size(), c.states.size());
  EXPECT_EQ(j["inputs"], 1);
  EXPECT_EQ(read("c.dot").rfind("digraph", 0), 0u);

  r = mnemo("verify " + example("alarm_memory.slugsin") + " c.aut");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("VERIFIED: ", 0), 0u) << r.out;
}

TEST_F(CliTest, VerifyMatchesColumnsByName) {
  ASSERT_EQ(mnemo("synth " + example("two_rooms.slugsin") + " --aut c.aut").exit_code, 0);
  // The same controller with its columns in reverse order, as another tool might write it.
  mnemo::Controller c = mnemo::parse_aut(read("c.aut"), "c.aut");
  std::reverse(c.variables.begin(), c.variables.end());
  for (auto& s : c.states) std::reverse(s.valuation.begin(), s.valuation.end());
  write("reversed.aut", mnemo::write_aut(c));
  CliRun r = mnemo("verify " + example("two_rooms.slugsin") + " reversed.aut");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

TEST_F(CliTest, VerifyReportsAViolation) {
  ASSERT_EQ(mnemo("synth " + example("two_rooms.slugsin") + " --aut c.aut").exit_code, 0);
  // Turning the camera off wherever it is on breaks "camera' <-> person'".
  mnemo::Controller c = mnemo::parse_aut(read("c.aut"), "c.aut");
  for (auto& s : c.states) s.valuation[2] = false;
  write("broken.aut", mnemo::write_aut(c));
  CliRun r = mnemo("verify " + example("two_rooms.slugsin") + " broken.aut");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.out.rfind("VIOLATION: ", 0), 0u) << r.out;
}

TEST_F(CliTest, AutOnStandardOutput) {
  CliRun r = mnemo("synth " + example("two_rooms.slugsin") + " --aut -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("RESULT: realizable"), std::string::npos);  // stdout holds the controller alone
  mnemo::Controller c = mnemo::parse_aut(r.out, "stdout");
  EXPECT_GT(c.states.size(), 0u);
  EXPECT_EQ(file_count(), 0u);

  r = mnemo("synth " + example("two_rooms.slugsin") + " --aut - --json -");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("only one of"), std::string::npos) << r.err;
}

TEST_F(CliTest, StatsGoToStandardError) {
  CliRun r = mnemo("synth " + example("two_rooms.slugsin") + " --stats");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "RESULT: realizable\n");
  for (const char* name : {"stat time.parse ", "stat time.synthesis "})
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
  std::istringstream lines(r.err);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string stat, name, value, more;
    words >> stat >> name >> value;
    EXPECT_TRUE(stat == "stat" && !name.empty() && !value.empty() && !(words >> more)) << line;
  }
  r = mnemo("synth " + example("two_rooms.slugsin") + " --stats --aut c.aut");
  EXPECT_NE(r.err.find("stat time.write "), std::string::npos) << r.err;
  std::size_t states = mnemo::parse_aut(read("c.aut"), "c.aut").states.size();
  EXPECT_NE(r.err.find("stat controller.states " + std::to_string(states) + "\n"), std::string::npos) << r.err;
}

TEST_F(CliTest, VersionAndHelp) {
  CliRun r = mnemo("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("mnemo ", 0), 0u);
  r = mnemo("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("synth"), std::string::npos);
  EXPECT_NE(r.out.find("verify"), std::string::npos);
  r = mnemo("synth --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--aut"), std::string::npos);
  EXPECT_NE(r.out.find("--semantics"), std::string::npos);
}

// A controller over --max-controller-size: the verdict stands, no file is written, exit 4, and the
// message says what to do. alarm_memory's controller has a handful of states and transitions.
TEST_F(CliTest, ControllerOverTheSizeBoundExitsFourAndWritesNothing) {
  CliRun r = mnemo("synth " + example("alarm_memory.slugsin") + " --aut c.aut --max-controller-size 3");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_EQ(r.out, "RESULT: realizable\n");
  EXPECT_NE(r.err.find("error: the explicit controller has more than 3 states and transitions"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("--max-controller-size raises the bound"), std::string::npos) << r.err;
  EXPECT_FALSE(exists("c.aut"));
  // The same through the portfolio's child processes.
  r = mnemo("synth " + example("alarm_memory.slugsin") + " --aut c.aut --max-controller-size 3 --jobs 2");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_FALSE(exists("c.aut"));
  EXPECT_EQ(mnemo("synth " + example("alarm_memory.slugsin") + " --aut c.aut --max-controller-size 1000").exit_code, 0);
}

// Racing configurations writes the file one process writes.
TEST_F(CliTest, JobsWriteTheSameController) {
  for (const char* name : {"two_rooms.slugsin", "alarm_memory.slugsin"}) {
    ASSERT_EQ(mnemo("synth " + example(name) + " --aut one.aut").exit_code, 0) << name;
    CliRun r = mnemo("synth " + example(name) + " --aut two.aut --jobs 2 --stats");
    ASSERT_EQ(r.exit_code, 0) << name << r.err;
    EXPECT_EQ(read("one.aut"), read("two.aut")) << name;
    EXPECT_NE(r.err.find("stat portfolio.processes 1"), std::string::npos) << r.err;  // quick: one process
  }
}
