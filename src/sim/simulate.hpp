// One run of a controller on the simulated robot: the executor (exec/executor.hpp) ticking at the
// scenario's rate over simulated time, the robot (sim/robot.hpp) moving over the map, the sensors
// from the scenario (sim/scenario.hpp), the runtime monitor (exec/monitor.hpp) on every committed
// step when a specification is given. Runs as fast as it can unless `realtime`.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "automaton/controller.hpp"
#include "exec/execution_model.hpp"
#include "exec/monitor.hpp"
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

// One tick, as the trace shows it. `values` holds every proposition by controller column: the
// sensors as read this tick, the outputs of the current state.
struct TraceRow {
  double time = 0;
  Pose pose;
  int region = -1;         // where the robot is (RegionMap index)
  int state = -1;          // the current controller state
  int chosen = -1;         // the successor being executed toward (-1: none)
  int target_region = -1;
  std::vector<bool> values;
};

struct Commit {
  double time = 0;
  int from = -1, to = -1;
  // The two states have the same valuation: only the goal being pursued moved on. A controller whose
  // goals all hold where the robot stands commits one such step a tick, as LTLMoP's executor does.
  bool goal_only = false;
};

struct PropositionChange {  // of a memory proposition, or an action
  double time = 0;
  std::string name;
  bool value = false;
  Pose pose;
  int region = -1;  // where the robot was
};

struct GoalReached {
  double time = 0;
  int goal = -1;
  std::string text;
};

struct SimulationResult {
  std::vector<std::string> columns;     // the controller's variables
  ExecutionModel model;
  std::vector<Place> places;            // the user's names over the map's regions (pieces)
  std::vector<TraceRow> trace;
  std::vector<Commit> commits;
  std::vector<PropositionChange> memory_changes;  // in time order
  std::vector<PropositionChange> action_changes;
  std::vector<GoalReached> goals;                 // each time a system liveness becomes true
  std::size_t num_goals = 0;
  std::vector<Violation> violations;
  std::vector<std::string> warnings;              // e.g. readings no successor accepts
  int rechoices_during_motion = 0;  // choices replaced before their motion arrived
  std::uint64_t seed = 0;
  double duration = 0;              // simulated seconds
  double distance = 0;              // travelled, map units
  double wall_seconds = 0;
};

// Throws InputError for a scenario that does not fit the controller or the map (unknown names, no
// matching start state, a move between regions with no shared face).
SimulationResult simulate(const Controller& controller, const ExecutionModel& model, const ltlmop::RegionMap& map,
                          Scenario scenario, const SimulationOptions& options = {});

}  // namespace mnemo::sim
