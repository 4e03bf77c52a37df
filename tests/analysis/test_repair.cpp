// `mnemo explain --fix` (src/analysis/repair.hpp): the repairs a user relies on.
//   - The paper's restaurant without "If you were in kitchen then do not order." gets back that
//     assumption or a weaker one, in English, at the line it was deleted from.
//   - Every repair shown passes its checks again, recomputed here from the repaired text.
//   - A task whose robot contradicts itself gets no assumption, and says so.
//   - On each case of LTLMoP's unsynth_simple.spec: what is shown passes its checks again, and the
//     cases whose robot contradicts itself are said to be beyond any assumption.
//   - The sentences of each language read back as the assumption that was mined.
//   - On small random .slugsin specifications, every repair's checks (realizable, well separated,
//     each added assumption needed) recomputed by the explicit engine, without BDDs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include "analysis/checks/well_separation.hpp"
#include "analysis/explain.hpp"
#include "analysis/game_checks.hpp"
#include "analysis/repair.hpp"
#include "explicit/explicit.hpp"
#include "explicit_game.hpp"
#include "io/slugsin.hpp"
#include "io/text_file.hpp"
#include "support/temp_folder.hpp"
#include "unsynth_cases.hpp"

namespace mnemo::analysis {
namespace {

const char* kKitchen = "If you were in kitchen then do not order.";

class Repairs : public test_support::TempFolder {
 protected:
  // The restaurant example without its one assumption, in the temporary folder beside its map.
  std::string restaurant_without_assumption() {
    const std::filesystem::path examples = std::filesystem::path(MNEMO_SOURCE_DIR) / "examples" / "restaurant";
    std::filesystem::copy_file(examples / "restaurant.regions", path("restaurant.regions"));
    std::istringstream in(read_text_file((examples / "restaurant.spec").string()));
    std::string text;
    for (std::string line; std::getline(in, line);)
      if (line != kKitchen) text += line + "\n";
    return write("restaurant.spec", text);
  }

  RepairReport repairs_of(const std::string& spec, std::string& text, Problem& problem) {
    problem = load_problem(spec);
    text = read_text_file(spec);
    const Explanation e = explain(problem);
    return find_repairs(problem, e, text, reread_as_file(problem));
  }
};

// Whether `added` (lines of the repaired text) is each needed, the whole realizable and well separated.
void expect_checks_hold(const std::string& repaired, const Problem& original, const std::vector<int>& added) {
  const Problem q = problem_from_text(repaired, original.file, original.semantics);
  SentenceGame sg(q);
  EXPECT_TRUE(realizable(sg.game(), q.semantics));
  EXPECT_EQ(well_separation(sg).separation, Separation::WellSeparated);
  for (int line : added) {
    std::vector<bool> keep(q.sentences.size(), true);
    int found = 0;
    for (int s = 0; s < q.num_sentences(); ++s)
      if (q.sentences[static_cast<std::size_t>(s)].where.line == line) {
        keep[static_cast<std::size_t>(s)] = false;
        ++found;
      }
    EXPECT_EQ(found, 1) << "line " << line;
    sg.select(keep);
    EXPECT_FALSE(realizable(sg.game(), q.semantics)) << "line " << line << " is not needed";
  }
}

TEST_F(Repairs, RestaurantGetsItsAssumptionBackOrAWeakerOne) {
  std::string text;
  Problem problem;
  const RepairReport report = repairs_of(restaurant_without_assumption(), text, problem);
  ASSERT_TRUE(report.attempted);
  EXPECT_FALSE(report.assumptions_cannot_help);
  EXPECT_EQ(report.language, TaskLanguage::Memory);
  ASSERT_FALSE(report.repairs.empty()) << repairs_text(problem, report);
  const Repair& best = report.repairs.front();
  ASSERT_EQ(best.kind, Repair::Kind::Assumption);
  ASSERT_EQ(best.assumptions.size(), 1u);
  ASSERT_EQ(best.sentences.size(), 1u);
  EXPECT_EQ(best.sentences.front().rfind("If you were in kitchen", 0), 0u) << best.sentences.front();
  EXPECT_NE(best.sentences.front().find("then do not order."), std::string::npos) << best.sentences.front();
  // Weaker than or equal to the deleted one: G(kitchen -> !order') implies it.
  {
    const Problem with = problem_from_text(text + kKitchen + "\n", problem.file, problem.semantics);
    SentenceGame sg(with);
    const int deleted = with.num_sentences() - 1;
    bdd deleted_bdd = bddtrue;
    for (std::size_t q = 0; q < with.spec[Part::EnvTrans].size(); ++q)
      if (with.spec[Part::EnvTrans][q].origin == deleted) deleted_bdd &= sg.requirement(Part::EnvTrans, q);
    EXPECT_EQ(deleted_bdd & !assumption_bdd(with, best.assumptions.front()), bddfalse);
  }
  // Where the deleted sentence was: after the last sentence (the task has no other assumption).
  const std::string repaired = repaired_text(text, best);
  EXPECT_NE(repaired.find("go to kitchen.\n" + best.sentences.front()), std::string::npos) << repaired;
  EXPECT_TRUE(best.checked.ok());
  expect_checks_hold(repaired, problem, best.lines);
  // Every original line kept.
  std::istringstream original(text);
  for (std::string line; std::getline(original, line);) EXPECT_NE(repaired.find(line), std::string::npos) << line;
  const std::string words = repairs_text(problem, report);
  EXPECT_NE(words.find("checked: the repaired task is realizable; it is well separated"), std::string::npos) << words;
}

TEST_F(Repairs, EveryLanguageSaysTheAssumptionItsOwnWay) {
  const std::string spec = write("a.slugsin", "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n| ! a' b'\n| ! a' ! b'\n");
  std::string text;
  Problem problem;
  const RepairReport report = repairs_of(spec, text, problem);
  ASSERT_FALSE(report.repairs.empty()) << repairs_text(problem, report);
  EXPECT_EQ(report.language, TaskLanguage::Slugsin);
  const Repair& best = report.repairs.front();
  // Not `! a'` (never a): the weaker "no a while the robot keeps b", a section of its own at the end.
  EXPECT_EQ(best.sentences.front(), "| ! b ! a'");
  const std::string repaired = repaired_text(text, best);
  EXPECT_EQ(repaired, text + "\n[ENV_TRANS]\n| ! b ! a'\n");
  expect_checks_hold(repaired, problem, best.lines);
  MinedAssumption a{false, 0, false, {{Clause::Kind::Proposition, 1, true}}};
  EXPECT_EQ(assumption_sentence(problem, TaskLanguage::Slugsin, a), "| ! b ! a'");
  EXPECT_EQ(assumption_sentence(problem, TaskLanguage::Ltl, a), "[]((s.b) -> next(!e.a))");
  EXPECT_EQ(assumption_sentence(problem, TaskLanguage::English, a), "If you were activating b then do not a.");
  a.liveness = true;
  a.when.clear();
  EXPECT_EQ(assumption_sentence(problem, TaskLanguage::Memory, a), "Infinitely often not a.");
}

TEST_F(Repairs, TheRobotContradictingItselfGetsNoAssumption) {
  // The liveness contradicts the safety whatever the environment does (sys-liveness-unsat).
  const std::string spec = write("c.slugsin", "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n! b'\n[SYS_LIVENESS]\nb\n");
  std::string text;
  Problem problem;
  const RepairReport report = repairs_of(spec, text, problem);
  EXPECT_TRUE(report.assumptions_cannot_help);
  const std::string words = repairs_text(problem, report);
  EXPECT_NE(words.find("no assumption about the environment can make this possible"), std::string::npos) << words;
  // The weakenings leave out one of the robot's sentences, and are checked.
  ASSERT_FALSE(report.repairs.empty()) << words;
  for (const Repair& r : report.repairs) {
    EXPECT_EQ(r.kind, Repair::Kind::Weakening);
    EXPECT_TRUE(r.checked.ok());
    EXPECT_NE(repaired_text(text, r).find("# " + r.sentences.front()), std::string::npos);
  }
  EXPECT_NE(words.find("weaken your goals"), std::string::npos) << words;
}

TEST_F(Repairs, LtlmopsUnsynthCasesGetOnlyRepairsThatHold) {
  const std::string original = std::string(MNEMO_SHARED_DIR) + "/corpus/ltlmop/unsynth/unsynth_simple.spec";
  if (!std::filesystem::exists(original)) GTEST_SKIP() << "no shared corpus at " << original;
  int unrealizable = 0, repaired = 0, beyond = 0;
  std::filesystem::create_directories(path("cases"));
  for (const auto& c : testing::cut_unsynth_cases(original, path("cases"))) {
    SCOPED_TRACE(c.name);
    const Problem p = load_problem(c.path);
    const std::string text = read_text_file(c.path);
    const Explanation e = explain(p);
    const RepairReport report = find_repairs(p, e, text, reread_as_file(p));
    if (!report.attempted) continue;
    ++unrealizable;
    repaired += !report.repairs.empty();
    const Cause cause = e.classification.cause;
    const bool conflict = cause == Cause::SysInitUnsat || cause == Cause::SysSafetyUnsat ||
                          cause == Cause::SysSafetyUnsatLater || cause == Cause::SysInitVsSafety ||
                          cause == Cause::SysLivenessUnsat;
    EXPECT_EQ(report.assumptions_cannot_help, conflict) << cause_id(cause);
    beyond += report.assumptions_cannot_help;
    for (const Repair& r : report.repairs) {
      EXPECT_TRUE(r.checked.ok());
      EXPECT_EQ(r.kind == Repair::Kind::Weakening, report.assumptions_cannot_help || report.repairs.front().kind == Repair::Kind::Weakening);
      expect_checks_hold(repaired_text(text, r), p, r.kind == Repair::Kind::Assumption ? r.lines : std::vector<int>{});
    }
  }
  std::cout << unrealizable << " unrealizable cases, " << repaired << " repaired, " << beyond
            << " beyond any assumption\n";
  EXPECT_GT(unrealizable, 4);
  EXPECT_GT(repaired, 4);
  EXPECT_GT(beyond, 1);
}

// The specification without the requirements written on `line`.
Gr1Spec without_line(Gr1Spec spec, int line) {
  for (auto& part : spec.parts) std::erase_if(part, [&](const Requirement& r) { return r.where.line == line; });
  return spec;
}

TEST_F(Repairs, ExplicitEngineAgreesWithEveryCheck) {
  std::mt19937_64 rng(31);
  int unrealizable = 0, repaired = 0, shown = 0;
  for (int n = 0; n < 400 && repaired < 25; ++n) {
    const Gr1Spec spec = random_spec(rng, {2, 2, 2, 3});
    if (explicit_realizable(spec, InitSemantics::Standard)) continue;
    ++unrealizable;
    const std::string file = write("random.slugsin", write_slugsin(spec));
    const Problem p = load_problem(file);
    const std::string text = read_text_file(file);
    MiningOptions mining;
    mining.seconds = 5;
    const RepairReport report = find_repairs(p, explain(p), text, reread_as_file(p), {3, mining});
    repaired += !report.repairs.empty();
    for (const Repair& r : report.repairs) {
      ++shown;
      const Gr1Spec q = parse_slugsin(repaired_text(text, r), file);
      EXPECT_TRUE(explicit_realizable(q, InitSemantics::Standard)) << repaired_text(text, r);
      const Problem qp = problem_from_slugsin(q);
      const explicit_oracle::Tables tables(qp);
      const explicit_oracle::Game whole(qp, tables, std::vector<bool>(qp.sentences.size(), true));
      if (!r.checked.already_not_well_separated) {
        EXPECT_EQ(explicit_oracle::explicit_separation(whole), Separation::WellSeparated) << repaired_text(text, r);
      }
      if (r.kind == Repair::Kind::Weakening) continue;
      for (int line : r.lines)
        EXPECT_FALSE(explicit_realizable(without_line(q, line), InitSemantics::Standard))
            << "line " << line << " is not needed in\n" << repaired_text(text, r);
    }
  }
  std::cout << unrealizable << " unrealizable random specifications, " << repaired << " repaired, " << shown
            << " repairs checked\n";
  EXPECT_GT(repaired, 10);
}

}  // namespace
}  // namespace mnemo::analysis
