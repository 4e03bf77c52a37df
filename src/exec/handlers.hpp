// The executor's view of a robot: the four kinds of handler LTLMoP's executor talks to.
//
// The executor never touches the world directly; it reads sensors, sets actuators, asks where the
// robot is and asks it to drive one step toward a region, always through these interfaces. The
// simulator (sim/robot.hpp, sim/scenario.hpp) is the built-in implementation; a real robot stands in
// by implementing the same four.
#pragma once

#include <string>

namespace mnemo {

struct Pose {
  double x = 0, y = 0;
};

// Reads one sensor proposition (a controller input) now.
class SensorHandler {
 public:
  virtual ~SensorHandler() = default;
  virtual bool read(const std::string& sensor) = 0;
};

// Drives one output proposition (an action; customs and memory propositions are internal and are
// not sent here).
class ActuatorHandler {
 public:
  virtual ~ActuatorHandler() = default;
  virtual void set(const std::string& action, bool value) = 0;
};

class PoseHandler {
 public:
  virtual ~PoseHandler() = default;
  virtual Pose pose() const = 0;
  // The region (index into the RegionMap) the robot is in, or -1 when it is in none.
  virtual int region() const = 0;
};

// LTLMoP's gotoRegion: one control step of motion from region `from` toward region `to` (indices
// into the RegionMap). Returns true once the robot has arrived in `to`; with from == to it stops the
// robot and returns true at once.
class MotionHandler {
 public:
  virtual ~MotionHandler() = default;
  virtual bool goto_region(int from, int to) = 0;
};

}  // namespace mnemo
