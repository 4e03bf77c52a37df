// Issue #27: the eager strategy against the explicit oracle on random specifications. Every eager
// controller (explicit and symbolic: the same moves) passes the explicit verifier; in every
// reachable state from which the system can force its current goal without the environment's help
// (explicit_forced_progress), every move reaches that goal or lowers the forced distance to it:
// the eager controller never waits where a forced-progress move exists. The standard strategy is
// verified too, and the states where it waits although it could force progress are counted (the
// difference the issue is about).
#include <gtest/gtest.h>

#include <cstdio>

#include "explicit/explicit.hpp"
#include "reachable.hpp"
#include "formula/formula.hpp"
#include "io/slugsin.hpp"
#include "synth/synthesis.hpp"

using namespace mnemo;

namespace {

struct Tally {
  int controllers = 0, forced_states = 0, waits[2] = {0, 0}, failures = 0;
};

// The reachable states (v, j) with a forced distance d > 0 whose some move neither reaches goal j
// nor lowers d: waits where progress could be forced.
int waits_where_progress_is_forced(const Gr1Spec& spec, const Controller& c, const ForcedProgress& forced, int& forced_states) {
  std::vector<CompiledFormula> goals;
  for (const Formula& f : spec.livenesses(Part::SysLiveness)) goals.emplace_back(f);
  int waits = 0;
  for (int s : mnemo::testing::reachable_states(c)) {
    const ControllerState& st = c.states[static_cast<std::size_t>(s)];
    const std::size_t j = std::stoul(st.rank);
    const int d = forced.distance[j][mnemo::testing::index_of(st.valuation)];
    if (d > 0) ++forced_states;
    bool waited = false;
    for (int t : st.successors) {
      if (d <= 0) continue;
      const std::vector<bool>& w = c.states[static_cast<std::size_t>(t)].valuation;
      const std::size_t wi = mnemo::testing::index_of(w);
      const bool goal = goals[j](st.valuation, w) && forced.winning[wi];
      const int dw = forced.distance[j][wi];
      if (!goal && !(dw > 0 && dw < d)) waited = true;
    }
    waits += waited;
  }
  return waits;
}

void check_one(std::uint64_t seed, Tally& tally) {
  std::mt19937_64 rng(seed);
  const RandomSpecShape shape = differential_shape(rng);
  const Gr1Spec spec = random_spec(rng, shape);
  const ExplicitVerdicts oracle = explicit_verdicts(spec);
  if (!oracle.standard) return;
  const ForcedProgress forced = explicit_forced_progress(spec);
  for (StrategyKind kind : {StrategyKind::Eager, StrategyKind::Standard}) {
    SynthesisOptions options;
    options.strategy = kind;
    const SynthesisResult got = synthesize(spec, options);
    ASSERT_TRUE(got.realizable && got.controller) << "seed " << seed;
    ++tally.controllers;
    const VerifyResult v = verify_controller(spec, *got.controller, InitSemantics::Standard);
    if (!v.ok) {
      ++tally.failures;
      ADD_FAILURE() << "seed " << seed << ", " << strategy_name(kind) << ": the controller is wrong: " << v.violation
                    << "\n" << write_slugsin(spec);
      continue;
    }
    int forced_states = 0;
    const int waits = waits_where_progress_is_forced(spec, *got.controller, forced, forced_states);
    tally.waits[kind == StrategyKind::Eager ? 0 : 1] += waits;
    if (kind == StrategyKind::Eager) {
      tally.forced_states += forced_states;
      if (waits > 0) {
        ++tally.failures;
        ADD_FAILURE() << "seed " << seed << ": the eager controller waits in " << waits
                      << " states where it could force its goal\n" << write_slugsin(spec);
      }
    }
  }
}

}  // namespace

TEST(Eager, EveryControllerIsVerifiedAndTheEagerOneNeverWaitsWhereProgressIsForced) {
  Tally tally;
  mnemo::testing::for_seeds(7000, 1200, 100, tally.failures, [&](std::uint64_t seed) { check_one(seed, tally); });
  std::printf("%d controllers verified; %d reachable eager states can force their goal; states waiting there: "
              "eager %d, standard %d\n",
              tally.controllers, tally.forced_states, tally.waits[0], tally.waits[1]);
  EXPECT_GT(tally.forced_states, 100);
  EXPECT_GT(tally.waits[1], 0) << "the standard strategy should be seen waiting where it could progress";
}
