// Everything a run writes, into one folder: trace.jsonl, summary.json, map.svg, timeline.svg. Each
// file is written atomically (io/text_file.hpp), the folder created when missing.
#pragma once

#include <string>
#include <vector>

#include "decompose/decomposition.hpp"
#include "ltlmop/region_map.hpp"
#include "sim/simulate.hpp"

namespace mnemo::draw {

// Returns the paths written. Throws InputError when the folder cannot be created or written.
std::vector<std::string> write_simulation_outputs(const std::string& dir, const sim::SimulationResult& result,
                                                  const ltlmop::RegionMap& map);
// A run over d.pieces: the reports name the pieces by their labels, the map shows the original
// regions with the pieces over them (map_svg's decomposition form).
std::vector<std::string> write_simulation_outputs(const std::string& dir, const sim::SimulationResult& result,
                                                  const decompose::Decomposition& d);

}  // namespace mnemo::draw
