// Grammar 1 (LTLMoP's structured English, `parser: structured`): each sentence form gives LTLMoP's
// formula, compared on meaning; and a random differential test of and/or/not/parentheses against a
// direct evaluation of the expression tree.
#include <random>

#include "helpers.hpp"

namespace mnemo::english {
namespace {

using testing::equivalent;
using testing::list_of;
using testing::part_of;
using testing::translate_text;

// small_vocabulary(): sensors s t, actions a b, custom c, regions r q, the stay atom.
Formula at(int var, bool primed = false) { return f_atom(var, primed); }
const int S = 0, T = 1, A = 2, B = 3, C = 4, R = 5, Q = 6, STAY = 7;
Formula X(int var) { return at(var, true); }

// The sentence puts exactly `want` (one formula) in `part` and nothing elsewhere.
void expect_one(const std::string& sentence, Part part, const Formula& want) {
  SCOPED_TRACE(sentence);
  Translation tr = translate_text(sentence, Grammar::Structured);
  int n = static_cast<int>(tr.vocabulary.propositions().size());
  for (Part p : kAllParts) {
    auto got = list_of(tr, p);
    if (p == part) {
      ASSERT_EQ(got.size(), 1u) << section_name(p);
      EXPECT_TRUE(equivalent(got[0], want, n)) << to_infix(got[0], tr.vocabulary.names());
    } else {
      EXPECT_TRUE(got.empty()) << section_name(p) << ": " << to_infix(f_and(got), tr.vocabulary.names());
    }
  }
}

TEST(BaseGrammar, Goals) {
  expect_one("visit r", Part::SysLiveness, at(R));
  expect_one("Go to r.", Part::SysLiveness, at(R));
  expect_one("infinitely often do a", Part::SysLiveness, at(A));
  expect_one("infinitely often s", Part::EnvLiveness, at(S));
  expect_one("infinitely often sense not s", Part::EnvLiveness, f_not(at(S)));
  expect_one("repeatedly visit q", Part::SysLiveness, at(Q));
}

TEST(BaseGrammar, SafetiesPrimeEveryProposition) {
  expect_one("always a", Part::SysTrans, X(A));
  expect_one("do a", Part::SysTrans, X(A));
  expect_one("do not a", Part::SysTrans, f_not(X(A)));
  expect_one("always not r", Part::SysTrans, f_not(X(R)));
  expect_one("always do a", Part::SysTrans, X(A));
  expect_one("never a and b", Part::SysTrans, f_not(f_and(X(A), X(B))));
  expect_one("don't b", Part::SysTrans, f_not(X(B)));
  expect_one("always s or t", Part::EnvTrans, f_or(X(S), X(T)));  // sensors only: an assumption
}

TEST(BaseGrammar, ConditionalsReadPresentNextAndPastNow) {
  expect_one("if you are sensing s then do a", Part::SysTrans, f_implies(X(S), X(A)));
  expect_one("if you sensed s then do a", Part::SysTrans, f_implies(at(S), X(A)));
  expect_one("if you were sensing s then do a", Part::SysTrans, f_implies(at(S), X(A)));
  expect_one("if you did not sense s then do a", Part::SysTrans, f_implies(f_not(at(S)), X(A)));
  expect_one("if you are activating a then do b", Part::SysTrans, f_implies(X(A), X(B)));
  expect_one("if you activated a then do b", Part::SysTrans, f_implies(at(A), X(B)));
  expect_one("if you were activating a then do b", Part::SysTrans, f_implies(at(A), X(B)));
  expect_one("if you did not activate a then always not r", Part::SysTrans, f_implies(f_not(at(A)), f_not(X(R))));
  expect_one("if you are in r then do a", Part::SysTrans, f_implies(X(R), X(A)));
  expect_one("if you were in r then do a", Part::SysTrans, f_implies(at(R), X(A)));
  expect_one("if you are not in r then do not a", Part::SysTrans, f_implies(f_not(X(R)), f_not(X(A))));
  expect_one("if c then do a", Part::SysTrans, f_implies(at(C), X(A)));  // a bare proposition: now
  expect_one("do a unless you are sensing s", Part::SysTrans, f_or(X(A), X(S)));
  expect_one("do a if and only if you are sensing s and you were in r", Part::SysTrans,
             f_iff(f_and(X(S), at(R)), X(A)));
}

TEST(BaseGrammar, ATensePhraseCoversTheWordsUpToTheNext) {
  // LTLMoP: "you are not activating a and b" negates the whole body.
  expect_one("if you are not activating a and b then do c", Part::SysTrans, f_implies(f_not(f_and(X(A), X(B))), X(C)));
  expect_one("if you are sensing s or t and you were activating a then do b", Part::SysTrans,
             f_implies(f_and(f_or(X(S), X(T)), at(A)), X(B)));
  expect_one("if (you are sensing s or you were activating a) and you are not sensing t then do b", Part::SysTrans,
             f_implies(f_and(f_or(X(S), at(A)), f_not(X(T))), X(B)));
}

TEST(BaseGrammar, NothingIsPrimedInsideALiveness) {
  expect_one("if you are sensing s then visit r", Part::SysLiveness, f_implies(at(S), at(R)));
  expect_one("if you are activating a and you were in q then infinitely often do b", Part::SysLiveness,
             f_implies(f_and(at(A), at(Q)), at(B)));
}

TEST(BaseGrammar, EnvironmentAssumptionsReadTheRobotNow) {
  // The environment cannot see the robot's next move: LTLMoP leaves robot propositions unprimed.
  expect_one("if you were in r then do not s", Part::EnvTrans, f_implies(at(R), f_not(X(S))));
  expect_one("if you are in r then do s", Part::EnvTrans, f_implies(at(R), X(S)));
}

TEST(BaseGrammar, StartAndEndOf) {
  expect_one("if start of s then do a", Part::SysTrans, f_implies(f_and(f_not(at(S)), X(S)), X(A)));
  expect_one("if you were activating start of c then stay there", Part::SysTrans,
             f_implies(f_and(f_not(at(C)), X(C)), at(STAY)));
  expect_one("if end of a then do b", Part::SysTrans, f_implies(f_and(at(A), f_not(X(A))), X(B)));
}

TEST(BaseGrammar, StayThere) {
  expect_one("stay there", Part::SysTrans, at(STAY));
  expect_one("if you are sensing s then stay there", Part::SysTrans, f_implies(X(S), at(STAY)));
  Translation tr = translate_text("go to r and stay there", Grammar::Structured);
  int n = static_cast<int>(tr.vocabulary.propositions().size());
  EXPECT_TRUE(equivalent(part_of(tr, Part::SysLiveness), at(R), n));
  EXPECT_TRUE(equivalent(part_of(tr, Part::SysTrans), f_implies(at(R), at(STAY)), n));
}

TEST(BaseGrammar, GroupsAndQuantifiers) {
  Translation tr = translate_text("group g is r, q\nvisit all g\nif you are in any g then do a", Grammar::Structured);
  int n = static_cast<int>(tr.vocabulary.propositions().size());
  auto goals = list_of(tr, Part::SysLiveness);
  ASSERT_EQ(goals.size(), 2u);  // one goal each
  EXPECT_TRUE(equivalent(goals[0], at(R), n));
  EXPECT_TRUE(equivalent(goals[1], at(Q), n));
  EXPECT_TRUE(equivalent(part_of(tr, Part::SysTrans), f_implies(f_or(X(R), X(Q)), X(A)), n));
  tr = translate_text("group Corners is r, q\nrobot starts in any Corner", Grammar::Structured);
  EXPECT_TRUE(equivalent(part_of(tr, Part::SysInit), f_or(at(R), at(Q)), n));  // LTLMoP's singular
}

TEST(BaseGrammar, InitialConditions) {
  expect_one("env starts with false", Part::EnvInit, f_and(f_not(at(S)), f_not(at(T))));
  expect_one("Environment starts with true", Part::EnvInit, f_and(at(S), at(T)));
  expect_one("env starts with s and not t", Part::EnvInit, f_and(at(S), f_not(at(T))));
  expect_one("robot starts with a and not c", Part::SysInit, f_and(at(A), f_not(at(C))));
  Translation tr = translate_text("Robot starts in r with false", Grammar::Structured);
  int n = static_cast<int>(tr.vocabulary.propositions().size());
  EXPECT_TRUE(equivalent(part_of(tr, Part::SysInit), f_and({at(R), f_not(at(A)), f_not(at(B)), f_not(at(C))}), n));
}

TEST(BaseGrammar, ExplicitMemoryMacros) {
  // LTLMoP's parseEvent: sensors in the events are read next, robot propositions now.
  expect_one("a is set on s and reset on t", Part::SysTrans, f_iff(X(A), f_and(f_or(X(S), at(A)), f_not(X(T)))));
  expect_one("c is set on r and b and reset on false", Part::SysTrans, f_iff(X(C), f_or(f_and(at(R), at(B)), at(C))));
  expect_one("c is toggled on s", Part::SysTrans, f_iff(X(C), f_xor(at(C), X(S))));
}

TEST(BaseGrammar, SentencesEndAtPeriodsOrLineEnds) {
  Translation tr = translate_text("visit r. visit q\n# a comment\n\ndo a. # and another", Grammar::Structured);
  EXPECT_EQ(tr.sentences.size(), 3u);
}

// ---- random differential: and/or/not/parentheses as a reader expects them ----

struct Tree {
  int op = 0;  // 0 atom, 1 not, 2 and, 3 or
  int var = 0;
  std::unique_ptr<Tree> l, r;
};

std::unique_ptr<Tree> random_tree(std::mt19937& rng, int depth) {
  auto t = std::make_unique<Tree>();
  t->op = depth == 0 ? 0 : static_cast<int>(rng() % 4);
  if (t->op == 0) t->var = static_cast<int>(rng() % 3);
  if (t->op >= 1) t->l = random_tree(rng, depth - 1);
  if (t->op >= 2) t->r = random_tree(rng, depth - 1);
  return t;
}

// English with the parentheses precedence needs (not > and > or), plus random extra ones.
std::string english(const Tree& t, std::mt19937& rng, int parent) {
  static const char* names[] = {"a", "b", "c"};
  std::string out;
  if (t.op == 0) out = names[t.var];
  else if (t.op == 1) out = "not " + english(*t.l, rng, 1);
  else out = english(*t.l, rng, t.op) + (t.op == 2 ? " and " : " or ") + english(*t.r, rng, t.op == 2 ? 2 : 3);
  bool needed = (parent == 1 && t.op >= 2) || (parent == 2 && t.op == 3);
  if (needed || (t.op != 0 && rng() % 4 == 0)) out = "(" + out + ")";
  return out;
}

bool value(const Tree& t, int bits) {
  switch (t.op) {
    case 0: return (bits >> t.var) & 1;
    case 1: return !value(*t.l, bits);
    case 2: return value(*t.l, bits) && value(*t.r, bits);
    default: return value(*t.l, bits) || value(*t.r, bits);
  }
}

TEST(BaseGrammar, RandomConnectivesMeanWhatAReaderExpects) {
  std::mt19937 rng(20121007);
  for (int k = 0; k < 400; ++k) {
    auto tree = random_tree(rng, 1 + static_cast<int>(rng() % 4));
    std::string text = "always " + english(*tree, rng, 0);
    SCOPED_TRACE(text);
    Translation tr = translate_text(text, Grammar::Structured);
    Formula f = part_of(tr, Part::SysTrans);
    std::vector<bool> now(8), next(8);
    for (int bits = 0; bits < 8; ++bits) {
      for (int v = 0; v < 3; ++v) next[static_cast<std::size_t>(A + v)] = (bits >> v) & 1;  // a b c, all primed
      ASSERT_EQ(evaluate(f, now, next), value(*tree, bits));
    }
  }
}

}  // namespace
}  // namespace mnemo::english
