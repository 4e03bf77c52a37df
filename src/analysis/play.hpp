// A best-effort play (best_play.hpp) told in sentences, so the user sees how the robot loses:
//   "the environment senses truck; the robot may go to entrance or check_in_desk and goes to
//    check_in_desk (3 steps from its goal) ... order was sensed, so the robot stays where it is
//    (line 40: After each time you have sensed order, go to kitchen) ... from here the play repeats
//    for ever and the robot never achieves 'After the first time you have sensed truck, go to
//    loading_dock' (line 36)".
// Places are region names, decoded from the bits, for LTLMoP tasks; outputs for .slugsin.
#pragma once

#include <string>
#include <vector>

#include "analysis/best_play.hpp"
#include "analysis/problem.hpp"

namespace mnemo::analysis {

std::vector<std::string> tell_play(const Problem& problem, const BestPlay& play);

// The goal the story names: the pursued one if the loop never meets it, else the first unmet one
// (an index into spec[SysLiveness]); -1 when the play has no loop or every goal is met.
int named_goal(const BestPlay& play);

}  // namespace mnemo::analysis
