// memory-never-set, unreachable-region, losing-initial-states and trivial-controller (both cases) on random
// .slugsin specifications, against brute force over every valuation (no BDDs): reachability by a
// search over the pairs of states both safeties allow, and each allowed start judged by the
// explicit GR(1) oracle (src/explicit/) on the specification started there alone.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "analysis/checks/losing_initial_states.hpp"
#include "analysis/checks/memory_never_set.hpp"
#include "analysis/checks/trivial_controller.hpp"
#include "analysis/checks/unreachable_region.hpp"
#include "explicit/explicit.hpp"

namespace mnemo::analysis {
namespace {

std::vector<bool> valuation(std::size_t state, int n) {
  std::vector<bool> v(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) v[static_cast<std::size_t>(k)] = ((state >> k) & 1) != 0;
  return v;
}

// The states some run reaches while both keep their safety, by breadth-first search.
std::vector<bool> reachable(const Gr1Spec& spec) {
  const int n = spec.num_vars();
  const std::size_t size = std::size_t{1} << n;
  const Formula init = f_and(spec.conjunction(Part::EnvInit), spec.conjunction(Part::SysInit));
  const Formula step = f_and(spec.conjunction(Part::EnvTrans), spec.conjunction(Part::SysTrans));
  std::vector<bool> seen(size, false);
  std::vector<std::size_t> queue;
  for (std::size_t s = 0; s < size; ++s)
    if (evaluate(init, valuation(s, n), valuation(s, n))) {
      seen[s] = true;
      queue.push_back(s);
    }
  for (std::size_t head = 0; head < queue.size(); ++head)
    for (std::size_t t = 0; t < size; ++t)
      if (!seen[t] && evaluate(step, valuation(queue[head], n), valuation(t, n))) {
        seen[t] = true;
        queue.push_back(t);
      }
  return seen;
}

Formula cube(const std::vector<bool>& v, const std::vector<int>& vars) {
  std::vector<Formula> literals;
  for (int k : vars) literals.push_back(v[static_cast<std::size_t>(k)] ? f_atom(k) : f_not(f_atom(k)));
  return f_and(literals);
}

TEST(ModelChecksOracle, RandomSpecsAgreeWithBruteForce) {
  constexpr int kSpecs = 60;  // a few seconds of CPU; more under the sanitizers
  std::mt19937_64 rng(19);
  RandomSpecShape shape;
  shape.inputs = 2;
  shape.outputs = 2;
  shape.max_requirements = 3;
  shape.max_depth = 3;
  int never_set = 0, unreachable = 0, with_losing = 0, trivial = 0, goals_always = 0;
  for (int n = 0; n < kSpecs; ++n) {
    SCOPED_TRACE("spec " + std::to_string(n));
    const InitSemantics semantics = n % 2 ? InitSemantics::Robotics : InitSemantics::Standard;
    Problem p = problem_from_slugsin(random_spec(rng, shape), semantics);
    const std::vector<int> outputs = p.spec.outputs();
    const int vars = p.spec.num_vars();
    // Every output as a memory, and the two outputs as the bits of four regions.
    for (int y : outputs) p.memories.push_back({y, "output " + std::to_string(y), -1});
    p.regions = {"r0", "r1", "r2", "r3"};
    p.region_bits = outputs;

    const std::vector<bool> seen = reachable(p.spec);
    std::vector<int> expected_never;
    for (int y : outputs) {
      bool set = false;
      for (std::size_t s = 0; s < seen.size(); ++s) set = set || (seen[s] && valuation(s, vars)[static_cast<std::size_t>(y)]);
      if (!set) expected_never.push_back(y);
    }
    EXPECT_EQ(memories_never_set(p), expected_never);
    never_set += !expected_never.empty();

    std::vector<std::string> expected_unreachable;
    for (std::size_t code = 0; code < 4; ++code) {
      bool entered = false;
      for (std::size_t s = 0; s < seen.size(); ++s) {
        const std::vector<bool> v = valuation(s, vars);
        const std::size_t at = (v[static_cast<std::size_t>(outputs[0])] ? 2 : 0) + (v[static_cast<std::size_t>(outputs[1])] ? 1 : 0);
        entered = entered || (seen[s] && at == code);
      }
      if (!entered) expected_unreachable.push_back(p.regions[code]);
    }
    EXPECT_EQ(unreachable_regions(p), expected_unreachable);
    unreachable += !expected_unreachable.empty();

    // Each allowed start alone: won or lost, by the explicit oracle.
    const Formula init = f_and(p.spec.conjunction(Part::EnvInit), p.spec.conjunction(Part::SysInit));
    double allowed = 0, losing = 0;
    std::vector<int> all(static_cast<std::size_t>(vars));
    for (int k = 0; k < vars; ++k) all[static_cast<std::size_t>(k)] = k;
    for (std::size_t s = 0; s < seen.size(); ++s) {
      const std::vector<bool> v = valuation(s, vars);
      if (!evaluate(init, v, v)) continue;
      ++allowed;
      Gr1Spec from_here = p.spec;
      from_here[Part::EnvInit] = {Requirement{cube(v, p.spec.inputs()), {}, -1}};
      from_here[Part::SysInit] = {Requirement{cube(v, all), {}, -1}};
      if (!explicit_realizable(from_here, InitSemantics::Robotics)) ++losing;
    }
    const LosingStarts l = losing_starts(p);
    EXPECT_EQ(l.allowed, allowed);
    EXPECT_EQ(l.losing, losing);
    EXPECT_EQ(l.example.has_value(), losing > 0);
    with_losing += losing > 0 && losing < allowed;

    // Standing still (every region bit, here every output, kept) by the explicit oracle.
    const bool realizable = explicit_realizable(p.spec, semantics);
    Gr1Spec still = p.spec;
    for (int y : outputs) still[Part::SysTrans].push_back({f_iff(f_atom(y, true), f_atom(y)), {}, -1});
    const Triviality t = triviality(p);
    bool always = !p.spec[Part::SysLiveness].empty();
    const Formula step = f_and(p.spec.conjunction(Part::EnvTrans), p.spec.conjunction(Part::SysTrans));
    for (const Formula& goal : p.spec.livenesses(Part::SysLiveness))
      for (std::size_t v = 0; v < seen.size() && always; ++v)
        for (std::size_t w = 0; w < seen.size() && always && seen[v]; ++w)
          if (evaluate(step, valuation(v, vars), valuation(w, vars)) && !evaluate(goal, valuation(v, vars), valuation(w, vars)))
            always = false;
    if (realizable) {
      EXPECT_EQ(t.goals_always_hold, always);
    }
    goals_always += realizable && always;
    EXPECT_EQ(t.realizable, realizable);
    EXPECT_EQ(t.never_moves, realizable && explicit_realizable(still, semantics));
    trivial += t.never_moves;
  }
  // The random shapes reach every case often enough for the comparison to mean something.
  EXPECT_GE(never_set, 4) << never_set;
  EXPECT_GE(unreachable, 4) << unreachable;
  EXPECT_GE(with_losing, 4) << with_losing;
  EXPECT_GE(trivial, 4) << trivial;
  EXPECT_GE(goals_always, 4) << goals_always;
  std::cout << "never set " << never_set << ", unreachable " << unreachable << ", losing " << with_losing
            << ", trivial " << trivial << ", goals always hold " << goals_always << " of " << kSpecs << "\n";
}

}  // namespace
}  // namespace mnemo::analysis
