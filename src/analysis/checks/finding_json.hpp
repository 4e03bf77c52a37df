// A finding as JSON, the fields `mnemo check --json` writes (and a tool such as the studio reads):
// {"check", "severity", "file", "line", "column", "message", "notes", "sentences": [{"sentence",
// "file", "line", "column", "text"}]}; the id is the "check" field, not in the message.
#pragma once

#include <nlohmann/json.hpp>

#include "analysis/checks/finding.hpp"

namespace mnemo::analysis {

nlohmann::json finding_json(const Problem& problem, const Finding& finding);

}  // namespace mnemo::analysis
