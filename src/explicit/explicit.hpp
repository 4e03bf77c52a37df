// Explicit-state GR(1): the oracle the BDD engine is tested against, and the controller verifier.
//
// Both enumerate valuations one by one and evaluate formulas directly (no BDDs), so they share no
// code with synth/ and can check it. The oracle computes the fixpoint of Piterman, Pnueli and Sa'ar
// (VMCAI 2006) with slugs' transition-based livenesses, exactly as synth/synthesis.hpp states it;
// the verifier decides whether a finite controller implements the specification (a complete check:
// it accepts exactly the controllers all of whose environment-fair plays satisfy the guarantees).
#pragma once

#include <functional>
#include <random>
#include <string>
#include <vector>

#include "automaton/controller.hpp"
#include "gr1/spec.hpp"

namespace mnemo {

// Realizability by the GR(1) fixpoint over explicitly enumerated states (all 2^n valuations).
// Meant for small specifications (n up to about 10); throws std::invalid_argument above 12
// variables, and InputError (check_parts) when a part reads what slugs forbids.
bool explicit_realizable(const Gr1Spec& spec, InitSemantics semantics);

// Both verdicts from one solve (the winning region does not depend on the semantics).
struct ExplicitVerdicts {
  bool standard = false;
  bool robotics = false;
};
ExplicitVerdicts explicit_verdicts(const Gr1Spec& spec);

// For every system liveness j, the forced distance of each state (index: bit k is variable k) to
// its goal: the least k such that the system can force, within k steps and whatever the
// environment does, a transition satisfying J^s_j into the winning region (staying in it), without
// any environment liveness; -1 where it cannot. What an eager strategy must never wait at.
// `cost`: the same ranked by the specification's move costs (gr1/spec.hpp): the least total cost
// within which the system can force the goal (-1 where it cannot; with no costs, `distance`).
struct ForcedProgress {
  std::vector<char> winning;              // Z, by state
  std::vector<std::vector<int>> distance;  // [j][state]
  std::vector<std::vector<int>> cost;      // [j][state]
  std::function<int(std::size_t, std::size_t)> move_cost;  // of the transition between two states
};
ForcedProgress explicit_forced_progress(const Gr1Spec& spec);

struct VerifyResult {
  bool ok = true;
  std::string violation;  // the first violation found, in words, naming states and requirements
};

// Checks that `controller` implements `spec` (columns matched by name; every proposition of the spec
// must be a column): the initial states the semantics demands are present; every edge whose target
// keeps the environment's safety keeps the system's; every next input the environment may choose has
// a successor; no cycle on which every environment liveness holds infinitely often misses a system
// liveness. Only states reachable from the initial ones (all states when `initial` is empty, as for
// a read .aut) along edges that keep rho_e are checked. A spec proposition without a column, a
// valuation of the wrong length or a successor out of range is an InputError.
VerifyResult verify_controller(const Gr1Spec& spec, const Controller& controller, InitSemantics semantics);

struct RandomSpecShape {
  int inputs = 2;
  int outputs = 3;
  int max_requirements = 3;  // per part
  int max_depth = 3;         // of each random formula
};

// A random specification of the given shape, each part obeying slugs' rules for what it may read.
Gr1Spec random_spec(std::mt19937_64& rng, const RandomSpecShape& shape);

// The differential tests' shapes: up to 8 propositions (2^8 states, 2^16 pairs for the oracle).
RandomSpecShape differential_shape(std::mt19937_64& rng);

}  // namespace mnemo
