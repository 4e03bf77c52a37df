// `memory-never-set`: a memory proposition of the grammar with implicit memory (Raman, Xu and
// Kress-Gazit 2012) that no run the task's safety allows ever sets, so the part of its sentence
// that waits for it ("after you have sensed ...", "once you have visited ...") can never start.
//
// The memory's variable is false in every state reachable from theta_e & theta_s under
// rho_e & rho_s (support.hpp: the environment and the robot both keeping their safety). The finding
// is at the sentence that made the memory, which vacuous-requirement then leaves to this check.
#pragma once

#include <vector>

#include "analysis/checks/finding.hpp"
#include "analysis/problem.hpp"

namespace mnemo::analysis {

inline constexpr const char* kMemoryNeverSet = "memory-never-set";

// The variables of problem.memories that are false in every reachable state, in memory order.
std::vector<int> memories_never_set(const Problem& problem);

std::vector<Finding> check_memory_never_set(const Problem& problem);

}  // namespace mnemo::analysis
