// A robot without ROS: the executor's four handlers as JSON lines (robot/line_channel.hpp), one
// request a line from mnemo, one answer a line from the robot, over TCP or a child process's
// standard input and output. The protocol (docs/robots.md) is small enough for a twenty-line script
// (examples/robots/point_robot.py):
//
//   {"op": "read", "sensor": S, "t": T}           -> {"value": true|false}
//   {"op": "set", "action": A, "value": V, "t": T} -> {}
//   {"op": "pose", "t": T}                         -> {"x": X, "y": Y}    (the robot's frame)
//   {"op": "goto", "x": X, "y": Y, "dt": D, "t": T} -> {}   drive toward (X, Y) for D seconds
//   {"op": "stop", "t": T}                         -> {}
//
// T is the run time. Any answer may carry "error": a text mnemo logs. The goto points are the
// waypoints of sim::MotionPlanner through the calibration (out through the face the regions share,
// the last one well inside the target); arrival is the pose being in the target region. A robot
// that does not answer within timeout_s, or closes the link, holds the run; over TCP mnemo connects
// again with back-off, a child process that has exited is not restarted.
#pragma once

#include <map>
#include <memory>

#include "robot/line_channel.hpp"
#include "robot/robot.hpp"
#include "robot/robot_config.hpp"
#include "sim/geometry.hpp"
#include "sim/motion_planner.hpp"

namespace mnemo::robot {

class JsonlRobot : public Robot {
 public:
  // Starts the child or connects (a failure to connect is retried by hold()). Throws InputError at
  // "command" when the program cannot be started.
  JsonlRobot(const RobotConfig& config, const sim::MapGeometry& geometry);

  std::optional<std::string> wait_ready(double seconds) override;
  void before_tick(double time) override { time_ = time; }
  std::optional<std::string> hold(double time) override;
  void stop() override;
  void shutdown() override;
  std::vector<std::string> take_log() override { return std::exchange(log_, {}); }

  bool read(const std::string& sensor) override;
  void set(const std::string& action, bool value) override;
  Pose pose() const override { return map_pose_; }
  int region() const override { return region_; }
  bool goto_region(int from, int to) override;

 private:
  std::optional<nlohmann::json> ask(nlohmann::json request);
  bool fetch_pose();
  void reconnect();

  const RobotConfig& config_;
  const sim::MapGeometry& geo_;
  sim::MotionPlanner planner_;
  Affine2 to_map_;
  std::unique_ptr<LineChannel> channel_;
  std::string down_;  // why the link is down ("" when up)
  double time_ = 0, retry_at_ = 0, backoff_ = 0;
  std::map<std::string, bool> actions_;
  bool actions_stale_ = false;  // to be said again on a new link
  Pose map_pose_;
  bool have_pose_ = false;
  int region_ = -1;
  std::vector<std::string> log_;

  int from_ = -1, to_ = -1;
  std::vector<Pose> waypoints_;
  std::size_t next_ = 0;
  bool moving_ = false;
};

}  // namespace mnemo::robot
