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

#include <fstream>
#include <string>
#include <vector>

#include "exec/run.hpp"
#include "ltlmop/region_map.hpp"
#include "sim/places.hpp"
#include "sim/simulate.hpp"

namespace mnemo::sim {

// One trace line (with its newline) for one tick of a run over `map`, naming the user's places.
std::string trace_line(const TraceRow& row, const std::vector<std::string>& columns, const ltlmop::RegionMap& map,
                       const std::vector<Place>& places);

// The trace written as the run goes, one line a tick, flushed: for runs on a real robot, whose trace
// must be readable when the run is cut short. Throws InputError when the file cannot be written.
class TraceStream : public RunSink {
 public:
  TraceStream(const std::string& path, const ltlmop::RegionMap& map, std::vector<Place> places);
  void on_step(const Run& run, const RunStep& step) override;

 private:
  std::string path_;
  const ltlmop::RegionMap& map_;
  std::vector<Place> places_;
  std::ofstream out_;
};

std::string trace_jsonl(const SimulationResult& result, const ltlmop::RegionMap& map);
std::string summary_json(const SimulationResult& result, const ltlmop::RegionMap& map);
std::string summary_text(const SimulationResult& result, const ltlmop::RegionMap& map);

}  // namespace mnemo::sim
