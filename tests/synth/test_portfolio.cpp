// The portfolio (synth/portfolio.hpp) must answer as synthesize() does, whichever of its raced
// configurations wins; the result's bytes between processes (synth/result_codec.hpp) must decode
// to what was encoded and refuse what was not an encoding.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <stdexcept>

#include "explicit/explicit.hpp"
#include "io/slugsin.hpp"
#include "synth/bdd_manager.hpp"
#include "synth/portfolio.hpp"
#include "synth/result_codec.hpp"
#include "same_controller.hpp"

using namespace mnemo;
using mnemo::testing::expect_same_result;
namespace fs = std::filesystem;

namespace {

double stat_of(const SynthesisResult& r, const std::string& name) {
  for (const SynthesisStat& s : r.stats)
    if (s.name == name) return s.value;
  ADD_FAILURE() << "no stat " << name;
  return -1;
}

// Both configurations started at once (no stagger), so either may win.
PortfolioOptions raced(int jobs) {
  PortfolioOptions p;
  p.configurations = portfolio_configurations(SynthesisOptions{}, jobs);
  p.stagger_seconds = 0;
  return p;
}

}  // namespace

TEST(ResultCodec, RoundTripsRandomResults) {
  std::mt19937_64 rng(7);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  for (int round = 0; round < 200; ++round) {
    SynthesisResult r;
    r.realizable = pick(0, 1) == 1;
    for (int k = pick(0, 5); k > 0; --k) r.stats.push_back({"stat." + std::to_string(pick(0, 99)), pick(-5, 5) * 0.37});
    if (pick(0, 2) > 0) {
      Controller c;
      int vars = pick(0, 20);  // widths that are and are not multiples of 8
      for (int v = 0; v < vars; ++v) c.variables.push_back("v" + std::to_string(v));
      c.num_inputs = static_cast<std::size_t>(pick(0, vars));
      int states = pick(0, 30);
      for (int s = 0; s < states; ++s) {
        ControllerState st;
        for (int v = 0; v < vars; ++v) st.valuation.push_back(pick(0, 1) == 1);
        st.rank = pick(0, 3) == 0 ? "(1,2)" : std::to_string(pick(0, 9));
        for (int t = pick(0, 4); t > 0; --t) st.successors.push_back(pick(0, states - 1));
        c.states.push_back(st);
        if (pick(0, 3) == 0) c.initial.push_back(s);
      }
      r.controller = c;
    }
    SynthesisResult back = decode_result(encode_result(r));
    expect_same_result(r, back, "round " + std::to_string(round));
    ASSERT_EQ(r.stats.size(), back.stats.size());
    for (std::size_t k = 0; k < r.stats.size(); ++k) {
      EXPECT_EQ(r.stats[k].name, back.stats[k].name);
      EXPECT_EQ(r.stats[k].value, back.stats[k].value);
    }
  }
}

TEST(ResultCodec, RefusesTruncatedAndTrailingBytes) {
  SynthesisResult r;
  r.realizable = true;
  r.stats.push_back({"time.fixpoint", 1.5});
  Controller c;
  c.variables = {"a", "b", "c"};
  c.num_inputs = 1;
  c.initial = {0};
  c.states.push_back({{true, false, true}, "0", {0, 1}});
  c.states.push_back({{false, false, true}, "1", {0}});
  r.controller = c;
  const std::string bytes = encode_result(r);
  for (std::size_t n = 0; n < bytes.size(); ++n)
    EXPECT_THROW(decode_result(std::string_view(bytes).substr(0, n)), std::runtime_error) << "prefix " << n;
  EXPECT_THROW(decode_result(bytes + "x"), std::runtime_error);
}

TEST(Portfolio, ConfigurationsDifferInClusterBudgetOrOrder) {
  SynthesisOptions base;
  EXPECT_EQ(portfolio_configurations(base, 1).size(), 1u);
  std::vector<SynthesisOptions> five = portfolio_configurations(base, 5);
  ASSERT_EQ(five.size(), 5u);
  for (std::size_t a = 0; a < five.size(); ++a)
    for (std::size_t b = a + 1; b < five.size(); ++b)
      EXPECT_TRUE(five[a].cluster_nodes != five[b].cluster_nodes || five[a].force_order != five[b].force_order)
          << a << " and " << b << " are the same configuration";
  EXPECT_EQ(five[0].cluster_nodes, base.cluster_nodes);
  EXPECT_EQ(five[0].force_order, base.force_order);
  base.cluster_nodes = 1000;  // a budget the portfolio would add is not raced twice
  std::vector<SynthesisOptions> around = portfolio_configurations(base, 5);
  EXPECT_EQ(around.size(), 4u);
  for (std::size_t k = 1; k < around.size(); ++k)
    EXPECT_TRUE(around[k].cluster_nodes != 1000 || around[k].force_order) << k;
}

// Random small specifications, both semantics: the raced answer is synthesize()'s answer.
TEST(Portfolio, SameResultAsOneProcessOnRandomSpecs) {
  std::mt19937_64 rng(2026);
  for (int round = 0; round < 25; ++round) {
    RandomSpecShape shape;
    shape.inputs = std::uniform_int_distribution<int>(0, 3)(rng);
    shape.outputs = std::uniform_int_distribution<int>(1, 4)(rng);
    Gr1Spec spec = random_spec(rng, shape);
    for (InitSemantics semantics : {InitSemantics::Standard, InitSemantics::Robotics}) {
      PortfolioOptions portfolio = raced(2);
      for (SynthesisOptions& c : portfolio.configurations) c.semantics = semantics;
      SynthesisOptions alone;
      alone.semantics = semantics;
      expect_same_result(synthesize(spec, alone), synthesize_portfolio(spec, portfolio),
                         "round " + std::to_string(round));
    }
  }
}

TEST(Portfolio, SameControllerAsOneProcessOnCorpusSpecs) {
  fs::path dir = fs::path(MNEMO_SHARED_DIR) / "bench" / "slugsin";
  if (!fs::exists(dir)) GTEST_SKIP() << "shared bench not found at " << dir;
  for (const char* name : {"examples/firefighting.slugsin", "genbuf/genbuf_05.slugsin", "amba/amba_01.slugsin",
                           "generators/factory_assembly_4x3_1_1errors.slugsin"}) {
    Gr1Spec spec = read_slugsin((dir / name).string());
    SynthesisResult raced_result = synthesize_portfolio(spec, raced(3));
    expect_same_result(synthesize(spec), raced_result, name);
    EXPECT_EQ(stat_of(raced_result, "portfolio.processes"), 3) << name;
    EXPECT_GT(stat_of(raced_result, "portfolio.peak_mib_sum"), 0) << name;
  }
}

// A specification answered within the stagger never starts the second process.
TEST(Portfolio, QuickSpecsUseOneProcess) {
  Gr1Spec spec = parse_slugsin("[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n! ^ a' b'\n", "quick.slugsin");
  PortfolioOptions portfolio;
  portfolio.configurations = portfolio_configurations(SynthesisOptions{}, 2);
  portfolio.stagger_seconds = 60;
  SynthesisResult r = synthesize_portfolio(spec, portfolio);
  EXPECT_TRUE(r.realizable);
  EXPECT_EQ(stat_of(r, "portfolio.processes"), 1);
  EXPECT_EQ(stat_of(r, "portfolio.winner"), 0);
}

// When every run fails, the caller hears why. Here each child finds BuDDy already initialized,
// since the parent holds a manager (the process-wide rule of synth/bdd_manager.hpp).
TEST(Portfolio, ReportsWhyEveryRunFailed) {
  Gr1Spec spec = parse_slugsin("[INPUT]\na\n[OUTPUT]\nb\n", "failing.slugsin");
  BddManager held(spec.num_vars());
  try {
    synthesize_portfolio(spec, raced(2));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("already initialized"), std::string::npos) << e.what();
  }
}
