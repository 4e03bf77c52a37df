// `mnemo synth --symbolic` and `mnemo execute`, run as a user runs them: the file read back in
// another process makes the explicit controller's moves (the same run from the same seed, and the
// same answers to the same requests); runs driven by --env random keep the specification, checked
// line by line against its formulas; a damaged file is a located error (exit 2); a refused input
// names the assumption it breaks, and the run stays where it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../cli/cli_runner.hpp"
#include "formula/formula.hpp"
#include "io/slugsin.hpp"

namespace fs = std::filesystem;
using mnemo::testing::CliTest;
using Json = nlohmann::json;

namespace {

std::vector<Json> lines_of(const std::string& text) {
  std::vector<Json> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(Json::parse(line));
  return out;
}

// Checks a run's lines against the specification: initial conditions on the first, rho_e on each
// step's inputs and rho_s on each step, the goal index advancing exactly on the steps that meet
// the goal's liveness. Returns "" or the first failure; counts the goals met.
std::string check_run(const mnemo::Gr1Spec& spec, const std::vector<Json>& run, int& goals_met) {
  auto valuation = [&](const Json& line) {
    std::vector<bool> v(static_cast<std::size_t>(spec.num_vars()));
    for (int k = 0; k < spec.num_vars(); ++k) {
      const std::string& name = spec.variables[static_cast<std::size_t>(k)].name;
      v[static_cast<std::size_t>(k)] = line["inputs"].contains(name) ? line["inputs"][name].get<bool>() : line["outputs"][name].get<bool>();
    }
    return v;
  };
  if (run.empty()) return "no lines";
  const std::vector<mnemo::Formula> goals = spec.livenesses(mnemo::Part::SysLiveness);
  std::vector<bool> v = valuation(run[0]);
  for (mnemo::Part p : {mnemo::Part::EnvInit, mnemo::Part::SysInit})
    for (const auto& r : spec[p])
      if (!mnemo::evaluate(r.formula, v, v)) return "the start breaks an initial condition";
  for (std::size_t k = 1; k < run.size(); ++k) {
    if (run[k].contains("error")) return "line " + std::to_string(k) + ": " + run[k].dump();
    const std::vector<bool> w = valuation(run[k]);
    for (const auto& r : spec[mnemo::Part::EnvTrans])
      if (!mnemo::evaluate(r.formula, v, w)) return "step " + std::to_string(k) + ": inputs outside rho_e";
    for (const auto& r : spec[mnemo::Part::SysTrans])
      if (!mnemo::evaluate(r.formula, v, w)) return "step " + std::to_string(k) + ": the move breaks rho_s";
    const auto j = run[k - 1]["goal"].get<std::size_t>();
    const bool met = mnemo::evaluate(goals[j], v, w);
    goals_met += met;
    if (run[k]["goal"].get<std::size_t>() != (met ? (j + 1) % goals.size() : j))
      return "step " + std::to_string(k) + ": the goal index does not follow the goal's liveness";
    v = w;
  }
  return "";
}

std::string requests_of(const std::vector<Json>& run) {
  std::string out;
  for (const Json& line : run) out += Json{{"inputs", line["inputs"]}}.dump() + "\n";
  return out;
}

}  // namespace

class SymbolicCli : public CliTest {};

TEST_F(SymbolicCli, TheFileReadInAnotherProcessMakesTheExplicitControllersMoves) {
  const std::string spec = example("restaurant/restaurant.spec");
  auto synth = mnemo("synth " + spec + " --symbolic r.sym --aut r.aut --json r.json");
  ASSERT_EQ(synth.exit_code, 0) << synth.err;
  EXPECT_NE(synth.err.find("wrote r.sym (symbolic:"), std::string::npos) << synth.err;
  for (int seed : {1, 2, 3}) {
    const std::string run = " --env random --steps 150 --seed " + std::to_string(seed);
    auto sym = mnemo("execute r.sym" + run + " --trace t.jsonl");
    auto aut = mnemo("execute r.aut --spec " + spec + run);
    ASSERT_EQ(sym.exit_code, 0) << sym.err;
    ASSERT_EQ(aut.exit_code, 0) << aut.err;
    EXPECT_EQ(sym.out, aut.out) << "seed " << seed;
    EXPECT_EQ(mnemo("execute r.json" + run).out, sym.out) << "seed " << seed;  // mnemo's JSON says its inputs
    EXPECT_EQ(read("t.jsonl"), sym.out);
    // The same requests on standard input, to a fresh process, get the same answers.
    write("requests.jsonl", requests_of(lines_of(sym.out)));
    auto served = mnemo("execute r.sym < requests.jsonl");
    EXPECT_EQ(served.out, sym.out) << "seed " << seed;
  }
}

TEST_F(SymbolicCli, RandomRunsKeepTheSpecification) {
  std::vector<std::string> specs = {MNEMO_SOURCE_DIR "/examples/alarm_memory.slugsin",
                                    MNEMO_SOURCE_DIR "/examples/two_rooms.slugsin"};
  const fs::path corpus = fs::path(MNEMO_SHARED_DIR) / "bench" / "slugsin";
  // amba_04 has no explicit controller that fits in memory; genbuf_05 and lift05 do.
  for (const char* name : {"amba/amba_02.slugsin", "amba/amba_04.slugsin", "genbuf/genbuf_05.slugsin", "gr1c/lift05.slugsin"})
    if (fs::exists(corpus / name)) specs.push_back((corpus / name).string());
  if (specs.size() == 2) std::printf("corpus not found at %s: only the examples\n", corpus.c_str());
  for (const std::string& path : specs) {
    auto synth = mnemo("synth '" + path + "' --symbolic c.sym");
    ASSERT_EQ(synth.exit_code, 0) << path << synth.err;
    auto run = mnemo("execute c.sym --env random --steps 200 --seed 4");
    ASSERT_EQ(run.exit_code, 0) << path << run.err;
    const std::vector<Json> lines = lines_of(run.out);
    // A run ends early only where the controller has moved to a state from which rho_e allows no
    // input at all (a win for the system; amba's controllers, explicit ones too, do it at once).
    if (lines.size() != 201u) {
      EXPECT_NE(run.err.find("allows no next input"), std::string::npos) << path << run.err;
    }
    int goals_met = 0;
    EXPECT_EQ(check_run(mnemo::read_slugsin(path), lines, goals_met), "") << path;
    std::printf("%s: %d goals met in %zu steps\n", path.c_str(), goals_met, lines.size() - 1);
  }
}

TEST_F(SymbolicCli, ADamagedFileIsALocatedErrorNeverACrash) {
  ASSERT_EQ(mnemo("synth " + example("restaurant/restaurant.spec") + " --symbolic r.sym").exit_code, 0);
  const std::string good = read("r.sym");
  std::mt19937_64 rng(18);
  std::vector<std::string> damaged;
  for (std::size_t cut : {std::size_t{0}, std::size_t{5}, std::size_t{40}, good.size() / 3, good.size() / 2, good.size() - 30,
                          good.size() - 1})
    damaged.push_back(good.substr(0, cut));
  for (int k = 0; k < 25; ++k) {
    std::string bad = good;
    const std::size_t at = std::uniform_int_distribution<std::size_t>(0, bad.size() - 1)(rng);
    bad[at] = static_cast<char>(bad[at] ^ std::uniform_int_distribution<int>(1, 255)(rng));
    damaged.push_back(bad);
  }
  for (std::size_t k = 0; k < damaged.size(); ++k) {
    write("bad.sym", damaged[k]);
    auto r = mnemo("execute bad.sym --env random --steps 3");
    EXPECT_EQ(r.exit_code, 2) << "case " << k << ": " << r.err;
    EXPECT_EQ(r.err.rfind("bad.sym", 0), 0u) << "case " << k << ": " << r.err;
    EXPECT_NE(r.err.find("error:"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
  }
}

TEST_F(SymbolicCli, ARefusedInputNamesTheAssumptionAndTheRunStays) {
  write("a.slugsin",
        "[INPUT]\ndoor\n\n[OUTPUT]\nlight\n\n[ENV_TRANS]\n# the door never stays open\n| ! door ! door'\n\n"
        "[SYS_TRANS]\n! ^ light' door'\n\n[SYS_LIVENESS]\n1\n");
  ASSERT_EQ(mnemo("synth a.slugsin --symbolic a.sym --aut a.aut").exit_code, 0);
  write("requests.jsonl",
        "{\"inputs\": {\"door\": false}}\n{\"inputs\": {\"door\": true}}\n{\"inputs\": {\"door\": true}}\n"
        "{\"inputs\": {\"dor\": false}}\n{\"inputs\": {\"door\": false}}\n");
  for (const std::string controller : {"a.sym", "a.aut --spec a.slugsin"}) {
    auto r = mnemo("execute " + controller + " < requests.jsonl");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<Json> lines = lines_of(r.out);
    ASSERT_EQ(lines.size(), 5u) << r.out;
    EXPECT_EQ(lines[0]["step"], 0);
    EXPECT_EQ(lines[1]["step"], 1);
    EXPECT_EQ(lines[1]["outputs"]["light"], true);
    ASSERT_TRUE(lines[2].contains("error")) << lines[2];
    EXPECT_EQ(lines[2]["step"], 1);
    ASSERT_EQ(lines[2]["assumptions"].size(), 1u) << lines[2];
    EXPECT_EQ(lines[2]["assumptions"][0]["where"], "a.slugsin:9") << lines[2];
    EXPECT_NE(lines[3]["error"].get<std::string>().find("did you mean 'door'"), std::string::npos) << lines[3];
    EXPECT_EQ(lines[4]["step"], 2) << lines[4];
    EXPECT_EQ(lines[4]["outputs"]["light"], false);
  }
}

TEST_F(SymbolicCli, NothingIsWrittenForAnUnrealizableSpecOrBadUsage) {
  write("u.slugsin", "[INPUT]\n\n[OUTPUT]\nx\n\n[SYS_TRANS]\nx'\n\n[SYS_LIVENESS]\n! x\n");
  EXPECT_EQ(mnemo("synth u.slugsin --symbolic u.sym").exit_code, 1);
  EXPECT_FALSE(exists("u.sym"));
  EXPECT_EQ(mnemo("synth u.slugsin --symbolic u.sym --realizability-only").exit_code, 2);
  write("x.aut", "State 0 with rank 0 -> <x:1>\n\tWith no successors.\n");
  auto r = mnemo("execute x.aut");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--spec"), std::string::npos) << r.err;
}

// simulate --symbolic, and simulate falling back to it past --max-controller-size, drive the robot
// through the restaurant's story exactly as the explicit controller does (state numbers aside: a
// symbolic controller numbers its states in the order met).
TEST_F(SymbolicCli, SimulateRunsTheSymbolicControllerAsTheExplicitOne) {
  const std::string task = example("restaurant/restaurant.spec"), story = example("restaurant/story.json");
  auto explicit_run = mnemo("simulate " + task + " --scenario " + story + " --out e");
  auto symbolic_run = mnemo("simulate " + task + " --scenario " + story + " --out s --symbolic");
  auto fallback_run = mnemo("simulate " + task + " --scenario " + story + " --out f --max-controller-size 100");
  ASSERT_EQ(explicit_run.exit_code, 0) << explicit_run.err;
  ASSERT_EQ(symbolic_run.exit_code, 0) << symbolic_run.err;
  ASSERT_EQ(fallback_run.exit_code, 0) << fallback_run.err;
  EXPECT_NE(symbolic_run.out.find("RESULT: realizable (symbolic controller)"), std::string::npos);
  EXPECT_NE(fallback_run.err.find("over --max-controller-size (100); running the symbolic controller"), std::string::npos)
      << fallback_run.err;
  auto without_state_numbers = [&](const std::string& folder) {
    std::vector<Json> rows = lines_of(read(folder + "/trace.jsonl"));
    for (Json& row : rows) {
      row.erase("state");
      row.erase("chosen");
    }
    return rows;
  };
  const std::vector<Json> e = without_state_numbers("e");
  EXPECT_GT(e.size(), 1000u);
  EXPECT_EQ(without_state_numbers("s"), e);
  EXPECT_EQ(without_state_numbers("f"), e);
}

TEST_F(SymbolicCli, VerifyChecksASymbolicController) {
  const std::string task = example("restaurant/restaurant.spec");
  ASSERT_EQ(mnemo("synth " + task + " --symbolic r.sym").exit_code, 0);
  ASSERT_EQ(mnemo("synth " + task + " --symbolic s.sym --semantics standard").exit_code, 0);
  auto ok = mnemo("verify " + task + " r.sym");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.out.rfind("VERIFIED: r.sym (symbolic:", 0), 0u) << ok.out;
  auto wrong_semantics = mnemo("verify " + task + " s.sym");
  EXPECT_EQ(wrong_semantics.exit_code, 1);
  EXPECT_NE(wrong_semantics.out.find("VIOLATION: the robotics semantics demands"), std::string::npos) << wrong_semantics.out;
  auto other_spec = mnemo("verify " + example("alarm_memory.slugsin") + " r.sym");
  EXPECT_EQ(other_spec.exit_code, 2);
  EXPECT_EQ(other_spec.err.rfind("r.sym: error: the symbolic controller's variables", 0), 0u) << other_spec.err;
}
