// What a run did, kept step by step: the sink of the run loop (exec/run.hpp) that every face uses
// for the summary and the pictures, whatever drove the run (`simulate`, `run` on a robot, the
// studio's live run). It lives beside the run loop because it knows only the loop's records; a
// simulated run adds the user's places to them (sim::SimulationResult).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "exec/execution_model.hpp"
#include "exec/monitor.hpp"
#include "exec/run.hpp"

namespace mnemo {

struct Commit {
  double time = 0;
  int from = -1, to = -1;
  // The two states have the same valuation: only the goal being pursued moved on. A controller whose
  // goals all hold where the robot stands commits one such step a tick, as LTLMoP's executor does.
  bool goal_only = false;
};

struct RunRecord {
  std::vector<std::string> columns;     // the controller's variables
  ExecutionModel model;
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

// Keeps what a run did, step by step, the distance travelled included. The caller fills in what the
// run loop does not know: seed, duration, wall time (and a simulation's places).
class RunRecorder : public RunSink {
 public:
  void on_start(const Run& run, double time, const RunEvents& events) override;
  void on_step(const Run& run, const RunStep& step) override;
  void on_hold(const Run& run, double time, const std::string& reason) override;
  RunRecord result;

 private:
  void keep(const RunEvents& events);
  Pose last_pose_;  // where the distance's next segment starts
};

}  // namespace mnemo
