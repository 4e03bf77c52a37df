// `losing-initial-states`: initial states the task allows (theta_e & theta_s) from which the robot
// loses, as slugs' --analyzeInitialPositions reports them, when others of them are winning.
//
// The states of theta_e & theta_s outside the system's winning region Z of the GR(1) game
// (synth/gr1_fixpoint.hpp). Under the standard semantics the controller picks its start among the
// allowed ones and avoids these; under the robotics semantics (LTLMoP's) every allowed start must
// win, so they make the task unrealizable. When every allowed start loses, the unrealizability
// report says all there is and this check is silent. The finding is at the first initial-condition
// sentence, with one losing start in places and sensors.
#pragma once

#include <optional>
#include <vector>

#include "analysis/checks/finding.hpp"
#include "analysis/problem.hpp"

namespace mnemo::analysis {

inline constexpr const char* kLosingInitialStates = "losing-initial-states";

struct LosingStarts {
  double allowed = 0;  // states of theta_e & theta_s (over every variable)
  double losing = 0;   // of them, outside the winning region
  std::optional<std::vector<bool>> example;  // one losing start, when there is one
};

LosingStarts losing_starts(const Problem& problem);

std::vector<Finding> check_losing_initial_states(const Problem& problem);

}  // namespace mnemo::analysis
