// The run over time, as the paper's Figs. 1-3: one row per sensor, action, memory proposition,
// custom proposition and visited place (the user's names: a region,
// `others` or a locative, over its pieces), high while the proposition is true (sensors as read, the
// others as the current state has them, regions where the robot physically is); memory events are
// marked by vertical lines with the map's letters, so a pulse, the memory rising and the arrival
// can be read off side by side. Pulses shorter than a pixel are widened to stay visible.
#pragma once

#include <string>

#include "ltlmop/region_map.hpp"
#include "sim/simulate.hpp"

namespace mnemo::draw {

std::string timeline_svg(const sim::SimulationResult& result, const ltlmop::RegionMap& map);

}  // namespace mnemo::draw
