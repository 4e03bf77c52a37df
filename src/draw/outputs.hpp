// Everything a run writes, into one folder: trace.jsonl, summary.json, map.svg, timeline.svg. Each
// file is written atomically (io/text_file.hpp), the folder created when missing.
#pragma once

#include <string>
#include <vector>

#include "ltlmop/region_map.hpp"
#include "sim/simulate.hpp"

namespace mnemo::draw {

// Returns the paths written. Throws InputError when the folder cannot be created or written.
std::vector<std::string> write_simulation_outputs(const std::string& dir, const sim::SimulationResult& result,
                                                  const ltlmop::RegionMap& map);

}  // namespace mnemo::draw
