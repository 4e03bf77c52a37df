// A run on a robot: what every face that drives one (`mnemo run`, the studio's live runs) does
// beyond the one run loop (exec/run.hpp), so that the robot loop is written once.
//
// - The set-up: a sim robot's scenario decides the rate, the duration, the initial actions and
//   where a start error points; any other robot runs at ROBOT.json's rate until stopped, from
//   wherever its pose is (the executor finds the controller state of that region and those readings).
// - Waiting: the link, a first pose and a reading of every sensor within one bound
//   (max(5 s, 5 timeout_s)), in short slices so that a stop request is seen and the face can say
//   what is still missing.
// - Driving: drive() with the robot's before_tick and hold first and the face's own hold (a pause)
//   after them; a hold of the face's also stops the robot (robot.stop(): zero Twist, goal
//   cancelled), as the robot's own holds halt it through the executor. The transport's log goes
//   to the face before each sink hears of a step, a hold or the end. However the drive ends, by
//   time, by the stop flag or by an exception, the robot is shut down (stopped, every action at its
//   safe value) before drive_robot returns or rethrows.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "exec/run.hpp"
#include "robot/robot.hpp"
#include "robot/robot_config.hpp"

namespace mnemo::robot {

struct RobotRunSetup {
  double rate = 20;      // ticks a second of run time
  double duration = 0;   // seconds of run time; 0: until stopped
  SourceLocation start_where;  // where an error about the start points
};

// Reads the set-up off the robot; for a sim robot, puts its scenario's initial actions into `model`
// (before the Run is built from it).
RobotRunSetup robot_run_setup(const RobotConfig& config, Robot& robot, ExecutionModel& model);

// The one bound on waiting for a robot to be ready, in wall seconds.
double ready_seconds(const RobotConfig& config);

// Waits up to ready_seconds(config); `waiting` hears what is missing whenever it changes. Returns
// what is still missing at the bound, or nullopt when the robot is ready or `stop` was set (the
// caller tells the two apart by `stop`).
std::optional<std::string> wait_for_robot(Robot& robot, const RobotConfig& config, const std::atomic<bool>* stop,
                                          const std::function<void(const std::string& missing)>& waiting = {});

// drive() on the robot, as said above. `options.before_tick` and `options.hold` are the face's
// (may be empty); `log` gets each line of the transport's log.
DriveEnd drive_robot(Run& run, Robot& robot, const SourceLocation& start_where, DriveOptions options,
                     const std::function<void(const std::string& line)>& log);

}  // namespace mnemo::robot
