// `mnemo check` (src/cli/cmd_check.cpp), driven through CLI11 as main() drives it: the text form
// (findings in the diagnostics' style, then the count), the JSON form, and the exit codes (0, 1 with
// --werror when there are warnings, 1 for an unrealizable specification with synth's report).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "support/cli_command.hpp"
#include "support/temp_folder.hpp"

namespace mnemo::cli {
Command add_check_command(CLI::App& parent);
}

namespace mnemo {
namespace {

const std::string kExamples = std::string(MNEMO_SOURCE_DIR) + "/examples/";
// Line 6: b starts false; line 8: b whenever a, so a start with a loses.
const char* kLosing = "[INPUT]\na\n[OUTPUT]\nb\n[SYS_INIT]\n! b\n[SYS_TRANS]\n| ! a b\n";
// The environment sets a; the system must answer b' and !b' after a' (lines 11 and 12; c is read by none).
const char* kUnrealizable =
    "[INPUT]\na\nc\n[OUTPUT]\nb\n[ENV_INIT]\n! a\n[SYS_INIT]\n! b\n[SYS_TRANS]\n| ! a' b'\n| ! a' ! b'\n";

class CheckCommand : public test_support::TempFolder {
 protected:
  // Runs `check ARGS`, returning the exit code; standard output in out.
  int run(std::vector<std::string> args, std::string& out) {
    test_support::CommandRun r = test_support::run_cli_command(cli::add_check_command, "check", std::move(args));
    out = r.out;
    return r.code;
  }
};

TEST_F(CheckCommand, RestaurantHasNoWarnings) {
  std::string out;
  EXPECT_EQ(run({kExamples + "restaurant/restaurant.spec"}, out), 0);
  EXPECT_EQ(out, "no warnings\n");
  EXPECT_EQ(run({kExamples + "restaurant/restaurant.spec", "--werror"}, out), 0);
}

TEST_F(CheckCommand, TextFormAndWerror) {
  const std::string spec = write("l.slugsin", kLosing);
  std::string out;
  EXPECT_EQ(run({spec, "--semantics", "standard"}, out), 1) << out;  // the env may start with a: unrealizable
  // Realizable under the standard semantics once b may start true: the start (a, !b) still loses.
  const std::string free_start = write("f.slugsin", "[INPUT]\na\n[OUTPUT]\nb\n[SYS_INIT]\n| b ! b\n[SYS_TRANS]\n| ! a b\n");
  EXPECT_EQ(run({free_start}, out), 0) << out;
  EXPECT_NE(out.find(free_start + ":6: warning: the robot loses from 1 of the 4 initial states the task allows "
                                  "[losing-initial-states]\n    | b ! b\n"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("note: for example a = 1, b = 0"), std::string::npos) << out;
  const std::string last = out.substr(out.rfind('\n', out.size() - 2) + 1);
  EXPECT_TRUE(last == "1 warning\n" || last.find(" warnings\n") != std::string::npos) << out;
  EXPECT_EQ(run({free_start, "--werror"}, out), 1);
}

TEST_F(CheckCommand, JsonForm) {
  const std::string spec =
      write("f.slugsin", "[INPUT]\na\nc\n[OUTPUT]\nb\n[SYS_INIT]\n| b ! b\n[SYS_TRANS]\n| ! a b\n");
  std::string out;
  EXPECT_EQ(run({spec, "--json"}, out), 0);
  const auto j = nlohmann::json::parse(out);
  EXPECT_TRUE(j["realizable"].get<bool>());
  ASSERT_TRUE(j["findings"].is_array());
  EXPECT_EQ(j["count"].get<std::size_t>(), j["findings"].size());
  bool unused = false, losing = false;
  for (const auto& f : j["findings"]) {
    for (const char* key : {"check", "file", "line", "column", "message", "notes", "sentences"})
      EXPECT_TRUE(f.contains(key)) << key << " in " << f.dump();
    // The id is a field of its own; the text form alone prints it after the message.
    EXPECT_EQ(f["message"].get<std::string>().find("[" + f["check"].get<std::string>() + "]"), std::string::npos) << f.dump();
    if (f["check"] == "unused-proposition") {
      unused = true;
      EXPECT_EQ(f["line"], 3);  // c, declared and never read
      EXPECT_EQ(f["file"], spec);
      EXPECT_EQ(f["message"], "input 'c' is never read by any sentence");
    }
    if (f["check"] == "losing-initial-states") {
      losing = true;
      EXPECT_EQ(f["line"], 7);
      ASSERT_EQ(f["sentences"].size(), 1u);
      EXPECT_EQ(f["sentences"][0]["text"], "| b ! b");
    }
  }
  EXPECT_TRUE(unused) << out;
  EXPECT_TRUE(losing) << out;
}

TEST_F(CheckCommand, UnrealizableGetsSynthsReportAndTheChecksThatStillApply) {
  const std::string spec = write("u.slugsin", kUnrealizable);
  std::string out;
  EXPECT_EQ(run({spec}, out), 1);
  EXPECT_EQ(out.rfind("RESULT: unrealizable\n", 0), 0u) << out;
  EXPECT_NE(out.find("[sys-safety-unreal]"), std::string::npos) << out;
  EXPECT_NE(out.find(spec + ":11: | ! a' b'"), std::string::npos) << out;
  EXPECT_NE(out.find(spec + ":3:1: warning: input 'c' is never read by any sentence [unused-proposition]"),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("[trivial-controller]"), std::string::npos) << out;
  EXPECT_EQ(run({spec, "--json"}, out), 1);
  const auto j = nlohmann::json::parse(out);
  EXPECT_FALSE(j["realizable"].get<bool>());
  EXPECT_EQ(j["unrealizable"]["cause"], "sys-safety-unreal");
  EXPECT_GE(j["count"].get<int>(), 1);
}

TEST_F(CheckCommand, BadInputIsAnInputError) {
  const std::string spec = write("bad.slugsin", "[INPUT]\na\n[SYS_TRANS]\n| a bb\n");
  std::string out;
  EXPECT_THROW(run({spec}, out), InputError);
  EXPECT_THROW(run({(dir_ / "missing.spec").string()}, out), InputError);
}

}  // namespace
}  // namespace mnemo
