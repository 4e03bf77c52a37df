// Issue #27, the shortest route: with move costs (gr1/spec.hpp MoveCost, the map's distances in a
// task) the eager controller's forced moves are the cheapest, checked against the explicit oracle
// (explicit_forced_progress' `cost`: the least total cost within which the system can force its
// goal, a min-max shortest path computed state by state) on random specifications with random
// costs. In every reachable state that can force its goal, every move reaches the goal at a cost
// within the state's, or leads to a state whose cost plus the move's is within it: the move is one
// of the allowed set (winning, inside the eager layer) and on a cheapest route. Every controller
// passes the explicit verifier, and the symbolic controller (through its file) makes the same moves.
#include <gtest/gtest.h>

#include <cstdio>

#include "../symbolic/agreement.hpp"
#include "explicit/explicit.hpp"
#include "reachable.hpp"
#include "io/slugsin.hpp"
#include "io/symbolic_file.hpp"
#include "synth/synthesis.hpp"

using namespace mnemo;

namespace {

// Random costs: the transition formulas of another random specification over the same
// propositions (they read everything), each with an extra cost of 0 to 6.
void add_random_costs(std::mt19937_64& rng, const RandomSpecShape& shape, Gr1Spec& spec) {
  RandomSpecShape donor_shape = shape;
  donor_shape.max_requirements = 4;
  const Gr1Spec donor = random_spec(rng, donor_shape);
  std::uniform_int_distribution<int> extra(0, 6);
  for (const Requirement& r : donor[Part::SysTrans]) spec.move_costs.push_back({r.formula, extra(rng)});
}

struct Tally {
  int controllers = 0, forced_states = 0, off_route = 0, cheaper_than_steps = 0, failures = 0;
};

// Reachable states (v, j) with a finite cost d whose some move is not on a cheapest route.
int moves_off_the_cheapest_route(const Gr1Spec& spec, const Controller& c, const ForcedProgress& f, Tally& tally) {
  std::vector<CompiledFormula> goals;
  for (const Formula& g : spec.livenesses(Part::SysLiveness)) goals.emplace_back(g);
  int off = 0;
  for (int s : mnemo::testing::reachable_states(c)) {
    const ControllerState& st = c.states[static_cast<std::size_t>(s)];
    const std::size_t j = std::stoul(st.rank);
    const std::size_t vi = mnemo::testing::index_of(st.valuation);
    const int d = f.cost[j][vi];
    if (d > 0) ++tally.forced_states;
    bool bad = false;
    for (int t : st.successors) {
      if (d <= 0) continue;
      const std::vector<bool>& w = c.states[static_cast<std::size_t>(t)].valuation;
      const std::size_t wi = mnemo::testing::index_of(w);
      const int move = f.move_cost(vi, wi);
      const bool goal = goals[j](st.valuation, w) && f.winning[wi] && move <= d;
      const int dw = f.cost[j][wi];
      if (!goal && !(dw > 0 && move + dw <= d)) bad = true;
      // A move that does not lower the forced distance in steps: the cost chose a longer route.
      if (!goals[j](st.valuation, w) && f.distance[j][wi] >= f.distance[j][vi]) ++tally.cheaper_than_steps;
    }
    off += bad;
  }
  return off;
}

void check_one(std::uint64_t seed, Tally& tally) {
  std::mt19937_64 rng(seed);
  const RandomSpecShape shape = differential_shape(rng);
  Gr1Spec spec = random_spec(rng, shape);
  add_random_costs(rng, shape, spec);
  if (!explicit_verdicts(spec).standard) return;
  const ForcedProgress forced = explicit_forced_progress(spec);
  SynthesisOptions options;
  options.symbolic_controller = true;
  const SynthesisResult got = synthesize(spec, options);
  ASSERT_TRUE(got.realizable && got.controller && got.symbolic) << "seed " << seed;
  ++tally.controllers;
  const VerifyResult v = verify_controller(spec, *got.controller, InitSemantics::Standard);
  if (!v.ok) {
    ++tally.failures;
    ADD_FAILURE() << "seed " << seed << ": the controller is wrong: " << v.violation << "\n" << write_slugsin(spec);
    return;
  }
  const int off = moves_off_the_cheapest_route(spec, *got.controller, forced, tally);
  if (off > 0) {
    ++tally.failures;
    ADD_FAILURE() << "seed " << seed << ": " << off << " states move off the cheapest route\n" << write_slugsin(spec);
  }
  const SymbolicController read = parse_symbolic_file(write_symbolic_file(*got.symbolic), "test.sym");
  SymbolicStrategy symbolic(read);
  const std::string diff = mnemo::testing::compare_moves(*got.controller, symbolic);
  if (!diff.empty()) {
    ++tally.failures;
    ADD_FAILURE() << "seed " << seed << ": the symbolic controller differs: " << diff << "\n" << write_slugsin(spec);
  }
}

}  // namespace

TEST(EagerCost, EveryForcedMoveIsOnACheapestRouteAndTheSymbolicControllerAgrees) {
  Tally tally;
  mnemo::testing::for_seeds(9000, 800, 60, tally.failures, [&](std::uint64_t seed) { check_one(seed, tally); });
  std::printf("%d controllers with move costs verified; %d reachable states can force their goal; moves that "
              "took a cheaper route than the fewest steps: %d\n",
              tally.controllers, tally.forced_states, tally.cheaper_than_steps);
  EXPECT_GT(tally.forced_states, 100);
  EXPECT_GT(tally.cheaper_than_steps, 0) << "costs should be seen choosing a route other than the fewest steps";
}
