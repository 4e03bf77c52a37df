// verify_symbolic (synth/symbolic_verify.hpp) against the explicit verifier: on random
// specifications it accepts every symbolic controller synthesis makes; and of controllers whose sets
// were damaged (one X or Y layer, or Z, replaced by another set of the file), every one it accepts
// is correct: unrolled into an explicit table, the explicit verifier (src/explicit/) accepts it too.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "explicit/explicit.hpp"
#include "io/slugsin.hpp"
#include "synth/symbolic_strategy.hpp"
#include "synth/symbolic_verify.hpp"
#include "synth/synthesis.hpp"

using namespace mnemo;

namespace {

// The symbolic controller's reachable part as an explicit table (every input tried), or nullopt
// when the controller fails on the way (a damaged one may find a state outside its layers).
std::optional<Controller> unrolled(const SymbolicController& c, std::size_t max_states) {
  try {
    SymbolicStrategy s(c);
    Controller t;
    t.variables = s.variables();
    t.num_inputs = s.num_inputs();
    std::map<int, int> index;  // symbolic state -> table state
    std::vector<int> queue;
    auto add = [&](int state) {
      auto [it, fresh] = index.emplace(state, static_cast<int>(t.states.size()));
      if (fresh) {
        t.states.push_back({s.valuation(state), s.rank(state), {}});
        queue.push_back(state);
      }
      return it->second;
    };
    // Every start state: each full valuation the controller accepts as a start.
    const std::size_t n = t.variables.size();
    for (std::size_t code = 0; code < (std::size_t{1} << n); ++code) {
      std::vector<std::pair<int, bool>> fixed;
      for (std::size_t k = 0; k < n; ++k) fixed.push_back({static_cast<int>(k), ((code >> k) & 1) != 0});
      if (auto start = s.start(fixed, {})) t.initial.push_back(add(*start));
    }
    for (std::size_t q = 0; q < queue.size(); ++q) {
      if (t.states.size() > max_states) return std::nullopt;
      const int state = queue[q];
      std::vector<int> successors;
      for (std::size_t code = 0; code < (std::size_t{1} << t.num_inputs); ++code) {
        std::vector<bool> inputs(t.num_inputs);
        for (std::size_t k = 0; k < t.num_inputs; ++k) inputs[k] = (code >> k) & 1;
        for (int next : s.moves(state, inputs)) successors.push_back(add(next));
      }
      t.states[static_cast<std::size_t>(index.at(state))].successors = successors;
    }
    return t;
  } catch (const std::logic_error&) {
    return std::nullopt;
  }
}

}  // namespace

TEST(SymbolicVerify, AcceptsWhatSynthesisMakesAndOnlyCorrectDamagedControllers) {
#ifdef __SANITIZE_ADDRESS__
  const std::uint64_t count = 40;
#else
  const std::uint64_t count = 120;
#endif
  int genuine = 0, damaged = 0, rejected = 0, accepted_checked = 0;
  for (std::uint64_t seed = 5000; seed < 5000 + count; ++seed) {
    std::mt19937_64 rng(seed);
    RandomSpecShape shape;
    shape.inputs = std::uniform_int_distribution<int>(0, 2)(rng);
    shape.outputs = std::uniform_int_distribution<int>(1, 4)(rng);
    const Gr1Spec spec = random_spec(rng, shape);
    for (InitSemantics semantics : {InitSemantics::Standard, InitSemantics::Robotics}) {
      SynthesisOptions options;
      options.semantics = semantics;
      options.extract_controller = false;
      options.symbolic_controller = true;
      const SynthesisResult got = synthesize(spec, options);
      if (!got.realizable) continue;
      const SymbolicVerifyResult v = verify_symbolic(spec, *got.symbolic, semantics, "test.sym");
      EXPECT_TRUE(v.ok) << "seed " << seed << ": " << v.violation << "\n" << write_slugsin(spec);
      ++genuine;
      // Damage: one set replaced by another root of the file.
      SymbolicController bad = *got.symbolic;
      std::vector<std::uint32_t*> sets{&bad.z};
      for (SymbolicGoal& g : bad.goals) {
        for (auto& y : g.y) sets.push_back(&y);
        for (auto& layer : g.x)
          for (auto& x : layer) sets.push_back(&x);
      }
      std::vector<std::uint32_t> values{0, 1};
      for (auto* p : sets) values.push_back(*p);
      *sets[std::uniform_int_distribution<std::size_t>(0, sets.size() - 1)(rng)] =
          values[std::uniform_int_distribution<std::size_t>(0, values.size() - 1)(rng)];
      ++damaged;
      const SymbolicVerifyResult w = verify_symbolic(spec, bad, semantics, "bad.sym");
      if (!w.ok) {
        ++rejected;
        continue;
      }
      const std::optional<Controller> table = unrolled(bad, 5000);
      ASSERT_TRUE(table.has_value()) << "seed " << seed << ": accepted, but the controller fails when run";
      const VerifyResult e = verify_controller(spec, *table, semantics);
      EXPECT_TRUE(e.ok) << "seed " << seed << ": accepted a damaged controller the explicit verifier rejects: "
                        << e.violation << "\n" << write_slugsin(spec);
      ++accepted_checked;
    }
  }
  std::printf("%d genuine controllers verified; %d damaged: %d rejected, %d accepted and confirmed explicitly\n", genuine,
              damaged, rejected, accepted_checked);
  EXPECT_GT(genuine, static_cast<int>(count) / 4);
  EXPECT_GT(rejected, damaged / 10);
}
