// The controller verifier: correct hand-made controllers pass, and each way of breaking one is
// caught and named.
#include <gtest/gtest.h>

#include <sstream>

#include "explicit/explicit.hpp"
#include "io/slugsin.hpp"

using namespace mnemo;

namespace {

// A controller over the spec's variables; each state given as its valuation's bits (variable k is
// bit k) and its successors. Every state is initial unless `initial` says otherwise.
Controller make(const Gr1Spec& spec, const std::vector<std::pair<unsigned, std::vector<int>>>& states,
                std::vector<int> initial = {}) {
  Controller c;
  c.variables = spec.names();
  c.num_inputs = spec.inputs().size();
  for (const auto& [bits, successors] : states) {
    ControllerState s;
    for (int k = 0; k < spec.num_vars(); ++k) s.valuation.push_back(((bits >> k) & 1) != 0);
    s.successors = successors;
    c.states.push_back(s);
  }
  if (initial.empty())
    for (std::size_t s = 0; s < c.states.size(); ++s) initial.push_back(static_cast<int>(s));
  c.initial = initial;
  return c;
}

// Input a, output b: b' copies a', b holds infinitely often, assuming a does.
const char* kCopy = "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n! ^ b' a'\n[ENV_LIVENESS]\na\n[SYS_LIVENESS]\nb\n";

}  // namespace

TEST(Verifier, AcceptsACorrectController) {
  Gr1Spec spec = parse_slugsin(kCopy, "copy.slugsin");
  // state 0: !a !b, state 1: a b; either may follow either.
  Controller c = make(spec, {{0b00, {0, 1}}, {0b11, {0, 1}}});
  VerifyResult r = verify_controller(spec, c, InitSemantics::Standard);
  EXPECT_TRUE(r.ok) << r.violation;
  // Robotics semantics: every valuation is an initial state (here all four, read from an .aut file
  // that does not say which states are initial).
  Controller all = make(spec, {{0b00, {0, 3}}, {0b01, {0, 3}}, {0b10, {0, 3}}, {0b11, {0, 3}}});
  all.initial.clear();
  r = verify_controller(spec, all, InitSemantics::Robotics);
  EXPECT_TRUE(r.ok) << r.violation;
}

TEST(Verifier, NamesAMissingSuccessor) {
  Gr1Spec spec = parse_slugsin(kCopy, "copy.slugsin");
  Controller c = make(spec, {{0b00, {0}}, {0b11, {0, 1}}});
  VerifyResult r = verify_controller(spec, c, InitSemantics::Standard);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.violation.find("state 0 (!a !b) has no successor for the next input a"), std::string::npos)
      << r.violation;
}

TEST(Verifier, NamesABrokenSafetyRequirementAndItsLine) {
  Gr1Spec spec = parse_slugsin(kCopy, "copy.slugsin");
  Controller c = make(spec, {{0b00, {0, 1}}, {0b01, {0, 1}}});  // state 1: a !b
  VerifyResult r = verify_controller(spec, c, InitSemantics::Standard);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.violation.find("to state 1 (a !b)"), std::string::npos) << r.violation;
  EXPECT_NE(r.violation.find("SYS_TRANS requirement at copy.slugsin:6"), std::string::npos) << r.violation;
}

TEST(Verifier, EdgesTheEnvironmentCannotTakeDoNotCount) {
  // The environment keeps a false; the edge into a state breaking b' <-> a' needs a' and is moot.
  Gr1Spec spec = parse_slugsin("[INPUT]\na\n[OUTPUT]\nb\n[ENV_INIT]\n! a\n[ENV_TRANS]\n! a'\n[SYS_TRANS]\n! ^ b' a'\n", "t");
  Controller c = make(spec, {{0b00, {0, 1}}, {0b01, {1}}}, {0});
  VerifyResult r = verify_controller(spec, c, InitSemantics::Standard);
  EXPECT_TRUE(r.ok) << r.violation;
}

TEST(Verifier, NamesAMissingInitialState) {
  Gr1Spec spec = parse_slugsin(kCopy, "copy.slugsin");
  Controller c = make(spec, {{0b00, {0, 1}}, {0b11, {0, 1}}}, {0});
  VerifyResult r = verify_controller(spec, c, InitSemantics::Standard);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.violation.find("no initial state has the input a "), std::string::npos) << r.violation;
  // Robotics semantics wants every valuation: !a b and a !b are missing even with both states.
  c = make(spec, {{0b00, {0, 1}}, {0b11, {0, 1}}});
  r = verify_controller(spec, c, InitSemantics::Robotics);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.violation.find("is no initial state"), std::string::npos) << r.violation;
}

TEST(Verifier, ClaimedInitialStatesMustSatisfyTheInitialConditions) {
  Gr1Spec spec = parse_slugsin(std::string(kCopy) + "[SYS_INIT]\n! b\n", "copy.slugsin");
  Controller c = make(spec, {{0b00, {0, 1}}, {0b11, {0, 1}}});
  VerifyResult r = verify_controller(spec, c, InitSemantics::Standard);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.violation.find("initial state 1 (a b) violates the SYS_INIT requirement at copy.slugsin:12"),
            std::string::npos)
      << r.violation;
}

TEST(Verifier, NamesACycleThatStarvesALiveness) {
  // No safety: b must come infinitely often as long as a does. A controller that never sets b.
  Gr1Spec spec = parse_slugsin("[INPUT]\na\n[OUTPUT]\nb\n[ENV_LIVENESS]\na\n[SYS_LIVENESS]\nb\n", "live.slugsin");
  Controller bad = make(spec, {{0b00, {0, 1}}, {0b01, {0, 1}}});
  VerifyResult r = verify_controller(spec, bad, InitSemantics::Standard);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.violation.find("the cycle 1 -> 0 -> 1"), std::string::npos) << r.violation;
  EXPECT_NE(r.violation.find("SYS_LIVENESS requirement at live.slugsin:8"), std::string::npos) << r.violation;
  // A cycle on which the environment's liveness fails is no counterexample: while a stays false,
  // never answering is fine.
  Controller lazy = make(spec, {{0b00, {0, 1}}, {0b11, {0, 1}}});
  r = verify_controller(spec, lazy, InitSemantics::Standard);
  EXPECT_TRUE(r.ok) << r.violation;
}

TEST(Verifier, LivenessesAreCheckedOnEdges) {
  // "b changes" must happen infinitely often: a controller whose states all loop on themselves fails,
  // one that alternates passes, though both visit b and !b states.
  Gr1Spec spec = parse_slugsin("[INPUT]\n[OUTPUT]\nb\n[SYS_LIVENESS]\n^ b b'\n", "t");
  EXPECT_FALSE(verify_controller(spec, make(spec, {{0, {0}}, {1, {1}}}), InitSemantics::Robotics).ok);
  EXPECT_TRUE(verify_controller(spec, make(spec, {{0, {1}}, {1, {0}}}), InitSemantics::Robotics).ok);
}

TEST(Verifier, OnlyStatesTheEnvironmentCanReachCount) {
  // State 2 breaks safety and has no successors, but nothing reaches it.
  Gr1Spec spec = parse_slugsin(kCopy, "copy.slugsin");
  Controller c = make(spec, {{0b00, {0, 1}}, {0b11, {0, 1}}, {0b01, {}}}, {0, 1});
  VerifyResult r = verify_controller(spec, c, InitSemantics::Standard);
  EXPECT_TRUE(r.ok) << r.violation;
}

TEST(Verifier, MatchesColumnsByName) {
  Gr1Spec spec = parse_slugsin(kCopy, "copy.slugsin");
  Controller c = make(spec, {{0b00, {0, 1}}, {0b11, {0, 1}}});
  // Reorder the columns and add one the specification does not know.
  for (ControllerState& s : c.states) s.valuation = {s.valuation[1], true, s.valuation[0]};
  c.variables = {"b", "extra", "a"};
  VerifyResult r = verify_controller(spec, c, InitSemantics::Standard);
  EXPECT_TRUE(r.ok) << r.violation;
  c.variables = {"bb", "extra", "a"};
  try {
    verify_controller(spec, c, InitSemantics::Standard);
    ADD_FAILURE() << "no error for a missing column";
  } catch (const InputError& e) {
    EXPECT_NE(e.diagnostic().message.find("no column for the specification's output 'b'"), std::string::npos);
    ASSERT_FALSE(e.diagnostic().notes.empty());
    EXPECT_EQ(e.diagnostic().notes[0], "did you mean 'bb'?");
  }
}

TEST(Verifier, ManyInputsVerifyWithoutEnumeratingThem) {
  // 40 inputs, one output that must copy x0'. A controller with two states covers every input
  // only if the environment is restricted; with ENV_TRANS fixing x1..x39 it is.
  std::ostringstream text;
  text << "[INPUT]\n";
  for (int i = 0; i < 40; ++i) text << "x" << i << "\n";
  text << "[OUTPUT]\ny\n[ENV_INIT]\n";
  for (int i = 1; i < 40; ++i) text << "! x" << i << "\n";
  text << "[ENV_TRANS]\n";
  for (int i = 1; i < 40; ++i) text << "! x" << i << "'\n";
  text << "[SYS_TRANS]\n! ^ y' x0'\n";
  Gr1Spec spec = parse_slugsin(text.str(), "wide.slugsin");
  const unsigned long long y = 1ULL << 40;
  Controller c;
  c.variables = spec.names();
  c.num_inputs = 40;
  for (unsigned long long bits : {0ULL, 1ULL | y}) {
    ControllerState s;
    for (int k = 0; k < 41; ++k) s.valuation.push_back(((bits >> k) & 1) != 0);
    s.successors = {0, 1};
    c.states.push_back(s);
  }
  c.initial = {0, 1};
  VerifyResult r = verify_controller(spec, c, InitSemantics::Standard);
  EXPECT_TRUE(r.ok) << r.violation;
  // Without the restriction on x39 the environment has inputs the controller lacks.
  spec[Part::EnvTrans].pop_back();
  r = verify_controller(spec, c, InitSemantics::Standard);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.violation.find("has no successor for the next input"), std::string::npos) << r.violation;
  EXPECT_NE(r.violation.find(" x39"), std::string::npos) << r.violation;
}

TEST(Verifier, StatesWithManySuccessors) {
  // Five inputs, y' = x0' ^ x4': 32 states, each followed by all 32.
  Gr1Spec spec = parse_slugsin(
      "[INPUT]\nx0\nx1\nx2\nx3\nx4\n[OUTPUT]\ny\n[SYS_TRANS]\n! ^ y' ^ x0' x4'\n", "t");
  std::vector<std::pair<unsigned, std::vector<int>>> states;
  std::vector<int> all;
  for (int x = 0; x < 32; ++x) all.push_back(x);
  for (unsigned x = 0; x < 32; ++x) states.push_back({x | ((((x >> 0) ^ (x >> 4)) & 1u) << 5), all});
  VerifyResult r = verify_controller(spec, make(spec, states), InitSemantics::Standard);
  EXPECT_TRUE(r.ok) << r.violation;
  states[17].first ^= 1u << 5;
  r = verify_controller(spec, make(spec, states), InitSemantics::Standard);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.violation.find("to state 17 "), std::string::npos) << r.violation;
}
