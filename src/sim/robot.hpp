// The simulated robot: a point moving at bounded speed over the map, the built-in pose and motion
// handler of the executor.
//
// goto_region(from, to) follows a MotionPlan (sim/motion_planner.hpp), at most speed * dt per call
// except for the crossing of the face itself, which is taken as one step: the robot is never left
// straddling a border, so every pose it stops at is strictly inside a region and every motion
// starts from one. A new target replans from where the robot is.
#pragma once

#include "exec/handlers.hpp"
#include "sim/geometry.hpp"
#include "sim/motion_planner.hpp"

namespace mnemo::sim {

class SimulatedRobot : public PoseHandler, public MotionHandler {
 public:
  SimulatedRobot(const MapGeometry& geometry, Pose start, double speed, double dt);

  Pose pose() const override { return pose_; }
  int region() const override { return region_; }
  bool goto_region(int from, int to) override;

  bool moving() const { return !plan_.waypoints.empty(); }
  double distance() const { return travelled_; }

 private:
  const MapGeometry& geo_;
  MotionPlanner planner_;
  Pose pose_;
  int region_;
  double speed_, dt_;
  MotionPlan plan_;
  std::size_t next_ = 0;  // index of the waypoint being driven to
  double travelled_ = 0;
};

}  // namespace mnemo::sim
