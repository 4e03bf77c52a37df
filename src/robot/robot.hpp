// A robot `mnemo run` drives: the executor's four handlers (exec/handlers.hpp) over one transport,
// with what a real robot needs beyond them: waiting for the link, a reason to hold the run (a stale
// pose or sensor, a lost link, a pose outside every region), stopping, and the safe shutdown.
//
// The transports are topic_robot.hpp (a ROS robot, through rosbridge v2 or as a native ROS 1 node),
// jsonl_robot.hpp (JSON lines over TCP or a child process) and sim_robot.hpp (the built-in
// simulator); make_robot() picks one from ROBOT.json.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exec/executor.hpp"
#include "exec/handlers.hpp"

namespace mnemo::robot {

class Robot : public SensorHandler, public ActuatorHandler, public PoseHandler, public MotionHandler {
 public:
  // Waits up to `seconds` for the link and a first pose and reading of every sensor; returns what is
  // still missing, or nullopt when the robot is ready.
  virtual std::optional<std::string> wait_ready(double seconds) = 0;
  // Before each tick, with the run time (the simulator's sensors and clock follow it).
  virtual void before_tick(double /*time*/) {}
  // A reason not to tick now, or nullopt.
  virtual std::optional<std::string> hold(double time) = 0;
  // Stops the robot where it is (zero velocity, navigation goal withdrawn) as far as the link allows.
  virtual void stop() = 0;
  // stop(), then every action to its safe value: the end of every run, however it ends.
  virtual void shutdown() = 0;
  // What the transport has to tell the user (malformed messages, lost links), oldest first.
  virtual std::vector<std::string> take_log() { return {}; }

  RobotHandlers handlers() { return {*this, *this, *this, *this}; }
};

}  // namespace mnemo::robot
