// The mission patterns in whole tasks on a connected map (examples/missions/rooms.regions: four
// rooms over a corridor): each pattern is realizable alone and mixed with others, --explain lists
// its memories with what they remember, and a bad form is a located error saying what was expected.
#include <gtest/gtest.h>

#include <filesystem>

#include "english/explain.hpp"
#include "synth/synthesis.hpp"
#include "task_files.hpp"

namespace mnemo::english {
namespace {

using testing::error_of;
using testing::has_note;
using testing::TaskDir;

CompileOptions without_stays() {
  CompileOptions o;
  o.stay_there = false;
  return o;
}

bool realizable(const CompiledTask& t) { return synthesize(t.spec, {InitSemantics::Robotics, false}).realizable; }

// A task on the mission map: robot in the corridor, sensors truck, customer, order, action wear_tux.
std::string write(const TaskDir& d, const std::string& name, std::vector<std::string> spec,
                  const std::string& parser = "memory") {
  std::error_code ec;
  std::filesystem::copy_file(std::string(MNEMO_SOURCE_DIR) + "/examples/missions/rooms.regions", d.path("rooms.regions"),
                             std::filesystem::copy_options::skip_existing, ec);
  spec.insert(spec.begin(), "Robot starts in corridor");
  spec.insert(spec.begin(), "Env starts with false");
  return d.write(name, spec, parser, "rooms.regions");
}

TEST(MissionTasks, EveryPatternIsRealizableOnAConnectedMap) {
  TaskDir d;
  for (const char* sentence : {"Visit lab, then pharmacy, then ward.", "Visit ward, lab and hall in this order.",
                               "Visit lab, pharmacy and ward in strict order.", "Patrol lab, hall and ward.",
                               "Patrol lab, ward and pharmacy in sequence.", "Patrol lab, ward and hall in this order.",
                               "Patrol lab, pharmacy and ward in strict order.", "Patrol lab, hall and ward fairly.",
                               "Visit lab at most 2 times.", "Visit lab at least 3 times.", "Visit ward exactly 2 times.",
                               "Once you have visited pharmacy, never go to hall.",
                               "Never go to ward before you have visited lab.", "Stay in corridor until you have sensed truck.",
                               "Whenever you are sensing order, do wear_tux.",
                               "After each time you have sensed order, do wear_tux eventually.",
                               "After each time you have sensed order, go to lab eventually.",
                               "After each time you have sensed order, do wear_tux next.",
                               "After each time you have sensed order, do wear_tux within 3 steps.",
                               "Visit lab, hall and ward fairly.",
                               "After each time you have sensed order, do wear_tux next, and only then."}) {
    SCOPED_TRACE(sentence);
    CompiledTask t = compile_task(write(d, "one.spec", {sentence}));
    EXPECT_TRUE(realizable(t));
    EXPECT_TRUE(realizable(compile_task(write(d, "one.spec", {sentence}), without_stays())));
  }
}

TEST(MissionTasks, PatternsMixAndConflictsAreFound) {
  TaskDir d;
  EXPECT_TRUE(realizable(compile_task(write(d, "mix.spec",
                                            {"Patrol lab, pharmacy and ward in strict order.", "Visit hall at most 1 time.",
                                             "After each time you have sensed customer, do wear_tux within 2 steps.",
                                             "Never go to ward before you have sensed truck.",
                                             "Infinitely often truck"}))));
  // patrolling hall while never going there again after pharmacy cannot be done
  EXPECT_FALSE(realizable(compile_task(
      write(d, "clash.spec", {"Patrol hall and ward in sequence.", "Once you have visited pharmacy, never go to hall.",
                              "Visit pharmacy."}))));
  // two entries into lab are needed, one is allowed
  EXPECT_FALSE(realizable(compile_task(write(d, "count.spec", {"Visit lab at least 2 times.", "Visit lab at most 1 time."}))));
}

TEST(MissionTasks, ExplainListsTheMemoriesWithWhatTheyRemember) {
  TaskDir d;
  std::string text = explain(compile_task(write(
      d, "x.spec",
      {"Visit lab, then pharmacy.", "Visit ward at most 2 times.", "Visit hall and lab fairly.",
       "After each time you have sensed truck, do wear_tux next, and only then."})));
  EXPECT_NE(text.find("form: mission pattern: sequenced visit"), std::string::npos) << text;
  EXPECT_NE(text.find("m_seq_lab_pharmacy_2: remembers that the robot has visited lab, then pharmacy"), std::string::npos)
      << text;
  EXPECT_NE(text.find("m_ward_visits_2: remembers bit 1 (worth 2) of the number of times the robot has entered ward"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("form: mission pattern: fair visit"), std::string::npos) << text;
  EXPECT_NE(text.find("m_fair_hall: remembers that the robot has entered hall in this round of the fair visit"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("m_hall: remembers that the robot has visited hall at least once"), std::string::npos) << text;
  EXPECT_NE(text.find("form: mission pattern: bound delay"), std::string::npos) << text;
  EXPECT_NE(text.find("m_started: remembers that the robot has made its first move"), std::string::npos) << text;
}

TEST(MissionTasks, BadFormsAreLocatedErrorsSayingWhatWasExpected) {
  TaskDir d;
  const int line = TaskDir::spec_line() + 2;
  Diagnostic e = error_of(write(d, "e.spec", {"Visit lab at most 0 times."}));
  EXPECT_EQ(e.where.line, line);
  EXPECT_EQ(e.where.column, 19);
  EXPECT_NE(e.message.find("0 times"), std::string::npos) << e.message;
  EXPECT_TRUE(has_note(e, "never go to <region>"));

  e = error_of(write(d, "e.spec", {"Visit lab at least 9 times."}));
  EXPECT_EQ(e.where.column, 20);
  EXPECT_NE(e.message.find("at most 7 times"), std::string::npos) << e.message;

  for (const char* order : {"in sequence", "in this order", "in strict order", "fairly"}) {
    e = error_of(write(d, "e.spec", {std::string("Patrol lab ") + order + "."}));
    EXPECT_EQ(e.where.line, line);
    EXPECT_EQ(e.where.column, 8);
    EXPECT_EQ(e.where.length, 3);
    EXPECT_NE(e.message.find("two places or more"), std::string::npos) << e.message;
    EXPECT_TRUE(has_note(e, "'patrol <region>' or 'repeatedly visit <region>'")) << order;
  }

  e = error_of(write(d, "e.spec", {"Patrol lab and pharmcy in sequence."}));
  EXPECT_EQ(e.where.column, 16);
  EXPECT_TRUE(has_note(e, "did you mean 'pharmacy'?"));

  e = error_of(write(d, "e.spec", {"Visit lab, then."}));
  EXPECT_EQ(e.where.line, line);
  EXPECT_NE(e.message.find("expected a proposition"), std::string::npos) << e.message;

  e = error_of(write(d, "e.spec", {"Visit lab and ward at most 2 times."}));
  EXPECT_EQ(e.where.column, 20);
  EXPECT_NE(e.message.find("in this order"), std::string::npos) << e.message;

  e = error_of(write(d, "e.spec", {"After each time you have sensed truck, do wear_tux within 0 steps."}));
  EXPECT_EQ(e.where.column, 59);
  EXPECT_TRUE(has_note(e, "whenever <condition>, <requirement>"));

  e = error_of(write(d, "e.spec", {"Visit lab fairly."}));
  EXPECT_EQ(e.where.line, line);
  EXPECT_EQ(e.where.column, 7);
  EXPECT_EQ(e.where.length, 3);
  EXPECT_NE(e.message.find("a fair visit needs two places or more"), std::string::npos) << e.message;
  EXPECT_TRUE(has_note(e, "visit <region>"));

  e = error_of(write(d, "e.spec", {"Visit lab and ward fairy."}));
  EXPECT_EQ(e.where.column, 20);
  EXPECT_NE(e.message.find("'fairy'"), std::string::npos) << e.message;
  EXPECT_TRUE(has_note(e, "in this order|in strict order|fairly"));

  e = error_of(write(d, "e.spec", {"After each time you have sensed truck, do wear_tux next, only then."}));
  EXPECT_EQ(e.where.line, line);
  EXPECT_EQ(e.where.column, 58);
  EXPECT_NE(e.message.find("expected 'and only then'"), std::string::npos) << e.message;
  EXPECT_TRUE(has_note(e, "next, and only then"));

  e = error_of(write(d, "e.spec", {"Stay in corridor while you have sensed truck."}));
  EXPECT_NE(e.message.find("expected 'until"), std::string::npos) << e.message;

  // the patterns belong to the memory grammar
  e = error_of(write(d, "e.spec", {"Patrol lab and ward."}, "structured"));
  EXPECT_EQ(e.where.column, 1);
  EXPECT_NE(e.message.find("grammar with implicit memory"), std::string::npos) << e.message;
  e = error_of(write(d, "e.spec", {"Visit lab, then ward."}, "structured"));
  EXPECT_NE(e.message.find("grammar with implicit memory"), std::string::npos) << e.message;
}

// Issue #31: LTLMoP's one-place `Patrol A.` is accepted and means exactly `Repeatedly visit A.`: the
// same GR(1) specification, requirement for requirement (a place, a locative, a group's member).
TEST(MissionTasks, OnePlacePatrolIsRepeatedlyVisit) {
  TaskDir d;
  auto text = [](const CompiledTask& t) {
    std::string out;
    const std::vector<std::string> names = t.spec.names();
    for (std::size_t part = 0; part < t.spec.parts.size(); ++part)
      for (const mnemo::Requirement& r : t.spec.parts[part]) out += std::to_string(part) + ": " + to_infix(r.formula, names) + "\n";
    return out;
  };
  for (const char* place : {"lab", "ward", "near lab"}) {
    CompiledTask patrol = compile_task(write(d, "p.spec", {"Visit hall.", std::string("Patrol ") + place + "."}));
    CompiledTask repeatedly =
        compile_task(write(d, "r.spec", {"Visit hall.", std::string("Repeatedly visit ") + place + "."}));
    EXPECT_EQ(text(patrol), text(repeatedly)) << place;
    EXPECT_NE(text(patrol).find("5: "), std::string::npos) << "a liveness for " << place;
    EXPECT_EQ(patrol.memories.size(), repeatedly.memories.size());
    EXPECT_TRUE(realizable(patrol));
  }
  // `patrol` belongs to the memory grammar, as every mission pattern does
  Diagnostic e = error_of(write(d, "e.spec", {"Patrol lab."}, "structured"));
  EXPECT_NE(e.message.find("memory"), std::string::npos) << e.message;
}

TEST(MissionTasks, OlderFormsKeepTheirMeaning) {
  TaskDir d;
  // "visit a and b" is still one place (both at once), "visit r" type 2, "never r" a safety
  CompiledTask t = compile_task(write(d, "old.spec", {"Visit lab.", "Never go to ward.", "Never hall."}, "structured"));
  EXPECT_EQ(t.sentences[2].form, Form::Plain);
  EXPECT_EQ(t.sentences[3].form, Form::Plain);
  EXPECT_EQ(t.memories.size(), 0u);
}

}  // namespace
}  // namespace mnemo::english
