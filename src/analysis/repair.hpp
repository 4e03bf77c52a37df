// `mnemo explain --fix`: repairs for an unrealizable task, best first, each in the task's own
// language and checked before it is shown (issue #31).
//
// First, environment assumptions mined from the counterstrategy (assumption_mining.hpp): safeties,
// then livenesses, the weakest first. Where no assumption can help, because the robot's own
// sentences conflict (the causes sys-init-unsat, sys-safety-unsat, sys-safety-unsat-later,
// sys-init-vs-safety and sys-liveness-unsat hold whatever the environment does), or where the search
// found none, weakenings of the user's goals: a sentence of the core left out, said as such.
//
// Every repair is checked on the repaired text itself, read again as the file it would be
// (repair_sentences.hpp), as Maoz, Ringert and Shalom's Spectra repair ("Symbolic repair for GR(1)
// specifications", ICSE 2019) requires of its results: the repaired task is realizable; it is well
// separated (the not-well-separated check of `mnemo check` finds nothing, or, where the task already
// was not, the added sentences are not among the assumptions to blame): an assumption the robot can
// force the environment to break is no repair; and each added assumption is needed (without any one
// of them the task is unrealizable again). A candidate failing a check is not shown.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/explain.hpp"
#include "analysis/repair_sentences.hpp"

namespace mnemo::analysis {

struct RepairCheck {
  bool realizable = false;
  bool well_separated = false;
  bool already_not_well_separated = false;  // the task was not well separated before the repair
  bool each_needed = false;                 // vacuous (true) for a weakening
  bool ok() const { return realizable && well_separated && each_needed; }
};

struct Repair {
  enum class Kind { Assumption, Weakening };
  Kind kind = Kind::Assumption;
  std::vector<MinedAssumption> assumptions;  // Assumption: what was added
  std::vector<std::string> sentences;        // the added sentences, or the one left out
  std::vector<int> lines;                    // their lines in the repaired text / the line left out
  int removed_sentence = -1;                 // Weakening: index into Problem::sentences
  double forbidden = 0;                      // share of the environment's moves the safeties forbid
  TextEdit edit;
  RepairCheck checked;
};

struct RepairOptions {
  std::size_t max_repairs = 3;  // weakenings shown (the assumptions: MiningOptions)
  MiningOptions mining;
};

struct RepairReport {
  bool attempted = false;                 // the task is unrealizable (system side)
  bool assumptions_cannot_help = false;   // the robot's own sentences conflict (see above)
  bool mining_timed_out = false;
  TaskLanguage language = TaskLanguage::English;
  std::vector<Repair> repairs;            // checked, best first
  int refused = 0;                        // candidates that failed a check
  long games = 0;
  double seconds = 0;
};

// How a repaired text is read back into a Problem (throws InputError): the CLI reads it as the file
// problem.file would be (problem_from_text), the studio with the map it is editing.
using RereadTask = std::function<Problem(const std::string& text)>;
RereadTask reread_as_file(const Problem& problem);

// `text` is the task's file as read from problem.file.
RepairReport find_repairs(const Problem& problem, const Explanation& e, const std::string& text,
                          const RereadTask& reread, const RepairOptions& options = {});

// The task's text with the repair applied (every original line kept).
std::string repaired_text(const std::string& text, const Repair& r);

// "REPAIRS: ..." for people; the JSON array of `mnemo explain --json --fix`'s "repairs".
std::string repairs_text(const Problem& problem, const RepairReport& report);
nlohmann::json repairs_json(const Problem& problem, const RepairReport& report);

}  // namespace mnemo::analysis
