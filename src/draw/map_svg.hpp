// The map with the robot's trajectory, as the paper's Fig. 4: regions in the file's colours with
// their names, obstacles hatched, the path split at every memory event, consecutive pieces drawn
// differently (solid, dashed, alternately, each in its own colour), the events marked A, B, C ...
// and explained in a legend below the map.
#pragma once

#include <string>

#include "ltlmop/region_map.hpp"
#include "sim/simulate.hpp"

namespace mnemo::draw {

std::string map_svg(const ltlmop::RegionMap& map, const sim::SimulationResult& result);

}  // namespace mnemo::draw
