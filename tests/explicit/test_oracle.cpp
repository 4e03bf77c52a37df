// The explicit GR(1) oracle: hand-made specifications whose verdicts follow from the definitions,
// and slugs' own small examples against slugs' verdicts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "explicit/explicit.hpp"
#include "io/slugsin.hpp"

namespace fs = std::filesystem;
using namespace mnemo;

namespace {

bool standard(const std::string& text) {
  return explicit_realizable(parse_slugsin(text, "t.slugsin"), InitSemantics::Standard);
}
bool robotics(const std::string& text) {
  return explicit_realizable(parse_slugsin(text, "t.slugsin"), InitSemantics::Robotics);
}

}  // namespace

TEST(Oracle, EmptySpecificationIsRealizable) {
  EXPECT_TRUE(standard("[INPUT]\na\n[OUTPUT]\nb\n"));
  EXPECT_TRUE(robotics("[INPUT]\na\n[OUTPUT]\nb\n"));
}

TEST(Oracle, FalseSafetyIsUnrealizableUnlessTheEnvironmentIsStuck) {
  EXPECT_FALSE(standard("[INPUT]\n[OUTPUT]\nb\n[SYS_TRANS]\n0\n"));
  // No next input the environment may choose: the system wins by default.
  EXPECT_TRUE(standard("[INPUT]\na\n[OUTPUT]\nb\n[ENV_TRANS]\n0\n[SYS_TRANS]\n0\n"));
  // No allowed initial input: vacuously realizable.
  EXPECT_TRUE(standard("[INPUT]\na\n[OUTPUT]\nb\n[ENV_INIT]\n0\n[SYS_TRANS]\n0\n"));
}

TEST(Oracle, TheSystemSeesTheNextInputButCannotPredictIt) {
  EXPECT_TRUE(standard("[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n! ^ b' a'\n"));  // b' <-> a'
  EXPECT_FALSE(standard("[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n! ^ b a'\n"));  // b <-> a'
}

TEST(Oracle, SystemLivenessNeedsAWayToReachIt) {
  EXPECT_TRUE(standard("[INPUT]\n[OUTPUT]\nb\n[SYS_TRANS]\n^ b b'\n[SYS_LIVENESS]\nb\n"));  // toggle
  EXPECT_FALSE(standard("[INPUT]\n[OUTPUT]\nb\n[SYS_TRANS]\n! b'\n[SYS_LIVENESS]\nb\n"));
  // Two goals the system must alternate between.
  EXPECT_TRUE(standard("[INPUT]\n[OUTPUT]\nb\n[SYS_LIVENESS]\nb\n! b\n"));
  EXPECT_FALSE(standard("[INPUT]\n[OUTPUT]\nb\n[SYS_TRANS]\n! ^ b b'\n[SYS_LIVENESS]\nb\n! b\n"));  // b frozen
}

TEST(Oracle, EnvironmentLivenessIsAnAssumption) {
  // b follows a with a delay; b must hold infinitely often, which needs a to.
  const std::string base = "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n! ^ b' a\n[SYS_LIVENESS]\nb\n";
  EXPECT_FALSE(standard(base));
  EXPECT_TRUE(standard(base + "[ENV_LIVENESS]\na\n"));
}

TEST(Oracle, LivenessesHoldOnTransitions) {
  // "b changes" is a property of a step, not of a state.
  EXPECT_TRUE(standard("[INPUT]\n[OUTPUT]\nb\n[SYS_LIVENESS]\n^ b b'\n"));
  EXPECT_FALSE(standard("[INPUT]\n[OUTPUT]\nb\n[SYS_TRANS]\n! ^ b b'\n[SYS_LIVENESS]\n^ b b'\n"));
  // An environment liveness on a step: if a keeps changing, the system can wait for a rising edge.
  const std::string rise = "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n! ^ b' & ! a a'\n[SYS_LIVENESS]\nb'\n";
  EXPECT_FALSE(standard(rise));
  EXPECT_TRUE(standard(rise + "[ENV_LIVENESS]\n^ a a'\n"));
}

TEST(Oracle, SemanticsDifferWhenSomeInitialStateLoses) {
  // From b the system has no move at all; Standard may start in !b, Robotics must win from both.
  const std::string text = "[INPUT]\n[OUTPUT]\nb\n[SYS_TRANS]\n! b\n";
  EXPECT_TRUE(standard(text));
  EXPECT_FALSE(robotics(text));
  // With sys_init fixing !b they agree again.
  EXPECT_TRUE(robotics(text + "[SYS_INIT]\n! b\n"));
  // Standard: the system picks its initial outputs after seeing the input.
  const std::string pick = "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n! ^ a b\n";  // a <-> b, now
  EXPECT_TRUE(standard(pick));
  EXPECT_FALSE(robotics(pick));
}

TEST(Oracle, RejectsWhatSlugsRejects) {
  Gr1Spec s = parse_slugsin("[INPUT]\na\n[OUTPUT]\nb\n", "t");
  s[Part::EnvTrans].push_back({f_atom(1, true), SourceLocation{"t", 9, 1, 2, "b'"}, -1});
  EXPECT_THROW(explicit_realizable(s, InitSemantics::Standard), InputError);
}

TEST(Oracle, AgreesWithSlugsOnItsSmallExamples) {
  const fs::path shared(MNEMO_SHARED_DIR);
  const fs::path tsv = shared / "bench" / "slugs-reference.tsv";
  if (!fs::exists(tsv)) GTEST_SKIP() << "slugs reference verdicts not found at " << tsv;
  std::ifstream in(tsv);
  std::string line;
  std::getline(in, line);  // header
#ifdef __SANITIZE_ADDRESS__
  const int kMaxVariables = 8;  // ASan+UBSan make the 10-variable water reservoir take a minute
#else
  const int kMaxVariables = 10;
#endif
  int checked = 0;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string spec, verdict;
    fields >> spec >> verdict;
    if (verdict != "realizable" && verdict != "unrealizable") continue;
    Gr1Spec s = read_slugsin((shared / "bench" / "slugsin" / spec).string());
    if (s.num_vars() > kMaxVariables) continue;
    EXPECT_EQ(explicit_realizable(s, InitSemantics::Standard), verdict == "realizable") << spec;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}
