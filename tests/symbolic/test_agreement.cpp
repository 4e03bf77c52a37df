// The symbolic controller (synth/symbolic_strategy.hpp), written to its file and read back, makes
// the explicit controller's moves, move for move, on the random specifications of the differential
// test (tests/explicit/test_differential.cpp) in both semantics; its random runs keep rho_s, draw
// only admissible inputs, advance the goal only on a transition that meets it, and otherwise make
// rank progress (the bound within which the goal comes once the environment meets its own).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "agreement.hpp"
#include "explicit/explicit.hpp"
#include "io/slugsin.hpp"
#include "io/symbolic_file.hpp"
#include "synth/synthesis.hpp"

using namespace mnemo;

namespace {

// A run of the symbolic controller driving itself with random admissible inputs, checked against
// the specification's formulas directly (no BDDs): the start satisfies both initial conditions,
// every step rho_e (the inputs drawn) and rho_s (the move), the goal index advances exactly when
// the transition meets the goal's liveness (a-steps), and it stays put otherwise.
std::string check_random_run(const Gr1Spec& spec, SymbolicStrategy& strategy, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<CompiledFormula> env_trans, sys_trans, goals;
  for (const Requirement& r : spec[Part::EnvTrans]) env_trans.emplace_back(r.formula);
  for (const Requirement& r : spec[Part::SysTrans]) sys_trans.emplace_back(r.formula);
  for (const Formula& f : spec.livenesses(Part::SysLiveness)) goals.emplace_back(f);
  std::vector<CompiledFormula> env_goals;
  for (const Formula& f : spec.livenesses(Part::EnvLiveness)) env_goals.emplace_back(f);
  auto start = strategy.start({}, {});
  if (!start) return "";  // no initial state (compare_moves checks that the explicit one has none either)
  int state = *start;
  const std::vector<bool> none;
  for (const Requirement& r : spec[Part::EnvInit])
    if (!evaluate(r.formula, strategy.valuation(state), strategy.valuation(state))) return "the start breaks env_init";
  for (const Requirement& r : spec[Part::SysInit])
    if (!evaluate(r.formula, strategy.valuation(state), strategy.valuation(state))) return "the start breaks sys_init";
  for (int step = 0; step < 40; ++step) {
    auto inputs = strategy.random_inputs(state, rng);
    if (!inputs) return "";  // the environment has no admissible move: the run ends, won
    const std::vector<bool>& v = strategy.valuation(state);
    std::vector<bool> probe = *inputs;
    probe.resize(v.size(), false);
    for (const CompiledFormula& f : env_trans)
      if (!f(v, probe)) return "step " + std::to_string(step) + ": the drawn inputs break rho_e";
    const std::vector<int> moves = strategy.moves(state, *inputs);
    if (moves.size() != 1) return "step " + std::to_string(step) + ": no move for admissible inputs";
    const int next = moves[0];
    const std::vector<bool>& w = strategy.valuation(next);
    for (const CompiledFormula& f : sys_trans)
      if (!f(v, w)) return "step " + std::to_string(step) + ": the move breaks rho_s";
    const std::size_t j = strategy.goal(state);
    const bool met = goals[j](v, w);
    const std::size_t expected = met ? (j + 1) % goals.size() : j;
    if (strategy.goal(next) != expected) return "step " + std::to_string(step) + ": the goal index moved wrongly";
    // The bound the ranks give: short of the goal, the cell falls, or stays (r the same, i not
    // larger) on a step that violates the environment's liveness i; so once the environment meets
    // its livenesses, the goal comes within the number of cells.
    if (!met) {
      const StrategyCell from = strategy.cell(state), to = strategy.cell(next);
      const bool lower = to.r < from.r;
      const bool same_unfair = to.r == from.r && to.i <= from.i && !env_goals[from.i](v, w);
      if (!lower && !same_unfair) return "step " + std::to_string(step) + ": the rank does not progress toward the goal";
    }
    state = next;
  }
  return "";
}

}  // namespace

TEST(SymbolicAgreement, RandomSpecsMoveForMoveAndRandomRunsKeepTheSpec) {
#ifdef __SANITIZE_ADDRESS__
  const std::uint64_t count = 60;
#else
  const std::uint64_t count = 2500;  // the differential test's 2 500 (60 under the sanitizers: a BddManager each costs the most)
#endif
  int controllers = 0, states = 0, failures = 0;
  for (std::uint64_t seed = 1000; seed < 1000 + count && failures < 5; ++seed) {
    std::mt19937_64 rng(seed);
    const RandomSpecShape shape = differential_shape(rng);
    const Gr1Spec spec = random_spec(rng, shape);
    for (InitSemantics semantics : {InitSemantics::Standard, InitSemantics::Robotics}) {
      SynthesisOptions options;
      options.semantics = semantics;
      options.symbolic_controller = true;
      const SynthesisResult got = synthesize(spec, options);
      if (!got.realizable) {
        EXPECT_FALSE(got.symbolic.has_value());
        continue;
      }
      ASSERT_TRUE(got.controller && got.symbolic) << "seed " << seed;
      // Through the file, as another process would read it.
      const SymbolicController read = parse_symbolic_file(write_symbolic_file(*got.symbolic), "test.sym");
      SymbolicStrategy symbolic(read);
      ++controllers;
      const std::string diff = mnemo::testing::compare_moves(*got.controller, symbolic);
      std::string run = check_random_run(spec, symbolic, seed);
      states += static_cast<int>(symbolic.states_met());
      if (!diff.empty() || !run.empty()) {
        ++failures;
        ADD_FAILURE() << "seed " << seed << ", " << (semantics == InitSemantics::Standard ? "standard" : "robotics")
                      << ": " << diff << run << "\n" << write_slugsin(spec);
      }
    }
  }
  std::printf("%d symbolic controllers compared move for move (%d states met), %d failures\n", controllers, states, failures);
  EXPECT_GT(controllers, static_cast<int>(count) / 4);
}

// Realizable corpus specifications slugs solves in under a second, with explicit controllers of at
// most 60 000 transitions: move for move through the file, and a random run of each checked.
TEST(SymbolicAgreement, CorpusSpecsMoveForMove) {
  namespace fs = std::filesystem;
  const fs::path bench = fs::path(MNEMO_SHARED_DIR) / "bench";
  const fs::path tsv = bench / "slugs-reference.tsv";
  if (!fs::exists(tsv)) GTEST_SKIP() << "slugs reference verdicts not found at " << tsv;
  std::ifstream in(tsv);
  std::string line;
  std::getline(in, line);
  int compared = 0;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string spec_path, verdict, seconds;
    fields >> spec_path >> verdict >> seconds;
    if (verdict != "realizable" || std::stod(seconds) > 1.0) continue;
#ifdef __SANITIZE_ADDRESS__
    if (spec_path.rfind("examples/", 0) != 0) continue;  // under ASan+UBSan (about 30x slower) the small ones
#endif
    const auto start = std::chrono::steady_clock::now();
    const Gr1Spec spec = read_slugsin((bench / "slugsin" / spec_path).string());
    SynthesisOptions options;
    options.symbolic_controller = true;
    options.max_controller_size = 60'000;
    SynthesisResult got;
    try {
      got = synthesize(spec, options);
    } catch (const ControllerTooLarge&) {
      continue;
    }
    ASSERT_TRUE(got.realizable && got.controller && got.symbolic) << spec_path;
    SymbolicStrategy symbolic(parse_symbolic_file(write_symbolic_file(*got.symbolic), spec_path));
    EXPECT_EQ(mnemo::testing::compare_moves(*got.controller, symbolic), "") << spec_path;
    EXPECT_EQ(check_random_run(spec, symbolic, 5), "") << spec_path;
    ++compared;
    std::printf("%-55s %7zu states, %5.2f s\n", spec_path.c_str(), got.controller->states.size(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  EXPECT_GE(compared, 15);
}
