// A mined assumption (assumption_mining.hpp) said in the task's own language, and where in the file
// it goes, so that a repair is a sentence the user could have written:
//   structured English and the memory grammar   "If you were in kitchen then do not order."
//                                                "Infinitely often not order."
//   parser: ltl (LTLMoP's raw LTL)              "[](s.kitchen -> next(!e.order))", above the dashes
//   .slugsin                                    "| ! kitchen ! order'" under [ENV_TRANS]
// An English assumption goes after the task's last assumption sentence (else after its last
// sentence), an LTL one on the line before the line of dashes, a .slugsin one at the end of its
// section (a missing section is added at the end of the file). Every original line is kept: the
// repaired text is the original with lines inserted (or, for a weakening, one line commented out).
#pragma once

#include <string>
#include <vector>

#include "analysis/assumption_mining.hpp"
#include "analysis/problem.hpp"

namespace mnemo::analysis {

enum class TaskLanguage { English, Memory, Ltl, Slugsin };

// The language of the task in `text` (read from `path`): its extension and `parser:` option.
TaskLanguage task_language(const std::string& text, const std::string& path);
const char* language_name(TaskLanguage l);  // "structured English", ...

std::string assumption_sentence(const Problem& p, TaskLanguage l, const MinedAssumption& a);

// Lines to insert after original line `after` (1-based; 0: at the start), in this order.
struct Insertion {
  int after = 0;
  std::vector<std::string> lines;
  std::size_t headers = 0;  // leading lines that are no sentence (a blank line, a section header)
};
struct TextEdit {
  std::vector<Insertion> insertions;
  int comment_out = 0;  // an original line commented out (a weakening), 0: none
};

// Where the assumptions go and the lines that say them (a .slugsin section header included where
// the section is missing).
TextEdit place_assumptions(const Problem& p, TaskLanguage l, const std::string& text,
                           const std::vector<MinedAssumption>& assumptions);

// The text edited; `added` receives the line numbers, in the new text, of the inserted lines.
std::string edited_text(const std::string& text, const TextEdit& edit, std::vector<int>* added = nullptr);

// The task read again from a text as if it were the file at `path` (relative paths such as the
// region file resolve from its folder), with the same semantics as `like`. Throws InputError.
Problem problem_from_text(const std::string& text, const std::string& path, InitSemantics semantics);

}  // namespace mnemo::analysis
