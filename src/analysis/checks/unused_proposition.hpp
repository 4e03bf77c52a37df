// `unused-proposition`: a sensor no sentence reads, an action no sentence requires or forbids (and
// a custom proposition or a .slugsin input or output no requirement mentions).
//
// A proposition of the vocabulary whose variable occurs in none of the user's requirements (those
// with a sentence, Requirement::origin >= 0; the background, such as the map's topology, does not
// count). Purely syntactic: a sentence that mentions it counts even where it changes nothing (that
// is for vacuous-requirement). The finding is at the line that declares it.
#pragma once

#include <vector>

#include "analysis/checks/finding.hpp"
#include "analysis/problem.hpp"

namespace mnemo::analysis {

inline constexpr const char* kUnusedProposition = "unused-proposition";

// The variables of the declared propositions that no user requirement mentions, in declaration order.
std::vector<int> unused_propositions(const Problem& problem);

std::vector<Finding> check_unused_proposition(const Problem& problem);

}  // namespace mnemo::analysis
