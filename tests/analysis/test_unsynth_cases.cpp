// Each case of LTLMoP's unsynth_simple.spec (cut into one task per case when the test runs) gets
// its class and, as its core, exactly the sentences that make the case.
//
// The cores are 1-minimal, which is sometimes fewer sentences than a case lists: an LTLMoP task is
// judged in the robotics semantics (every initial state must be won) and a case without a "Robot
// starts in" sentence starts everywhere, so e.g. "Always porch" is already lost from the deck,
// which is not next to the porch, with or without "Robot starts in deck"; and "Env starts with
// false" never matters where the robot's own sentences contradict each other. The case "Multi-step
// unrealizability" has no initial condition at all, so the robot may start in the porch with drop
// on, where "stay there" and "always not porch" leave it no first step: its class is the single-
// step one. Independently of the core search, the engine confirms each core: unrealizable, and
// realizable without any one of its sentences.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <map>
#include <set>

#include "analysis/explain.hpp"
#include "synth/synthesis.hpp"
#include "support/temp_folder.hpp"
#include "unsynth_cases.hpp"

namespace mnemo::analysis {
namespace {

struct Expected {
  const char* cause;
  std::set<std::string> core;
};

const std::map<std::string, Expected>& expectations() {
  static const std::map<std::string, Expected> e = {
      {"System safety unsatisfiable -- single step", {"sys-safety-unsat", {"Always porch"}}},
      {"Environment safety unsatisfiable -- single step", {"env-safety-unsat", {"Always person and not person"}}},
      {"Multi-step unsatisfiability",
       {"sys-safety-unsat-later", {"If you activated drop then do not drop", "If you activated drop then do drop"}}},
      {"System liveness and safety unsatisfiable", {"sys-liveness-unsat", {"Always not porch", "Infinitely often porch"}}},
      {"Environment liveness and safety unsatisfiable",
       {"env-liveness-unsat", {"Always not person", "Infinitely often person"}}},
      {"System safety unrealizable -- single step", {"sys-safety-unreal", {"If you are sensing person then do porch"}}},
      {"Environment safety unrealizable -- single step",
       {"env-safety-unreal", {"Always not person", "If you were in porch then do  person"}}},
      {"Multi-step unrealizability",
       {"sys-safety-unsat",
        {"If you are activating drop or you activated drop then stay there",
         "If you did not activate pick_up then always not porch"}}},
      {"System liveness unrealizable",
       {"sys-liveness-unreal", {"Visit porch", "If you are sensing fire then do not porch"}}},
      {"Environment liveness unrealizable",
       {"env-liveness-unreal", {"Visit not person", "If you were in deck then do person"}}},
  };
  return e;
}

class UnsynthCases : public ::testing::Test {
 protected:
  void SetUp() override {
    original_ = std::string(MNEMO_SHARED_DIR) + "/corpus/ltlmop/unsynth/unsynth_simple.spec";
    if (!std::filesystem::exists(original_)) GTEST_SKIP() << "no shared corpus at " << MNEMO_SHARED_DIR;
  }
  std::string original_;
  test_support::TempDir temp_{"mnemo-unsynth"};
  const std::filesystem::path& folder_ = temp_.dir();
};

bool engine_realizable(const Problem& p, const std::vector<bool>& keep) {
  SynthesisOptions o;
  o.semantics = p.semantics;
  o.extract_controller = false;
  return synthesize(restrict_to(p, keep), o).realizable;
}

TEST_F(UnsynthCases, EachCaseHasItsClassAndItsSentencesAsCore) {
  auto cases = testing::cut_unsynth_cases(original_, folder_);
  ASSERT_EQ(cases.size(), expectations().size());
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    auto expected = expectations().find(c.name);
    ASSERT_NE(expected, expectations().end());
    Problem p = load_problem(c.path);
    Explanation e = explain(p);
    EXPECT_EQ(cause_id(e.classification.cause), std::string(expected->second.cause)) << explanation_text(p, e);
    ASSERT_TRUE(e.core);
    std::set<std::string> core;
    for (int s : e.core->sentences) core.insert(p.sentences[static_cast<std::size_t>(s)].text);
    EXPECT_EQ(core, expected->second.core) << explanation_text(p, e);
    // The sentences are reported where they are in the file.
    for (int s : e.core->sentences) {
      EXPECT_EQ(p.sentences[static_cast<std::size_t>(s)].where.file, c.path);
      EXPECT_GT(p.sentences[static_cast<std::size_t>(s)].where.line, 0);
    }
    if (is_environment_side(e.classification.cause)) {
      EXPECT_TRUE(e.classification.realizable);
      EXPECT_FALSE(e.counterstrategy);
      continue;
    }
    // The engine agrees: the core is unrealizable, and without any one sentence it is not.
    std::vector<bool> keep(p.sentences.size(), false);
    for (int s : e.core->sentences) keep[static_cast<std::size_t>(s)] = true;
    EXPECT_FALSE(engine_realizable(p, keep));
    for (int s : e.core->sentences) {
      keep[static_cast<std::size_t>(s)] = false;
      EXPECT_TRUE(engine_realizable(p, keep)) << "still unrealizable without " << p.sentences[static_cast<std::size_t>(s)].text;
      keep[static_cast<std::size_t>(s)] = true;
    }
    ASSERT_TRUE(e.counterstrategy);
    EXPECT_FALSE(e.counterstrategy->automaton.states.empty());
    EXPECT_FALSE(e.play.empty());
  }
}

TEST_F(UnsynthCases, PlaysAreToldInRegions) {
  for (const auto& c : testing::cut_unsynth_cases(original_, folder_)) {
    if (c.name != "System liveness unrealizable") continue;
    Problem p = load_problem(c.path);
    Explanation e = explain(p);
    std::string story;
    for (const auto& line : e.play) story += line + "\n";
    EXPECT_NE(story.find("the robot starts in deck"), std::string::npos) << story;
    EXPECT_NE(story.find("the environment senses fire"), std::string::npos) << story;
    EXPECT_NE(story.find("never achieves 'Visit porch'"), std::string::npos) << story;
    EXPECT_EQ(story.find("bit0"), std::string::npos) << story;
  }
}

}  // namespace
}  // namespace mnemo::analysis
