// A short play of a counterstrategy told in sentences, so the user sees how the robot loses:
//   "the robot starts in deck; the environment senses person; the robot may go to kitchen or stay
//    in deck, and goes to kitchen; ... from here the play repeats for ever and the robot never
//    achieves 'visit porch'".
// The play follows each state's first successor (the environment's strategy fixes the inputs; the
// system's answers are all listed as what it may do), until a dead end (the robot has no move that
// keeps its safety) or a state seen before (a loop the environment keeps it in). Places are region
// names, decoded from the bits, for LTLMoP tasks.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "analysis/problem.hpp"
#include "automaton/controller.hpp"

namespace mnemo::analysis {

// goal_texts[j]: the words of system goal j (the `j` of a state's rank "(i,j)"); dead_end_moves:
// the environment's move at a dead end (Counterstrategy::dead_end_moves), to tell it too.
std::vector<std::string> tell_play(const Problem& problem, const Controller& counterstrategy,
                                   const std::vector<std::string>& goal_texts,
                                   const std::map<int, std::vector<bool>>& dead_end_moves = {},
                                   std::size_t max_steps = 10);

}  // namespace mnemo::analysis
