// `unreachable-region`: a region of the map that no run the task's safety allows ever enters.
//
// The states reachable from theta_e & theta_s under rho_e & rho_s (support.hpp), both players
// cooperating, so a region outside them is out of reach of every controller and every environment
// (the map's adjacency is part of rho_s; the robot's and the environment's sentences cut further).
// The finding names the sentences that cut the region off: a smallest set of the init and safety
// sentences that, with the background, still keeps it out of reach (deletion-based minimization, as
// the core of core.hpp: without any one of them it is reachable), located at the first of them that
// is not an initial condition. When the background alone keeps
// it out of reach (the map), the finding is at the task's RegionFile line. A region that one of
// those sentences forbids outright in every step ("Always not pharmacy") is left out: the user said so.
#pragma once

#include <string>
#include <vector>

#include "analysis/checks/finding.hpp"
#include "analysis/problem.hpp"

namespace mnemo::analysis {

inline constexpr const char* kUnreachableRegion = "unreachable-region";

// The regions no run reaches (the map's names, Problem::region_names, without the locatives; each
// piece of Problem::regions where the Problem has no names), forbidden or not.
std::vector<std::string> unreachable_regions(const Problem& problem);

std::vector<Finding> check_unreachable_region(const Problem& problem);

}  // namespace mnemo::analysis
