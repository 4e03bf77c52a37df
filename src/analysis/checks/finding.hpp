// What `mnemo check` reports: findings about a task that may be realizable and still wrong.
//
// Each check (one file in this folder, as Spot keeps one algorithm a header) looks at a Problem
// and returns findings. A finding is a warning at the user's sentence it is about, with the check's
// id ("not-well-separated", "vacuous-requirement", ...) and notes saying why and what to do. The id
// lives in Finding::check alone: the command line adds it when it renders the finding through the
// one diagnostics path as
//   file:line:col: warning: <what> [<check-id>]
// and `--json` writes it as a field of its own beside the message.
#pragma once

#include <string>
#include <vector>

#include "analysis/problem.hpp"
#include "diag/diagnostic.hpp"

namespace mnemo::analysis {

struct Finding {
  std::string check;      // the check's id, printed in brackets after the message by the face
  Diagnostic diagnostic;  // severity Warning (or Note); where = the sentence; notes = why, what to do
  std::vector<int> sentences;  // the Problem's sentences involved (a core, the vacuous one, ...)
};

// A check: the findings it has about `problem` (empty when it finds nothing). Checks throw only
// InputError, and only for input the Problem's loader already accepted (never, in practice).
using Check = std::vector<Finding> (*)(const Problem& problem);

struct CheckInfo {
  const char* id;
  const char* summary;  // one line, for `mnemo check --help` and the docs
  Check run;
};

}  // namespace mnemo::analysis
