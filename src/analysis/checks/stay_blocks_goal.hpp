// stay-blocks-goal: a stay-there condition that keeps a goal from being reached.
//
// The memory grammar adds, for a memory set by a sensor, a stay-there condition (english/memory.hpp,
// the paper's Section V): the step in which the memory turns true is motionless. With some sensor
// pattern the assumptions allow (the sensor turning on again and again, or two such memories taking
// turns) the environment can then hold the robot in place for ever. Decided on the games with and
// without the stay requirements (rho_s with them, and with their conjunction left out): the task
// is realizable without them and not with them. The goals blamed are those the game with the stays
// and that goal alone cannot reach; the stays blamed are those whose removal alone makes the task
// realizable (all of them when none does alone). The warning is at the sentence that made the
// memory. The restaurant without its kitchen assumption is the example (explain tells its play).
#pragma once

#include <vector>

#include "analysis/checks/finding.hpp"

namespace mnemo::analysis {

inline constexpr const char* kStayBlocksGoal = "stay-blocks-goal";

std::vector<Finding> check_stay_blocks_goal(const Problem& problem);

}  // namespace mnemo::analysis
