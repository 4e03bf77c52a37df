// What a run wrote down, as text: the trace (JSON lines, one a tick) and the summary (one JSON
// object; also a few lines for a terminal).
//
// Trace line: {"t", "x", "y", "region", "in", "state", "chosen", "target", "props": {name: bool, ...}}
// with `region` the piece's label ("r1", "between r1 and r2", "others 2"), `in` the user's names
// holding there (result.places), the sensors as read that tick and the outputs of the current
// state. Summary: the goals reached, each memory proposition's set and reset times, the actions'
// switching times, the arrivals in pieces, per user name its arrivals and seconds inside
// (`places`), the monitor's violations, warnings and run figures: among them the steps committed
// (`commits`) and how many of those changed no proposition, only the goal pursued
// (`commits_goal_only`).
#pragma once

#include <string>

#include "ltlmop/region_map.hpp"
#include "sim/simulate.hpp"

namespace mnemo::sim {

std::string trace_jsonl(const SimulationResult& result, const ltlmop::RegionMap& map);
std::string summary_json(const SimulationResult& result, const ltlmop::RegionMap& map);
std::string summary_text(const SimulationResult& result, const ltlmop::RegionMap& map);

}  // namespace mnemo::sim
