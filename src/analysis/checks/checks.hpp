// Every check `mnemo check` runs, in the order it reports them (issue 19).
#pragma once

#include <vector>

#include "analysis/checks/finding.hpp"

namespace mnemo::analysis {

// The checks, each with its id and one line saying what it finds.
const std::vector<CheckInfo>& all_checks();

// Runs every check on `problem`; findings in check order, then by sentence.
std::vector<Finding> run_checks(const Problem& problem);

}  // namespace mnemo::analysis
