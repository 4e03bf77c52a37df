// The compiler over map pieces (issue #6): on a small hand-drawn map with an overlap and every
// locative form, each region name is exactly the disjunction of the codes of the pieces the
// decomposition gives it (checked on every code of the bits), `always not between a and b` forbids
// exactly those pieces, the start is one of the region's pieces; maps without overlaps keep the
// region codes of the map's order; the errors are located; LTLMoP's grocery task synthesizes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "english/compile.hpp"
#include "english/explain.hpp"
#include "explicit/explicit.hpp"
#include "synth/synthesis.hpp"
#include "task_files.hpp"

namespace mnemo::english {
namespace {

using testing::TaskDir;
using testing::error_of;
using testing::has_note;

// y grows downward; `lamp` overlaps the corner of `r1`; the rest of the boundary is free space.
//
//     0   20  60 80 120  150   250  320  380 400
//   0 +---------------------------------------+
//     |   +---+            |          +---+   |
//     |   |r1 +-----+      |          |r2 |   |
//  80 |   +---+lamp |                 +---+   |
//     |       +-----+   +-------+             |
// 120 |                 |kitchen|             |
//     |                 +-------+             |
// 200 +---------------------------------------+
const char* kHandMap =
    "# a hand-drawn map for the locative tests\n\n"
    "Obstacles: # Names of regions to treat as obstacles\n\n"
    "Regions: # Name, Type, Pos X, Pos Y, Width, Height, Color R, Color G, Color B, Vertices (x1, y1, x2, y2, ...)\n"
    "boundary\trect\t0\t0\t400\t200\t192\t192\t192\n"
    "r1\trect\t20\t20\t60\t60\t255\t0\t0\n"
    "r2\trect\t320\t20\t60\t60\t0\t0\t255\n"
    "kitchen\trect\t150\t120\t100\t60\t0\t255\t0\n"
    "lamp\trect\t60\t60\t60\t60\t255\t255\t0\n";

std::string write_text(const TaskDir& d, const std::string& name, const std::string& text) {
  std::ofstream(d.path(name)) << text;
  return d.path(name);
}

// The value of a state formula of `spec` when the bits hold `code` (now, and in the next state).
bool holds_at(const Gr1Spec& spec, const Formula& f, int code, bool primed) {
  std::vector<int> bits;
  for (int b = 0;; ++b) {
    auto v = spec.find("bit" + std::to_string(b));
    if (!v) break;
    bits.push_back(*v);
  }
  std::vector<bool> now(static_cast<std::size_t>(spec.num_vars())), next(now.size());
  for (std::size_t b = 0; b < bits.size(); ++b) {
    bool set = (code >> (bits.size() - 1 - b)) & 1;  // bit0 the most significant
    (primed ? next : now)[static_cast<std::size_t>(bits[b])] = set;
  }
  return evaluate(f, now, next);
}

int code_count(const Gr1Spec& spec) {
  int n = 0;
  while (spec.find("bit" + std::to_string(n))) ++n;
  return 1 << n;
}

const CompiledSentence& sentence(const CompiledTask& t, const std::string& text) {
  for (const auto& s : t.sentences)
    if (s.text == text) return s;
  ADD_FAILURE() << "no sentence '" << text << "'";
  return t.sentences.at(0);
}

const Formula& only(const CompiledTask& t, const std::string& text, Part part) {
  const CompiledSentence& s = sentence(t, text);
  EXPECT_EQ(s.requirements.size(), 1u) << text;
  EXPECT_EQ(s.requirements.at(0).part, part) << text;
  return t.spec[part][s.requirements.at(0).index].formula;
}

const decompose::Decomposition::Name& name_of(const CompiledTask& t, const std::string& text) {
  for (const auto& n : t.decomposition.names)
    if (n.text == text) return n;
  ADD_FAILURE() << "no name '" << text << "'";
  return t.decomposition.names.at(0);
}

bool covers(const decompose::Decomposition::Name& n, int k) {
  return std::find(n.pieces.begin(), n.pieces.end(), k) != n.pieces.end();
}

class HandMap : public ::testing::Test {
 protected:
  void SetUp() override {
    write_text(d, "hand.regions", kHandMap);
    spec = d.write("hand.spec",
                   {"Robot starts in r1.", "Visit between r1 and r2.", "Visit near r1.", "Visit within 30 of kitchen.",
                    "Visit within 30 from kitchen.", "Visit lamp.", "Visit r1.", "Visit others.",
                    "Visit the region between r1 and r2.", "Always not between r1 and r2."},
                   "structured", "hand.regions");
    task = compile_task(spec);
  }
  TaskDir d;
  std::string spec;
  CompiledTask task;
};

TEST_F(HandMap, EachNameIsExactlyTheDisjunctionOfItsPieces) {
  const auto& dec = task.decomposition;
  ASSERT_GT(dec.piece_count(), 5);
  EXPECT_EQ(task.regions.size(), static_cast<std::size_t>(dec.piece_count()));
  // the locatives once each (`from` is `of`), after the map's regions, then others
  std::vector<std::string> texts;
  for (const auto& n : dec.names) texts.push_back(n.text);
  EXPECT_EQ(texts, (std::vector<std::string>{"r1", "r2", "kitchen", "lamp", "between r1 and r2", "near r1",
                                             "within 30 of kitchen", "others"}));
  for (const auto& [text, name] : std::vector<std::pair<std::string, std::string>>{
           {"Visit between r1 and r2.", "between r1 and r2"}, {"Visit near r1.", "near r1"},
           {"Visit within 30 of kitchen.", "within 30 of kitchen"}, {"Visit within 30 from kitchen.", "within 30 of kitchen"},
           {"Visit lamp.", "lamp"}, {"Visit r1.", "r1"}, {"Visit others.", "others"},
           {"Visit the region between r1 and r2.", "between r1 and r2"}}) {
    SCOPED_TRACE(text);
    const Formula& f = only(task, text.substr(0, text.size() - 1), Part::SysLiveness);
    const auto& n = name_of(task, name);
    for (int c = 0; c < code_count(task.spec); ++c) EXPECT_EQ(holds_at(task.spec, f, c, false), covers(n, c)) << c;
  }
  // the pieces say where they lie: a name covers k exactly when covered_by[k] names it
  for (int k = 0; k < dec.piece_count(); ++k)
    for (std::size_t i = 0; i < dec.names.size(); ++i) {
      const auto& by = dec.covered_by[static_cast<std::size_t>(k)];
      EXPECT_EQ(covers(dec.names[i], k), std::find(by.begin(), by.end(), static_cast<int>(i)) != by.end());
    }
}

TEST_F(HandMap, PiecesFollowTheGeometry) {
  const auto& r1 = name_of(task, "r1");
  const auto& lamp = name_of(task, "lamp");
  const auto& near = name_of(task, "near r1");
  const auto& between = name_of(task, "between r1 and r2");
  // r1 and lamp overlap: some piece is in both, each has pieces outside the other (the locatives
  // cut them further)
  int shared = 0;
  for (int k : r1.pieces) shared += covers(lamp, k) ? 1 : 0;
  EXPECT_GE(shared, 1);
  EXPECT_LT(shared, static_cast<int>(r1.pieces.size()));
  EXPECT_LT(shared, static_cast<int>(lamp.pieces.size()));
  // r2 and kitchen overlap nothing but their own locatives
  EXPECT_EQ(name_of(task, "r2").pieces.size(), 1u);
  // near r1 is r1 grown, so it covers all of r1; between r1 and r2 lies outside both
  for (int k : r1.pieces) EXPECT_TRUE(covers(near, k));
  for (int k : between.pieces) {
    EXPECT_FALSE(covers(r1, k));
    EXPECT_FALSE(covers(name_of(task, "r2"), k));
  }
  // others: exactly the pieces no other name covers
  const auto& others = name_of(task, "others");
  for (int k = 0; k < task.decomposition.piece_count(); ++k)
    EXPECT_EQ(covers(others, k), task.decomposition.covered_by[static_cast<std::size_t>(k)].size() == 1 &&
                                     task.decomposition.names[static_cast<std::size_t>(
                                         task.decomposition.covered_by[static_cast<std::size_t>(k)][0])].name == "others");
}

TEST_F(HandMap, AlwaysNotBetweenForbidsExactlyThosePieces) {
  const Formula& f = only(task, "Always not between r1 and r2", Part::SysTrans);
  const auto& between = name_of(task, "between r1 and r2");
  for (int c = 0; c < code_count(task.spec); ++c) EXPECT_EQ(holds_at(task.spec, f, c, true), !covers(between, c)) << c;
}

TEST_F(HandMap, TheRobotStartsInOneOfTheRegionsPieces) {
  const Formula& f = only(task, "Robot starts in r1", Part::SysInit);
  for (int c = 0; c < code_count(task.spec); ++c) EXPECT_EQ(holds_at(task.spec, f, c, false), covers(name_of(task, "r1"), c));
}

TEST_F(HandMap, ExplainShowsLocativesInWordsAndThePiecesOfEachName) {
  std::string text = explain(task);
  EXPECT_NE(text.find("system liveness: GF ([between r1 and r2])"), std::string::npos) << text;
  EXPECT_NE(text.find("system safety: G (![between r1 and r2]')"), std::string::npos) << text;
  std::string r2 = "  r2: " + std::to_string(name_of(task, "r2").pieces.at(0)) + " (r2)\n";
  EXPECT_NE(text.find(r2), std::string::npos) << text;
  EXPECT_NE(text.find("regions on the map's " + std::to_string(task.decomposition.piece_count()) + " pieces"),
            std::string::npos);
  EXPECT_NE(text.find("  within 30 of kitchen:"), std::string::npos);
}

TEST(Pieces, TheMemoryGrammarRemembersALocativeAndTheTaskIsRealizable) {
  TaskDir d;
  write_text(d, "hand.regions", kHandMap);
  CompiledTask t = compile_task(d.write("m.spec",
                                        {"Robot starts in r1.", "After each time you have sensed order, go to between r1 and r2.",
                                         "Always not within 10 of kitchen.", "Visit r2."},
                                        "memory", "hand.regions"));
  ASSERT_EQ(t.memories.size(), 2u);
  EXPECT_EQ(t.memories[0].name, "m_order_between_r1_and_r2");
  EXPECT_TRUE(synthesize(t.spec, {InitSemantics::Robotics, false}).realizable);
}

// ---- maps without overlaps keep their codes ----

TEST(Pieces, AMapWithoutOverlapsKeepsTheRegionCodesOfTheMapsOrder) {
  TaskDir d;  // the restaurant's map: seven rooms tiling the boundary
  std::string spec = d.write("r.spec", {"Visit kitchen.", "Visit room3."}, "structured");
  CompiledTask t = compile_task(spec);
  EXPECT_EQ(t.regions, (std::vector<std::string>{"entrance", "check_in_desk", "kitchen", "loading_dock", "room1",
                                                 "room2", "room3"}));
  EXPECT_EQ(t.spec.names(), (std::vector<std::string>{"truck", "customer", "order", "wear_tux", "busy", "bit0", "bit1", "bit2"}));
  for (int c = 0; c < 8; ++c) {
    EXPECT_EQ(holds_at(t.spec, only(t, "Visit kitchen", Part::SysLiveness), c, false), c == 2);
    EXPECT_EQ(holds_at(t.spec, only(t, "Visit room3", Part::SysLiveness), c, false), c == 6);
  }
}

// ---- errors, at the phrase or at the region's definition ----

TEST(PiecesErrors, ALocativeNamingAnUnknownRegionIsLocatedAtThePhrase) {
  TaskDir d;
  write_text(d, "hand.regions", kHandMap);
  Diagnostic e = error_of(d.write("e.spec", {"Visit r1.", "Always not within 20 of kitchn."}, "structured", "hand.regions"));
  EXPECT_EQ(e.where.file, d.path("e.spec"));
  EXPECT_EQ(e.where.line, TaskDir::spec_line() + 1);
  EXPECT_EQ(e.where.column, 12);
  EXPECT_EQ(e.where.length, 19);  // "within 20 of kitchn"
  EXPECT_NE(e.message.find("kitchn"), std::string::npos) << e.message;
  EXPECT_TRUE(has_note(e, "did you mean 'kitchen'?"));
}

TEST(PiecesErrors, AnEmptyBetweenIsLocatedAtThePhrase) {
  TaskDir d;
  // two squares side by side: their convex hull is their union, nothing lies between them
  write_text(d, "side.regions",
             "Regions: # Name, Type, Pos X, Pos Y, Width, Height, Color R, Color G, Color B\n"
             "boundary\trect\t0\t0\t300\t100\t192\t192\t192\n"
             "a\trect\t10\t10\t40\t40\t255\t0\t0\n"
             "b\trect\t50\t10\t40\t40\t0\t0\t255\n");
  Diagnostic e = error_of(d.write("e.spec", {"Visit a.", "Visit between a and b."}, "structured", "side.regions"));
  EXPECT_EQ(e.where.line, TaskDir::spec_line() + 1);
  EXPECT_EQ(e.where.column, 7);
  EXPECT_EQ(e.where.length, 15);
  EXPECT_NE(e.message.find("the region between a and b is empty"), std::string::npos) << e.message;
}

TEST(PiecesErrors, ARegionLeftWithoutAPieceIsLocatedAtItsDefinition) {
  TaskDir d;
  write_text(d, "out.regions",
             "Regions: # Name, Type, Pos X, Pos Y, Width, Height, Color R, Color G, Color B\n"
             "boundary\trect\t0\t0\t300\t100\t192\t192\t192\n"
             "a\trect\t10\t10\t40\t40\t255\t0\t0\n"
             "outside\trect\t500\t10\t40\t40\t0\t0\t255\n");
  Diagnostic e = error_of(d.write("e.spec", {"Visit a."}, "structured", "out.regions"));
  EXPECT_EQ(e.where.file, d.path("out.regions"));
  EXPECT_EQ(e.where.line, 4);
  EXPECT_NE(e.message.find("outside"), std::string::npos) << e.message;
}

TEST(PiecesErrors, DecomposeFalseRejectsALocative) {
  TaskDir d;
  write_text(d, "hand.regions", kHandMap);
  std::string spec = d.write("e.spec", {"Visit near r2."}, "structured", "hand.regions");
  std::string text;
  {
    std::ifstream in(spec);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  text.replace(text.find("parser: structured"), 18, "parser: structured\ndecompose: False");
  write_text(d, "e.spec", text);
  // The error is this one, at the locative: any other error (the file misread once edited, say)
  // would fail here rather than pass as "rejected".
  Diagnostic e = error_of(spec);
  EXPECT_EQ(e.message, "'near r2' needs the map decomposed");
  EXPECT_EQ(e.where.file, spec);
  EXPECT_EQ(e.where.line, TaskDir::spec_line() + 1);  // decompose: False added one line above it
  EXPECT_EQ(e.where.column, 7);
  EXPECT_EQ(e.where.length, 7);  // "near r2"
  EXPECT_TRUE(has_note(e, "decompose: False")) << (e.notes.empty() ? "" : e.notes[0]);
}

// ---- LTLMoP's grocery task ----

std::string corpus(const std::string& rel) { return std::string(MNEMO_SHARED_DIR) + "/corpus/ltlmop/" + rel; }

TEST(Grocery, CompilesOverLtlmopsPiecesAndItsControllerIsVerified) {
  if (!std::filesystem::exists(corpus("grocery"))) GTEST_SKIP() << "no LTLMoP corpus at " << corpus("");
  CompiledTask t = compile_task(corpus("grocery/grocery.spec"));
  // LTLMoP's RegionMapping: one piece per corner, office and aisle, five pieces of free space
  ASSERT_EQ(t.file.region_mapping.size(), t.decomposition.names.size());
  for (const auto& [name, pieces] : t.file.region_mapping) {
    SCOPED_TRACE(name);
    int i = t.decomposition.find(name);
    ASSERT_GE(i, 0);
    std::size_t count = pieces.empty() ? 0 : static_cast<std::size_t>(std::count(pieces.begin(), pieces.end(), ',') + 1);
    EXPECT_EQ(t.decomposition.names[static_cast<std::size_t>(i)].pieces.size(), count);
  }
  // LTLMoP synthesized it (robotics semantics)
  SynthesisResult r = synthesize(t.spec, {InitSemantics::Robotics, true});
  ASSERT_TRUE(r.realizable);
  ASSERT_TRUE(r.controller);
  VerifyResult v = verify_controller(t.spec, *r.controller, InitSemantics::Robotics);
  EXPECT_TRUE(v.ok) << v.violation;
}

}  // namespace
}  // namespace mnemo::english
