// `mnemo run --bag FILE`: a sink of the run loop (exec/run.hpp) that records each step in a ROS 1
// bag (robot/ros1_bag.hpp): the pose, the region, the chosen target region and every proposition.
#pragma once

#include <memory>
#include <string>

#include "exec/run.hpp"

namespace mnemo::robot {

// Throws InputError when this mnemo was built without ROS 1 or the file cannot be written.
std::unique_ptr<RunSink> make_bag_sink(const std::string& path);

}  // namespace mnemo::robot
