// THE differential test: on thousands of random specifications, the BDD engine (synth/) and the
// explicit oracle agree on realizability in both initial-state semantics, and every controller the
// engine extracts passes the explicit verifier. A failure prints its seed and the specification.
#include <gtest/gtest.h>

#include <cstdio>

#include "explicit/explicit.hpp"
#include "io/slugsin.hpp"
#include "synth/synthesis.hpp"

using namespace mnemo;

namespace {

struct Tally {
  int specs = 0, realizable[2] = {0, 0}, controllers = 0, states = 0, failures = 0;
  int stronger = 0, stronger_rejected = 0;
};

// The specification made harder for the system: one more system requirement, or one environment
// assumption fewer (taken from another random specification of the same variables).
Gr1Spec strengthened(const Gr1Spec& spec, std::mt19937_64& rng, const RandomSpecShape& shape) {
  Gr1Spec harder = spec;
  for (;;) {
    const Part p = kAllParts[std::uniform_int_distribution<std::size_t>(0, kAllParts.size() - 1)(rng)];
    const bool env = p == Part::EnvInit || p == Part::EnvTrans || p == Part::EnvLiveness;
    if (env) {
      if (harder[p].empty()) continue;
      harder[p].erase(harder[p].begin() + std::uniform_int_distribution<long>(0, static_cast<long>(harder[p].size()) - 1)(rng));
      return harder;
    }
    const Gr1Spec other = random_spec(rng, shape);
    if (other[p].empty()) continue;
    harder[p].push_back(other[p].front());
    return harder;
  }
}

// A controller the verifier accepts proves the specification realizable: check that against the
// oracle on the controller's own specification under the other semantics, and on harder ones.
void check_verifier_soundness(const Gr1Spec& spec, const Controller& controller, std::uint64_t seed,
                              std::mt19937_64& rng, const RandomSpecShape& shape, Tally& tally) {
  std::vector<Gr1Spec> harder{spec};
  for (int k = 0; k < 2; ++k) harder.push_back(strengthened(spec, rng, shape));
  for (const Gr1Spec& h : harder) {
    const ExplicitVerdicts oracle = explicit_verdicts(h);
    for (InitSemantics semantics : {InitSemantics::Standard, InitSemantics::Robotics}) {
      if (semantics == InitSemantics::Standard ? oracle.standard : oracle.robotics) continue;
      ++tally.stronger;
      const VerifyResult v = verify_controller(h, controller, semantics);
      tally.stronger_rejected += !v.ok;
      if (v.ok) {
        ++tally.failures;
        ADD_FAILURE() << "seed " << seed << ": the verifier accepts a controller for an unrealizable specification ("
                      << (semantics == InitSemantics::Standard ? "standard" : "robotics") << ")\n"
                      << write_slugsin(h);
      }
    }
  }
}

void check_one(std::uint64_t seed, Tally& tally) {
  std::mt19937_64 rng(seed);
  const RandomSpecShape shape = differential_shape(rng);
  const Gr1Spec spec = random_spec(rng, shape);
  ++tally.specs;
  const ExplicitVerdicts oracle = explicit_verdicts(spec);
  for (InitSemantics semantics : {InitSemantics::Standard, InitSemantics::Robotics}) {
    const char* name = semantics == InitSemantics::Standard ? "standard" : "robotics";
    const bool expected = semantics == InitSemantics::Standard ? oracle.standard : oracle.robotics;
    SynthesisOptions options;
    options.semantics = semantics;
    const SynthesisResult got = synthesize(spec, options);
    tally.realizable[semantics == InitSemantics::Standard ? 0 : 1] += expected;
    if (got.realizable != expected) {
      ++tally.failures;
      ADD_FAILURE() << "seed " << seed << ", " << name << " semantics: oracle says "
                    << (expected ? "realizable" : "unrealizable") << ", synthesize() says "
                    << (got.realizable ? "realizable" : "unrealizable") << "\n"
                    << write_slugsin(spec);
      continue;
    }
    if (!got.realizable) continue;
    if (!got.controller) {
      ++tally.failures;
      ADD_FAILURE() << "seed " << seed << ", " << name << ": realizable but no controller";
      continue;
    }
    ++tally.controllers;
    tally.states += static_cast<int>(got.controller->states.size());
    const VerifyResult v = verify_controller(spec, *got.controller, semantics);
    if (!v.ok) {
      ++tally.failures;
      ADD_FAILURE() << "seed " << seed << ", " << name << " semantics: the extracted controller ("
                    << got.controller->states.size() << " states) is wrong: " << v.violation << "\n"
                    << write_slugsin(spec);
      continue;
    }
    check_verifier_soundness(spec, *got.controller, seed, rng, shape, tally);
  }
}

}  // namespace

TEST(Differential, BddEngineAgreesWithTheExplicitOracle) {
  Tally tally;
#ifdef __SANITIZE_ADDRESS__
  const std::uint64_t count = 200;  // under ASan+UBSan (about 30x slower) a sample looks for memory errors
#else
  const std::uint64_t count = 2500;
#endif
  const std::uint64_t first = 1000;
  for (std::uint64_t seed = first; seed < first + count && tally.failures < 5; ++seed) check_one(seed, tally);
  std::printf("%d specs: realizable %d standard, %d robotics; %d controllers verified (%d states); "
              "%d checks against unrealizable specifications, %d rejected; %d failures\n",
              tally.specs, tally.realizable[0], tally.realizable[1], tally.controllers, tally.states,
              tally.stronger, tally.stronger_rejected, tally.failures);
  EXPECT_GT(tally.realizable[0], tally.specs / 4);
  EXPECT_LT(tally.realizable[1], tally.specs * 3 / 4);
}
