// The robot ROBOT.json names, over the map the controller runs on (its pieces).
#pragma once

#include <memory>
#include <vector>

#include "robot/robot.hpp"
#include "robot/robot_config.hpp"
#include "sim/geometry.hpp"
#include "sim/places.hpp"

namespace mnemo::robot {

// `config` and `geometry` must outlive the robot. Throws InputError for a sim transport's scenario
// that does not fit the task, and for a ros1 robot when mnemo was built without roscpp.
std::unique_ptr<Robot> make_robot(const RobotConfig& config, const sim::MapGeometry& geometry, const ExecutionModel& model,
                                  const std::vector<sim::Place>& places);

// Whether this mnemo speaks ROS 1 natively (roscpp was found when it was built).
bool ros1_built();

}  // namespace mnemo::robot
