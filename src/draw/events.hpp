// The events both pictures mark: the moments a memory proposition changes, lettered in order
// (A, B, C ... as in the paper's Fig. 4), changes in the same tick sharing one letter.
#pragma once

#include <string>
#include <vector>

#include "sim/simulate.hpp"

namespace mnemo::draw {

struct LabelledEvent {
  std::string letter;
  double time = 0;
  Pose pose;
  std::vector<sim::PropositionChange> changes;
  std::string caption() const;  // "m_truck set, m_check_in reset"
};

std::vector<LabelledEvent> memory_events(const sim::SimulationResult& result);

}  // namespace mnemo::draw
