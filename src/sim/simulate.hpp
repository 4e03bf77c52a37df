// One run of a controller on the simulated robot: the run loop (exec/run.hpp) ticking at the
// scenario's rate over simulated time, the robot (sim/robot.hpp) moving over the map, the sensors
// from the scenario (sim/scenario.hpp), the runtime monitor (exec/monitor.hpp) on every committed
// step when a specification is given. Runs as fast as it can unless `realtime`; the run's records
// are kept by exec/run_recorder.hpp, as for every other run.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "automaton/controller.hpp"
#include "automaton/strategy.hpp"
#include "exec/execution_model.hpp"
#include "exec/monitor.hpp"
#include "exec/run.hpp"
#include "exec/run_recorder.hpp"
#include "gr1/spec.hpp"
#include "ltlmop/region_map.hpp"
#include "sim/places.hpp"
#include "sim/scenario.hpp"

namespace mnemo::sim {

struct SimulationOptions {
  std::optional<std::uint64_t> seed;      // replaces the scenario's seed
  std::optional<double> duration;         // replaces the scenario's duration (seconds)
  bool realtime = false;                  // sleep so that simulated time follows the wall clock
  const Gr1Spec* spec = nullptr;          // for the monitor and the goals; nullptr: neither
  // The user's names over the map's pieces (sim/places.hpp), for the scenario's region conditions
  // and the reports; nullptr: one place per proposition region of the map.
  const std::vector<Place>* places = nullptr;
};

// The records of a run are the execution path's (exec/run.hpp).
using mnemo::GoalReached;
using mnemo::PropositionChange;
using mnemo::TraceRow;

using mnemo::Commit;

// A simulated run's records (exec/run_recorder.hpp), with the user's names over the map's regions.
struct SimulationResult : RunRecord {
  std::vector<Place> places;
};

// Throws InputError for a scenario that does not fit the controller or the map (unknown names, no
// matching start state, a move between regions with no shared face); std::invalid_argument for a
// model or controller that do not fit each other.
SimulationResult simulate(Strategy& strategy, const ExecutionModel& model, const ltlmop::RegionMap& map,
                          Scenario scenario, const SimulationOptions& options = {});
// The same over an explicit controller's table.
SimulationResult simulate(const Controller& controller, const ExecutionModel& model, const ltlmop::RegionMap& map,
                          Scenario scenario, const SimulationOptions& options = {});

}  // namespace mnemo::sim
