// `parser: ltl` (english/ltl_spec.hpp): LTLMoP's raw LTL in the Spec section. Checked against the
// other reader of the same syntax (ltlmop/jtlv_reader, JTLV's .ltl: one grammar, ltlmop/ltl_syntax,
// but its own sorting into GR(1)'s parts and its own names) on random formulas, against
// the structured English for the sentences LTLMoP's manual pairs with their LTL, on the example task
// under synthesis, and on each mistake a user makes (located, with what was expected).
#include <gtest/gtest.h>

#include <random>

#include "english/compile.hpp"
#include "english/explain.hpp"
#include "ltlmop/jtlv.hpp"
#include "synth/synthesis.hpp"
#include "task_files.hpp"

namespace mnemo::english {
namespace {

using testing::error_of;
using testing::has_note;
using testing::restaurant_dir;
using testing::TaskDir;

constexpr int kSpecLine = 26;  // TaskDir's first Spec: line
// For the random tests, which need no pieces: the map as drawn, without the decomposition's cost.
const std::string kLtlUncut = "ltl\ndecompose: False";
constexpr int kUncutSpecLine = kSpecLine + 1;

bool realizable(const CompiledTask& t) { return synthesize(t.spec, {InitSemantics::Robotics, false}).realizable; }

// The conjunction of a part's requirements that came from the user's lines (not the topology).
Formula user_part(const Gr1Spec& spec, Part part) {
  std::vector<Formula> fs;
  for (const auto& r : spec[part])
    if (r.origin >= 0) fs.push_back(r.formula);
  return f_and(fs);
}

// a and b (each over its own spec's variables) agree on every assignment of the named variables.
bool same_meaning(const Formula& a, const Gr1Spec& sa, const Formula& b, const Gr1Spec& sb,
                  const std::vector<std::string>& names) {
  std::size_t n = names.size();
  for (std::uint32_t bits = 0; bits < (1u << (2 * n)); ++bits) {
    std::vector<bool> ca(sa.variables.size()), na(sa.variables.size()), cb(sb.variables.size()), nb(sb.variables.size());
    for (std::size_t i = 0; i < n; ++i) {
      bool now = (bits >> i) & 1u, next = (bits >> (n + i)) & 1u;
      auto ia = static_cast<std::size_t>(*sa.find(names[i])), ib = static_cast<std::size_t>(*sb.find(names[i]));
      ca[ia] = now, na[ia] = next, cb[ib] = now, nb[ib] = next;
    }
    if (evaluate(a, ca, na) != evaluate(b, cb, nb)) return false;
  }
  return true;
}

// A random Boolean formula in JTLV's syntax; parentheses left out at random so that precedence is
// exercised. `next` allows next(...) around a subformula (not nested).
std::string random_formula(std::mt19937& rng, int depth, bool next, bool robot) {
  static const std::vector<std::string> sensors = {"e.truck", "e.customer", "e.order"};
  static const std::vector<std::string> robots = {"s.wear_tux", "s.busy"};
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  if (depth == 0 || pick(4) == 0) {
    int k = pick(robot ? 6 : 4);
    std::string atom = k < 3 ? sensors[static_cast<std::size_t>(k)] : k == 3 ? (pick(2) ? "TRUE" : "FALSE") : robots[static_cast<std::size_t>(k - 4)];
    return next && pick(3) == 0 ? "next(" + atom + ")" : atom;
  }
  switch (pick(7)) {
    case 0: return "!" + random_formula(rng, depth - 1, next, robot);
    case 1:
      if (next) return "next(" + random_formula(rng, depth - 1, false, robot) + ")";
      [[fallthrough]];
    case 2: return "(" + random_formula(rng, depth - 1, next, robot) + ")";
    default: {
      static const char* ops[] = {" & ", " | ", " -> ", " <-> ", "&", "|"};
      std::string a = random_formula(rng, depth - 1, next, robot), b = random_formula(rng, depth - 1, next, robot);
      return a + ops[pick(6)] + b;
    }
  }
}

TEST(LtlSpec, AgreesWithTheJtlvReaderOnRandomFormulas) {
  std::mt19937 rng(20);
  TaskDir dir;
  const std::vector<std::string> names = {"truck", "customer", "order", "wear_tux", "busy"};
  const std::string smv = "MODULE env\nVAR\ntruck : boolean;\ncustomer : boolean;\norder : boolean;\n"
                          "MODULE sys\nVAR\nwear_tux : boolean;\nbusy : boolean;\n";
  for (int k = 0; k < 30; ++k) {
    std::vector<std::string> env, sys;
    env.push_back(random_formula(rng, 3, false, false));
    env.push_back("[](" + random_formula(rng, 3, false, true) + ")");
    env.push_back("[]<>(" + random_formula(rng, 3, false, true) + ")");
    sys.push_back(random_formula(rng, 3, false, true));
    sys.push_back("[](" + random_formula(rng, 4, true, true) + ") & []<>(" + random_formula(rng, 2, false, true) + ")");
    sys.push_back("[](" + random_formula(rng, 4, true, true) + ")");
    // The environment's safety may read robot propositions only now: no next() over them there.
    env[1] = "[](" + random_formula(rng, 3, false, true) + " -> next(" + random_formula(rng, 2, false, false) + "))";
    std::vector<std::string> lines = env;
    lines.push_back("----");
    lines.insert(lines.end(), sys.begin(), sys.end());
    std::string ltl = "LTLSPEC\n";
    for (const auto& l : env) ltl += "(" + l + ") &\n";
    ltl += "TRUE;\nLTLSPEC\n";
    for (const auto& l : sys) ltl += "(" + l + ") &\n";
    ltl += "TRUE;\n";
    Gr1Spec oracle = ltlmop::parse_jtlv(smv, "oracle.smv", ltl, "oracle.ltl");
    CompiledTask t = compile_task(dir.write("random.spec", lines, kLtlUncut));
    for (Part p : kAllParts) {
      std::vector<Formula> fs;
      for (const auto& r : oracle[p]) fs.push_back(r.formula);
      ASSERT_TRUE(same_meaning(user_part(t.spec, p), t.spec, f_and(fs), oracle, names))
          << section_name(p) << " of\n" << ltl;
    }
  }
}

// The LTL LTLMoP's structured English gives, written by hand: the same specification (on the map as
// drawn; a region as its pieces is checked on the docs' example, whose map is decomposed).
TEST(LtlSpec, SameSpecificationAsTheEnglishItTranslates) {
  TaskDir dir;
  CompiledTask english = compile_task(dir.write("english.spec",
      {"visit kitchen", "if you are sensing truck then do wear_tux", "if you were in room1 then do not busy",
       "always not room2", "infinitely often not order"}, "structured\ndecompose: False"));
  CompiledTask ltl = compile_task(dir.write("ltl.spec",
      {"[]<>(!e.order)", "---", "[]<>(s.kitchen)", "[](next(e.truck) -> next(s.wear_tux))",
       "[](s.room1 -> !next(s.busy))", "[](!next(s.room2))"}, kLtlUncut));
  EXPECT_EQ(ltl.grammar, Grammar::Ltl);
  std::vector<std::string> names = english.spec.names();
  for (Part p : kAllParts)
    EXPECT_TRUE(same_meaning(user_part(english.spec, p), english.spec, user_part(ltl.spec, p), ltl.spec, names))
        << section_name(p);
  // The topology and the valid codes are added as for the English.
  auto background = [](const Gr1Spec& spec) {
    std::size_t n = 0;
    for (Part p : kAllParts)
      for (const auto& r : spec[p]) n += r.origin < 0 ? 1 : 0;
    return n;
  };
  EXPECT_GT(background(ltl.spec), 0u);
  EXPECT_EQ(background(english.spec), background(ltl.spec));
  EXPECT_EQ(english.spec.names(), ltl.spec.names());
}

TEST(LtlSpec, TheExampleTaskSynthesizesAndExplains) {
  CompiledTask t = compile_task(restaurant_dir() + "/restaurant_ltl.spec");
  EXPECT_EQ(t.grammar, Grammar::Ltl);
  ASSERT_EQ(t.sentences.size(), 8u);  // one per formula line, comments and the dashes left out
  EXPECT_EQ(t.sentences[0].text, "!e.order");
  EXPECT_EQ(t.sentences[7].text, "[](next(s.served) -> !next(s.room1))");  // its comment removed
  EXPECT_EQ(t.sentences[2].requirements.size(), 3u);                       // a conjunction, split
  EXPECT_EQ(t.sentences[2].requirements[0].part, Part::SysInit);
  EXPECT_EQ(t.sentences[1].requirements[0].part, Part::EnvLiveness);
  EXPECT_EQ(t.sentences[3].requirements[0].part, Part::SysLiveness);
  EXPECT_EQ(t.sentences[4].requirements[0].part, Part::SysTrans);
  EXPECT_TRUE(realizable(t));
  std::string words = explain(t);
  EXPECT_NE(words.find("LTLMoP's LTL (parser: ltl)"), std::string::npos) << words;
  EXPECT_NE(words.find("system liveness: GF (check_in_desk)"), std::string::npos) << words;
}

// The example of docs/grammar.md's "parser: ltl" section.
TEST(LtlSpec, TheGrammarDocsExampleCompilesAndIsRealizable) {
  CompiledTask t = compile_task(std::string(MNEMO_SOURCE_DIR) + "/examples/grammar/ltl.spec");
  EXPECT_EQ(t.grammar, Grammar::Ltl);
  EXPECT_EQ(t.sentences.size(), 8u);
  EXPECT_TRUE(t.warnings.empty());
  EXPECT_EQ(t.spec[Part::EnvInit].size(), 2u);
  EXPECT_EQ(t.spec[Part::EnvLiveness].size(), 1u);
  EXPECT_EQ(t.spec[Part::SysLiveness].size(), 2u);
  EXPECT_TRUE(realizable(t));
}

TEST(LtlSpec, RegionBitsMayBeNamed) {
  TaskDir dir;
  CompiledTask t = compile_task(dir.write("bits.spec", {"----", "[]<>(s.bit0)", "[]<>(kitchen)"}, "ltl"));
  EXPECT_EQ(t.spec[Part::SysLiveness].size(), 2u);
  EXPECT_TRUE(realizable(t));
  // An unrealizable one, so that the verdict is not always "realizable".
  CompiledTask never = compile_task(dir.write("never.spec", {"----", "[](!next(s.kitchen))", "[]<>(s.kitchen)"}, "ltl"));
  EXPECT_FALSE(realizable(never));
}

struct BadLine {
  std::vector<std::string> spec;
  int line, column;     // line within the Spec section (0 = first), 1-based column
  std::string message;  // a piece of it
  std::string note;     // a piece of a note ("" = none checked)
};

TEST(LtlSpec, MistakesAreLocated) {
  const std::vector<BadLine> cases = {
      {{"----", "[]<>(s.kitchn)"}, 1, 6, "unknown proposition 'kitchn'", "did you mean 's.kitchen'?"},
      {{"----", "[](e.truk -> next(s.wear_tux))"}, 1, 4, "unknown proposition 'truk'", "did you mean 'e.truck'?"},
      {{"----", "[](s.truck -> next(s.wear_tux))"}, 1, 4, "'truck' is a sensor", "write e.truck"},
      {{"----", "[]<>(e.kitchen)"}, 1, 6, "a robot proposition", "write s.kitchen"},
      {{"----", "<>(s.kitchen)"}, 1, 1, "'<>' here is outside GR(1)", "[]<>(...) (liveness)"},
      {{"----", "[](s.kitchen -> []<>(s.room1))"}, 1, 17, "'[]' here is outside GR(1)", ""},
      {{"----", "[](next(next(s.kitchen)))"}, 1, 9, "next(next(...)) is not GR(1)", ""},
      {{"----", "next(s.kitchen)"}, 1, 1, "next(...) in an initial condition", "write [](...)"},
      {{"s.wear_tux", "----"}, 0, 1, "the environment's initial condition reads the robot's 's.wear_tux'", ""},
      {{"[](next(s.wear_tux) -> next(e.order))", "----"}, 0, 9, "the environment's safety reads the robot's next", ""},
      {{"----", "[](e.truck -> "}, 1, 15, "unexpected end of the formula", ""},
      {{"----", "[](e.truck))"}, 1, 12, "unexpected ')'", "each line is one formula"},
      {{"----", "[](e.truck -> next(s.wear_tux)"}, 1, 31, "expected ')'", ""},
      {{"----", "[](e.truck ~ s.busy)"}, 1, 12, "unexpected character '~'", ""},
      {{"----", "[]<>(s.smile)"}, 1, 6, "'smile' is disabled", "smile, 1"},
      {{"[]<>(s.kitchen)"}, 0, 0, "needs a line of dashes", "start the section with the line of dashes"},
      {{"----", "[]<>(s.stay_there)"}, 1, 6, "unknown proposition 'stay_there'", ""},
  };
  for (const auto& c : cases) {
    TaskDir dir;
    Diagnostic d = error_of(dir.write("bad.spec", c.spec, "ltl"));
    std::string what = c.spec.back();
    EXPECT_EQ(d.where.line, kSpecLine + c.line) << what;
    EXPECT_EQ(d.where.column, c.column) << what << ": " << d.message;
    EXPECT_NE(d.message.find(c.message), std::string::npos) << what << ": " << d.message;
    if (!c.note.empty()) {
      EXPECT_TRUE(has_note(d, c.note)) << what << ": " << d.message;
    }
  }
}

// Random token soup: every line compiles or is a located InputError on one of the Spec lines,
// never a crash or another exception (the sanitizer build runs this too).
TEST(LtlSpec, RandomTextIsCompiledOrALocatedError) {
  std::mt19937 rng(2026);
  static const std::vector<std::string> pool = {"[]", "<>", "[]<>", "next(", "next", "(", ")", "!", "&", "|", "->", "<->",
                                                "TRUE", "FALSE", "e.truck", "s.wear_tux", "kitchen", "s.kitchen", "s.bit0",
                                                "e.", "s.", "e.wear_tux", "kichen", "#", "-", "~", "<", "[", "s.busy", " "};
  TaskDir dir;
  int errors = 0;
  for (int k = 0; k < 200; ++k) {
    std::vector<std::string> lines;
    int n = 1 + static_cast<int>(rng() % 4);
    int dashes = static_cast<int>(rng() % static_cast<unsigned>(n + 1));
    for (int i = 0; i < n; ++i) {
      if (i == dashes) lines.push_back("----");
      std::string line;
      int tokens = 1 + static_cast<int>(rng() % 9);
      for (int t = 0; t < tokens; ++t) line += pool[rng() % pool.size()];
      lines.push_back(line);
    }
    try {
      compile_task(dir.write("soup.spec", lines, kLtlUncut));
    } catch (const InputError& e) {
      ++errors;
      const SourceLocation& w = e.diagnostic().where;
      EXPECT_GE(w.line, kUncutSpecLine) << e.what();
      EXPECT_LT(w.line, kUncutSpecLine + static_cast<int>(lines.size())) << e.what();
      if (w.column > 0) {
        EXPECT_LE(w.column, static_cast<int>(w.text.size()) + 1) << e.what();
      }
    }
  }
  EXPECT_GT(errors, 0);
}

TEST(LtlSpec, DeepNestingIsRefusedNotACrash) {
  TaskDir dir;
  std::string deep = "[](" + std::string(5000, '(') + "e.truck" + std::string(5000, ')') + ")";
  EXPECT_NE(error_of(dir.write("deep.spec", {"----", deep}, "ltl")).message.find("nested too deeply"), std::string::npos);
  std::string nots = "[](" + std::string(5000, '!') + "e.truck)";
  EXPECT_NE(error_of(dir.write("nots.spec", {"----", nots}, "ltl")).message.find("nested too deeply"), std::string::npos);
}

}  // namespace
}  // namespace mnemo::english
