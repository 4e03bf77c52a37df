// The completion propositions of a fast-slow run (english/fast_slow.hpp), sensed by the run itself.
//
// Where the robot is: the region its pose is in, on the completion columns beside the region
// variables (while it crosses a border and is in no region, the last region it was in). Whether an
// action has done what it was last told: its completion takes the commanded value once the command
// has held for the action's duration (FastSlowModel::action_seconds; 0 when unlisted: done at the
// next tick), so it only ever moves toward the command, as the specification assumes. Every other
// sensor is read from the robot's own handler.
#pragma once

#include <map>
#include <string>

#include "exec/execution_model.hpp"
#include "exec/handlers.hpp"

namespace mnemo {

class CompletionSensors : public SensorHandler {
 public:
  CompletionSensors(SensorHandler& inner, const PoseHandler& pose, const ExecutionModel& model);
  void set_time(double time) { time_ = time; }
  // The command just sent to `action` (at the time last set).
  void commanded(const std::string& action, bool value);
  bool read(const std::string& sensor) override;

 private:
  struct Action {
    std::string completion;
    double seconds = 0;
    bool command = false, done = false;
    double since = 0;  // when the command last changed
  };
  SensorHandler& inner_;
  const PoseHandler& pose_;
  std::map<std::string, Action> actions_;          // by action
  std::map<std::string, std::string> action_of_;   // completion -> action
  std::map<std::string, std::size_t> region_col_;  // completion -> place among the region variables
  bool on_bits_ = true;
  std::vector<int> region_of_code_;
  int last_region_ = -1;
  double time_ = 0;
};

}  // namespace mnemo
