// `trivial-controller`: a realizable task that the robot meets without doing anything, as LTLMoP's
// analysis says "the automaton is trivial".
//
// Two cases, for a realizable task only:
//   - the robot never has to move: the game with the system's moves restricted to standing still
//     (rho_s & /\ b' <-> b over the region bits; over every output for a task without regions) is
//     still realizable under the task's semantics, so a controller that never changes place wins;
//   - every goal holds from the start on: each system liveness holds on every transition both
//     safeties allow from every reachable state (game_support.hpp), so no goal asks anything of
//     the robot. (Holding in the initial states alone is no news: a goal such as "infinitely often
//     not cam_needs_food" holds at the start of a good task and is work later.)
// The finding is at the first goal sentence, or the whole file when there is none.
#pragma once

#include <vector>

#include "analysis/checks/finding.hpp"
#include "analysis/problem.hpp"

namespace mnemo::analysis {

inline constexpr const char* kTrivialController = "trivial-controller";

struct Triviality {
  bool realizable = false;
  bool never_moves = false;        // a standing-still controller wins
  bool goals_always_hold = false;  // there are goals, and all hold in every run the safety allows
};

Triviality triviality(const Problem& problem);

std::vector<Finding> check_trivial_controller(const Problem& problem);

}  // namespace mnemo::analysis
