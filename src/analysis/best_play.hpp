// The play `mnemo explain` tells: the robot tries its best and still loses (issue #22).
//
// A play in which the robot picks a poor move proves nothing, so at each step the robot takes,
// among the answers its safety allows after the environment's move, one that brings it closest to
// the goal it pursues: distance = the fewest steps to a state where the goal can be met in the
// relaxed game (the map, the memories' definitions and the environment's assumptions, without the
// user's prohibitions), the environment helping. It stands still only when no allowed answer is
// closer. The environment's move is the counterstrategy's (counterstrategy.hpp), or, for a liveness
// the robot cannot meet even with help (sys-liveness-unsat), the least input the assumptions allow
// with some answer (a passive environment). The robot's choice is a function of the state, so the
// play ends where a state comes back (a loop of the counterstrategy), at a dead end, or at
// max_steps (truncated).
//
// Each step says why the robot could not do better: for each closer region it could not enter (or,
// at a dead end, each region), the user's requirements that forbid the nearest version of that move
// (fewest requirements broken, then fewest outputs changed), each with the condition that
// triggered it, found by flipping one sensor or memory of the step: "order was sensed, so the robot
// stays where it is (line 40: ...)". As Mopsy (Raman and Kress-Gazit, "Explaining impossible
// high-level robot behaviors", IEEE T-RO 2013) lets the environment answer the user's best tries.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/counterstrategy.hpp"
#include "analysis/sentence_game.hpp"

namespace mnemo::analysis {

struct Citation {
  int sentence = -1;  // index into Problem::sentences
  std::string words;  // "pharmacy is forbidden by line 24: Always not pharmacy"
};

struct PlayStep {
  std::vector<bool> valuation;       // in spec variable order: the environment's move, the robot's answer
  int state = -1;                    // the counterstrategy's state (-1 in a passive run)
  std::vector<std::string> options;  // what the robot could choose: regions (tasks) or answers
  int goal = -1;                     // the goal pursued first in taking it (spec[SysLiveness] index)
  int distance = -1;                 // to that goal, in the relaxed game; -1: out of reach
  bool stands_still = false;         // the same region (tasks) or the same outputs as before
  std::vector<Citation> why;         // why it could not do better
};

struct BestPlay {
  bool passive = false;              // the environment passive (sys-liveness-unsat)
  int goal = -1;                     // the blamed goal: an index into spec[SysLiveness]; -1: none
  std::vector<Citation> start;       // the initial conditions that placed the robot
  bool no_start = false;             // the initial conditions leave the robot no start at all
  std::vector<PlayStep> steps;       // steps[0] is the start
  int loop_start = -1;               // the last step is steps[loop_start] again: the loop
  bool dead_end = false;             // after its last step the robot has no answer at all
  std::vector<bool> dead_end_move;   // the environment's move there (inputs; outputs as the last step)
  std::vector<Citation> dead_end_why;
  std::vector<int> unmet_goals;      // spec[SysLiveness] indices false on every edge of the loop
  bool truncated = false;
};

// goal: the blamed goal (Classification::goals), or -1 where none is blamed. Against a
// counterstrategy the robot takes the answer closest to it, and among those the one closest to the
// goal the state's rank "(i,j)" says the environment blocks from there (the layer's j), which it
// pursues alone where no goal is blamed; the passive run pursues `goal`. Needs the game with every
// sentence selected.
BestPlay best_play(SentenceGame& game, const Counterstrategy& counterstrategy, int goal,
                   std::size_t max_steps = 40);
BestPlay best_passive_run(SentenceGame& game, int goal, std::size_t max_steps = 40);

// What the play calls standing still, and its measure, for tests: the distance of a valuation to
// spec[SysLiveness][goal] (-1 for the implicit `true`) in the relaxed game.
int relaxed_distance(SentenceGame& game, int goal, const std::vector<bool>& valuation);

// Why the robot may not answer `move` after `here` (both in spec variable order), in the play's
// words, for `mnemo play`: each of the user's sentences whose safety the move breaks, with the
// condition that triggered it, as the told play cites them ("pharmacy is forbidden by line 24:
// Always not pharmacy"); `background` when the background (the map, valid region codes) or a
// memory proposition's definition forbids it too.
struct Refusal {
  bool background = false;
  std::vector<Citation> why;
};
Refusal refusal(SentenceGame& game, const std::vector<bool>& here, const std::vector<bool>& move);

// The goal a counterstrategy state's rank "(i,j)" says the environment blocks from there (an index
// into spec[SysLiveness]); `fallback` when the rank names none.
int blocked_goal(SentenceGame& game, const std::string& rank, int fallback);

}  // namespace mnemo::analysis
