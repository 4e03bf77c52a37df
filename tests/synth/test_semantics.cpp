// Standard and robotics initial-state semantics, where they differ; and extraction is deterministic.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <random>

#include "explicit/explicit.hpp"
#include "io/slugsin.hpp"
#include "synth/synthesis.hpp"
#include "same_controller.hpp"

namespace fs = std::filesystem;
using namespace mnemo;

namespace {

bool realizable(const std::string& text, InitSemantics semantics) {
  SynthesisOptions o;
  o.semantics = semantics;
  o.extract_controller = false;
  return synthesize(parse_slugsin(text, "t.slugsin"), o).realizable;
}

// sys_trans reads bit0 unprimed: the system must start with bit0 and keep it. Standard semantics
// lets it pick bit0 initially; robotics semantics demands the start with !bit0 be winning too.
const char* kPickStart = "[INPUT]\nperson\n[OUTPUT]\nbit0\n[SYS_TRANS]\nbit0\n[ENV_LIVENESS]\nperson\n! person\n";

}  // namespace

TEST(Semantics, StandardLetsTheSystemPickItsStart) {
  EXPECT_TRUE(realizable(kPickStart, InitSemantics::Standard));
  EXPECT_FALSE(realizable(kPickStart, InitSemantics::Robotics));
}

TEST(Semantics, SysInitRestrictsRoboticsStarts) {
  std::string text = std::string(kPickStart) + "[SYS_INIT]\nbit0\n";
  EXPECT_TRUE(realizable(text, InitSemantics::Standard));
  EXPECT_TRUE(realizable(text, InitSemantics::Robotics));
}

TEST(Semantics, StandardNeedsAWinningStartForEveryInput) {
  // The output must equal the input from the start on; sys_init fixes it to 0, so input 1 loses.
  const char* text = "[INPUT]\na\n[OUTPUT]\nb\n[SYS_INIT]\n! b\n[SYS_TRANS]\n! ^ a b\n";
  EXPECT_FALSE(realizable(text, InitSemantics::Standard));
  EXPECT_FALSE(realizable(text, InitSemantics::Robotics));
  std::string fixed = std::string(text) + "[ENV_INIT]\n! a\n";
  EXPECT_TRUE(realizable(fixed, InitSemantics::Standard));
  EXPECT_TRUE(realizable(fixed, InitSemantics::Robotics));
}

TEST(Semantics, LivenessAgainstAnUnfairEnvironment) {
  // The system must see `a` infinitely often but cannot influence it: unrealizable unless the
  // environment promises it.
  const char* text = "[INPUT]\na\n[OUTPUT]\nb\n[SYS_LIVENESS]\n& a b\n";
  EXPECT_FALSE(realizable(text, InitSemantics::Standard));
  std::string fair = std::string(text) + "[ENV_LIVENESS]\na\n";
  EXPECT_TRUE(realizable(fair, InitSemantics::Standard));
}

TEST(Semantics, CorpusExampleDiffers) {
  fs::path file = fs::path(MNEMO_SHARED_DIR) / "bench" / "slugsin" / "examples" / "semantics_diference.slugsin";
  if (!fs::exists(file)) GTEST_SKIP() << "shared bench not found: " << file;
  Gr1Spec spec = read_slugsin(file.string());
  SynthesisOptions o;
  o.extract_controller = false;
  EXPECT_TRUE(synthesize(spec, o).realizable);
  o.semantics = InitSemantics::Robotics;
  EXPECT_FALSE(synthesize(spec, o).realizable);
}

TEST(Semantics, RoboticsControllerStartsEverywhereAllowed) {
  std::string text = std::string(kPickStart) + "[SYS_INIT]\nbit0\n";
  Gr1Spec spec = parse_slugsin(text, "t.slugsin");
  SynthesisOptions o;
  o.semantics = InitSemantics::Robotics;
  SynthesisResult r = synthesize(spec, o);
  ASSERT_TRUE(r.controller);
  // env_init is empty: both values of `person` with bit0 start the controller.
  EXPECT_EQ(r.controller->initial.size(), 2u);
  VerifyResult v = verify_controller(spec, *r.controller, InitSemantics::Robotics);
  EXPECT_TRUE(v.ok) << v.violation;
}

TEST(Extraction, SameInputGivesTheSameController) {
  fs::path dir = fs::path(MNEMO_SHARED_DIR) / "bench" / "slugsin";
  if (!fs::exists(dir)) GTEST_SKIP() << "shared bench not found at " << dir;
  for (const char* name : {"examples/firefighting.slugsin", "examples/multi_robot_scenario.slugsin",
                           "genbuf/genbuf_05.slugsin", "amba/amba_01.slugsin"}) {
    Gr1Spec spec = read_slugsin((dir / name).string());
    mnemo::testing::expect_same_controller(*synthesize(spec).controller, *synthesize(spec).controller, name);
  }
}

// A partitioned relation gives its monolithic BDD up; extraction then reads the clusters restricted
// to each state, which must be the same relation: the same controller as without partitioning.
TEST(Extraction, PartitionedRelationsGiveTheSameController) {
  fs::path dir = fs::path(MNEMO_SHARED_DIR) / "bench" / "slugsin";
  if (!fs::exists(dir)) GTEST_SKIP() << "shared bench not found at " << dir;
  for (const char* name : {"examples/firefighting.slugsin", "genbuf/genbuf_05.slugsin", "amba/amba_01.slugsin",
                           "generators/factory_assembly_4x3_1_1errors.slugsin"}) {
    Gr1Spec spec = read_slugsin((dir / name).string());
    SynthesisOptions whole, split;
    whole.cluster_nodes = 0;
    split.cluster_nodes = 1;  // every conjunct its own cluster
    mnemo::testing::expect_same_controller(*synthesize(spec, whole).controller, *synthesize(spec, split).controller,
                                           name);
  }
}

// Past 64 propositions extraction keys states by bytes instead of one machine word. Outputs the
// specification never mentions are 0 in every state (the least choice), so the controller with 70
// of them must be the one without, column for column, state for state.
TEST(Extraction, ManyPropositionsGiveTheSameController) {
  fs::path file = fs::path(MNEMO_SHARED_DIR) / "bench" / "slugsin" / "examples" / "firefighting.slugsin";
  if (!fs::exists(file)) GTEST_SKIP() << "shared bench not found: " << file;
  std::ifstream in(file);
  std::string text, line;
  while (std::getline(in, line)) {
    text += line + "\n";
    if (line == "[OUTPUT]")
      for (int k = 0; k < 70; ++k) text += "unused" + std::to_string(k) + "\n";
  }
  Gr1Spec narrow = read_slugsin(file.string());
  Gr1Spec wide = parse_slugsin(text, "wide.slugsin");
  ASSERT_GT(wide.num_vars(), 64);
  Controller a = *synthesize(narrow).controller;
  Controller b = *synthesize(wide).controller;
  ASSERT_EQ(a.states.size(), b.states.size());
  EXPECT_EQ(a.initial, b.initial);
  for (std::size_t s = 0; s < a.states.size(); ++s) {
    std::vector<bool> expected;
    for (const std::string& name : b.variables) {
      std::optional<int> k = a.column(name);
      expected.push_back(k && a.states[s].valuation[static_cast<std::size_t>(*k)]);
    }
    EXPECT_EQ(b.states[s].valuation, expected) << "state " << s;
    EXPECT_EQ(a.states[s].successors, b.states[s].successors) << "state " << s;
  }
  VerifyResult v = verify_controller(wide, b, InitSemantics::Standard);
  EXPECT_TRUE(v.ok) << v.violation;
}

// The size bound counts states and transitions together: a bound of exactly the controller's size
// builds it, one less stops with ControllerTooLarge, on random realizable specifications.
TEST(Extraction, SizeBoundIsExact) {
  std::mt19937_64 rng(11);
  int checked = 0;
  for (int round = 0; round < 300 && checked < 40; ++round) {
    RandomSpecShape shape;
    shape.inputs = std::uniform_int_distribution<int>(1, 3)(rng);
    shape.outputs = std::uniform_int_distribution<int>(1, 4)(rng);
    Gr1Spec spec = random_spec(rng, shape);
    SynthesisResult full = synthesize(spec);
    if (!full.realizable) continue;
    ASSERT_TRUE(full.controller);
    std::size_t size = full.controller->states.size();
    for (const ControllerState& s : full.controller->states) size += s.successors.size();
    if (size == 0) continue;  // no initial state (ENV_INIT false): nothing to bound
    SynthesisOptions bounded;
    bounded.max_controller_size = size;
    const SynthesisResult at_bound = synthesize(spec, bounded);
    ASSERT_TRUE(at_bound.controller);
    EXPECT_EQ(at_bound.controller->states.size(), full.controller->states.size());
    bounded.max_controller_size = size - 1;
    try {
      synthesize(spec, bounded);
      ADD_FAILURE() << "round " << round << ": no ControllerTooLarge at " << size - 1;
    } catch (const ControllerTooLarge& e) {
      EXPECT_EQ(e.bound, size - 1);
      EXPECT_GT(e.states + e.transitions, size - 1);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 40);
}
