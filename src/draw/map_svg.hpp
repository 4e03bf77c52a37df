// The map with the robot's trajectory, as the paper's Fig. 4: regions in the file's colours with
// their names, obstacles hatched, the path split at every memory event, consecutive pieces drawn
// differently (solid, dashed, alternately, each in its own colour), the events marked A, B, C ...
// and explained in a legend below the map.
#pragma once

#include <string>
#include <vector>

#include "decompose/decomposition.hpp"
#include "ltlmop/region_map.hpp"
#include "sim/simulate.hpp"

namespace mnemo::draw {

// A map without pieces (the run's regions are the map's).
std::string map_svg(const ltlmop::RegionMap& map, const sim::SimulationResult& result);
// A run over a decomposed map (decompose/decomposition.hpp): the original regions in the file's
// colours with their names, the pieces the robot ran on faintly on top (thin dashed outlines; a
// piece is labelled, small and faint, only when its label differs from the regions' names and it
// is large enough), each locative's area (near / within / between: the union of its pieces)
// outlined in purple with its text, then the trajectory and the events as above.
std::string map_svg(const decompose::Decomposition& d, const sim::SimulationResult& result);

// Several runs over one map (no pieces), each path in its own colour, a dot where it ended, and a
// legend line per run: the picture of docs/strategies.md (the standard and the eager strategy).
struct LabelledRun {
  std::string label;
  const sim::SimulationResult* result = nullptr;
};
std::string paths_svg(const ltlmop::RegionMap& map, const std::vector<LabelledRun>& runs);

}  // namespace mnemo::draw
