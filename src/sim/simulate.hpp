// One run of a controller on the simulated robot: the run loop (exec/run.hpp) ticking at the
// scenario's rate over simulated time, the robot (sim/robot.hpp) moving over the map, the sensors
// from the scenario (sim/scenario.hpp), the runtime monitor (exec/monitor.hpp) on every committed
// step when a specification is given. Runs as fast as it can unless `realtime`. RunRecorder is the
// sink that keeps a run's records for the summary and the pictures, whatever drove the run.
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

struct Commit {
  double time = 0;
  int from = -1, to = -1;
  // The two states have the same valuation: only the goal being pursued moved on. A controller whose
  // goals all hold where the robot stands commits one such step a tick, as LTLMoP's executor does.
  bool goal_only = false;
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
  // Travelled, map units: the length of the path through the poses the run loop saw (at the start,
  // then each tick's row), so that every robot has it and `simulate` and `run` agree. The simulated
  // robot's own odometer is a little longer: it counts the corners turned within a tick (0.19% on
  // the restaurant's story), which no sampled pose of a real robot shows either.
  double distance = 0;
  double wall_seconds = 0;
};

// Keeps what a run did, step by step, as a SimulationResult, the distance travelled included. The
// caller fills in what the run loop does not know: places, seed, duration, wall time.
class RunRecorder : public RunSink {
 public:
  void on_start(const Run& run, double time, const RunEvents& events) override;
  void on_step(const Run& run, const RunStep& step) override;
  void on_hold(const Run& run, double time, const std::string& reason) override;
  SimulationResult result;

 private:
  void keep(const RunEvents& events);
  Pose last_pose_;  // where the distance's next segment starts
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
