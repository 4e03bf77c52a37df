// `mnemo explain` (src/cli/cmd_explain.cpp), driven through CLI11 as main() drives it, and
// unrealizability_report for `mnemo synth`.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/counterstrategy_check.hpp"
#include "analysis/explain.hpp"
#include "cli/commands.hpp"
#include "diag/diagnostic.hpp"
#include "io/aut.hpp"
#include "io/slugsin.hpp"
#include "io/text_file.hpp"
#include "support/cli_command.hpp"
#include "support/temp_folder.hpp"

namespace mnemo::cli {
Command add_explain_command(CLI::App& parent);
}

namespace mnemo::analysis {
namespace {

// The environment sets a; the system must answer b' and !b' after a' (lines 10 and 11).
const char* kUnrealizable =
    "[INPUT]\na\n[OUTPUT]\nb\n[ENV_INIT]\n! a\n[SYS_INIT]\n! b\n[SYS_TRANS]\n| ! a' b'\n| ! a' ! b'\n";
const char* kRealizable = "[INPUT]\na\n[OUTPUT]\nb\n[ENV_INIT]\n! a\n[SYS_INIT]\n! b\n[SYS_TRANS]\n| ! a' b'\n";

class ExplainCommand : public test_support::TempFolder {
 protected:
  // Runs `explain ARGS`, returning the exit code; standard output in out, standard error in *err.
  int run(std::vector<std::string> args, std::string& out, std::string* err = nullptr) {
    test_support::CommandRun r = test_support::run_cli_command(cli::add_explain_command, "explain", std::move(args));
    out = r.out;
    if (err) *err = r.err;
    return r.code;
  }
};

TEST_F(ExplainCommand, UnrealizableGivesCauseCoreAndCounterstrategy) {
  std::string spec = write("u.slugsin", kUnrealizable);
  std::string out;
  EXPECT_EQ(run({spec, "--counterstrategy", path("c.aut")}, out), 1);
  EXPECT_NE(out.find("RESULT: unrealizable"), std::string::npos) << out;
  EXPECT_NE(out.find("[sys-safety-unreal]"), std::string::npos) << out;
  EXPECT_NE(out.find(spec + ":10: | ! a' b'"), std::string::npos) << out;
  EXPECT_NE(out.find(spec + ":11: | ! a' ! b'"), std::string::npos) << out;
  EXPECT_NE(out.find("the environment sets a"), std::string::npos) << out;
  // The counterstrategy file, read back, defeats the specification.
  Controller c = read_aut(path("c.aut"));
  EXPECT_NE(write_aut(c).find("rank (0,0)"), std::string::npos);
  c.num_inputs = 1;
  c.initial = {0};
  CounterstrategyCheck check = check_counterstrategy(read_slugsin(spec), c, InitSemantics::Standard);
  EXPECT_TRUE(check.ok) << check.problem;
}

TEST_F(ExplainCommand, JsonForTools) {
  std::string spec = write("u.slugsin", kUnrealizable);
  std::string out;
  EXPECT_EQ(run({spec, "--json", "--counterstrategy", path("c.json")}, out), 1);
  auto j = nlohmann::json::parse(out);
  EXPECT_FALSE(j["realizable"].get<bool>());
  EXPECT_EQ(j["cause"], "sys-safety-unreal");
  ASSERT_EQ(j["core"].size(), 2u);
  EXPECT_EQ(j["core"][0]["line"], 10);
  EXPECT_EQ(j["core"][1]["line"], 11);
  EXPECT_EQ(j["counterstrategy"]["variables"], nlohmann::json::array({"a", "b"}));
  // The told play, step by step: the start (a and b false), then the environment's a, where no
  // answer is left (lines 10 and 11, both cited).
  const auto& play = j["play_steps"];
  ASSERT_EQ(play["steps"].size(), 1u) << play.dump();
  EXPECT_EQ(play["steps"][0]["inputs"]["a"], false);
  EXPECT_EQ(play["steps"][0]["outputs"]["b"], false);
  EXPECT_TRUE(play["dead_end"].get<bool>());
  EXPECT_EQ(play["dead_end_move"]["a"], true);
  std::set<int> lines;
  for (const auto& c : play["dead_end_cited"]) lines.insert(c["line"].get<int>());
  EXPECT_EQ(lines, (std::set<int>{10, 11}));
  std::ifstream in(path("c.json"));
  auto written = nlohmann::json::parse(in);
  EXPECT_EQ(written["nodes"]["0"]["rank"], "(0,0)");
}

TEST_F(ExplainCommand, FixListsCheckedRepairsAndFixOutWritesTheFirst) {
  std::string spec = write("u.slugsin", kUnrealizable);
  std::string out, err;
  EXPECT_EQ(run({spec, "--fix", "--fix-out", path("fixed.slugsin")}, out, &err), 1);
  EXPECT_NE(out.find("REPAIRS (best first, in slugsin):"), std::string::npos) << out;
  EXPECT_NE(out.find("checked: the repaired task is realizable; it is well separated"), std::string::npos) << out;
  EXPECT_NE(err.find("wrote " + path("fixed.slugsin")), std::string::npos) << err;
  // Every original line kept, one assumption added, and the result realizable.
  const std::string fixed = read_text_file(path("fixed.slugsin"));
  EXPECT_EQ(fixed.rfind(kUnrealizable, 0), 0u) << fixed;
  EXPECT_EQ(run({path("fixed.slugsin")}, out), 0) << out;
  // JSON: what was checked, for each repair.
  EXPECT_EQ(run({spec, "--fix", "--json"}, out), 1);
  const nlohmann::json j = nlohmann::json::parse(out);
  ASSERT_FALSE(j["repair"]["repairs"].empty()) << out;
  const nlohmann::json& first = j["repair"]["repairs"][0];
  EXPECT_EQ(first["kind"], "assumption");
  EXPECT_EQ(first["checked"], (nlohmann::json{{"realizable", true}, {"well_separated", true},
                                               {"already_not_well_separated", false}, {"each_needed", true}}));
  // No repair (a realizable task): no file.
  EXPECT_EQ(run({path("fixed.slugsin"), "--fix-out", path("none.slugsin")}, out, &err), 0);
  EXPECT_FALSE(std::filesystem::exists(path("none.slugsin")));
}

TEST_F(ExplainCommand, RealizableReportsNoProblemAndWritesNothing) {
  std::string spec = write("r.slugsin", kRealizable);
  std::string out;
  EXPECT_EQ(run({spec, "--counterstrategy", path("c.aut")}, out), 0);
  EXPECT_EQ(out, "RESULT: realizable\n");
  EXPECT_FALSE(std::filesystem::exists(path("c.aut")));
}

TEST_F(ExplainCommand, BadInputIsLocated) {
  std::string out;
  EXPECT_THROW(run({path("missing.slugsin")}, out), InputError);
  std::string bad = write("b.slugsin", "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n& a c\n");
  try {
    run({bad}, out);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic().where.line, 6);
  }
  EXPECT_THROW(run({write("x.txt", "")}, out), InputError);
}

// No CompileOption is ignored in silence (issue #20): explain says what compile and synth say, on
// standard error, and the verdict and exit code stay those of the task.
TEST_F(ExplainCommand, ACompileOptionNotImplementedIsAWarningAtItsLine) {
  const std::string data = std::string(MNEMO_SOURCE_DIR) + "/tests/analysis/data/";
  std::filesystem::copy_file(data + "wing.regions", path("wing.regions"));
  std::ifstream in(data + "no_pharmacy.spec");
  std::stringstream text;
  text << in.rdbuf();
  std::string spec_text = text.str();
  const std::string options = "CompileOptions:\n";
  spec_text.insert(spec_text.find(options) + options.size(), "fastslow: maybe\n");
  std::string spec = write("t.spec", spec_text);
  std::string out, err;
  EXPECT_EQ(run({spec, "--no-core"}, out, &err), 1);
  EXPECT_NE(out.find("RESULT: unrealizable"), std::string::npos) << out;
  EXPECT_NE(err.find(spec + ":8:1: warning:"), std::string::npos) << err;
  EXPECT_NE(err.find("fastslow"), std::string::npos) << err;
}

TEST(UnrealizabilityReport, ForSynth) {
  Gr1Spec spec = parse_slugsin(kUnrealizable, "u.slugsin");
  std::string report = unrealizability_report(spec, InitSemantics::Standard);
  EXPECT_EQ(report.find("RESULT"), std::string::npos) << "synth prints its own RESULT line";
  EXPECT_NE(report.find("why: the environment can force the robot to violate its safety"), std::string::npos) << report;
  EXPECT_NE(report.find("u.slugsin:10: | ! a' b'"), std::string::npos) << report;
  EXPECT_EQ(unrealizability_report(parse_slugsin(kRealizable, "r.slugsin"), InitSemantics::Standard), "");
}

}  // namespace
}  // namespace mnemo::analysis
