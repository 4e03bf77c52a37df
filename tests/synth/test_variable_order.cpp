// FORCE's static order (synth/variable_order.hpp): a permutation that brings propositions read
// together side by side, and, like every engine configuration, the same controller as without it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <random>
#include <sstream>
#include <string>

#include "explicit/explicit.hpp"
#include "io/slugsin.hpp"
#include "same_controller.hpp"
#include "synth/synthesis.hpp"
#include "synth/variable_order.hpp"

using namespace mnemo;
namespace fs = std::filesystem;

TEST(VariableOrder, IsAPermutationAndTheSameEachTime) {
  std::mt19937_64 rng(31);
  for (int round = 0; round < 200; ++round) {
    RandomSpecShape shape;
    shape.inputs = std::uniform_int_distribution<int>(0, 4)(rng);
    shape.outputs = std::uniform_int_distribution<int>(1, 5)(rng);
    Gr1Spec spec = random_spec(rng, shape);
    std::vector<int> order = force_variable_order(spec);
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<int> all(static_cast<std::size_t>(spec.num_vars()));
    std::iota(all.begin(), all.end(), 0);
    ASSERT_EQ(sorted, all) << "round " << round;
    EXPECT_EQ(force_variable_order(spec), order) << "round " << round;
  }
}

// Eight outputs each tied to its own input, declared inputs first: in the declaration order every
// pair is eight levels apart; FORCE puts each output next to its input.
TEST(VariableOrder, PutsPropositionsReadTogetherSideBySide) {
  std::ostringstream text;
  text << "[INPUT]\n";
  for (int k = 0; k < 8; ++k) text << 'a' << k << '\n';
  text << "[OUTPUT]\n";
  for (int k = 0; k < 8; ++k) text << 'b' << k << '\n';
  text << "[SYS_TRANS]\n";
  for (int k = 0; k < 8; ++k) text << "! ^ a" << k << "' b" << k << "'\n";
  Gr1Spec spec = parse_slugsin(text.str(), "pairs.slugsin");
  std::vector<int> order = force_variable_order(spec);
  std::vector<int> level(order.size());
  for (std::size_t l = 0; l < order.size(); ++l) level[static_cast<std::size_t>(order[l])] = static_cast<int>(l);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(std::abs(level[k] - level[k + 8]), 1) << "a" << k << ", b" << k;
}

// The controller does not depend on the order its BDDs were built in (extraction reads the sets),
// so FORCE changes only the time: random specs in both semantics, and corpus specs.
TEST(VariableOrder, SameControllerAsTheDeclarationOrder) {
  std::mt19937_64 rng(4096);
  for (int round = 0; round < 150; ++round) {
    RandomSpecShape shape;
    shape.inputs = std::uniform_int_distribution<int>(0, 3)(rng);
    shape.outputs = std::uniform_int_distribution<int>(1, 4)(rng);
    Gr1Spec spec = random_spec(rng, shape);
    for (InitSemantics semantics : {InitSemantics::Standard, InitSemantics::Robotics}) {
      SynthesisOptions declared, forced;
      declared.semantics = forced.semantics = semantics;
      forced.force_order = true;
      mnemo::testing::expect_same_result(synthesize(spec, declared), synthesize(spec, forced),
                                         "round " + std::to_string(round));
    }
  }
  fs::path dir = fs::path(MNEMO_SHARED_DIR) / "bench" / "slugsin";
  if (!fs::exists(dir)) GTEST_SKIP() << "shared bench not found at " << dir;
  for (const char* name : {"examples/firefighting.slugsin", "genbuf/genbuf_05.slugsin", "amba/amba_01.slugsin",
                           "generators/factory_assembly_4x3_1_1errors.slugsin"}) {
    Gr1Spec spec = read_slugsin((dir / name).string());
    SynthesisOptions forced;
    forced.force_order = true;
    mnemo::testing::expect_same_controller(*synthesize(spec).controller, *synthesize(spec, forced).controller, name);
  }
}
