// A ROS robot over a topic link (robot/topic_link.hpp: rosbridge v2, or a native ROS 1 node): the
// executor's four handlers as ROBOT.json maps them (robot/robot_config.hpp). The mapping is the same
// whatever the link: the messages come and go as JSON.
//
// - Sensors: the latest message of each sensor topic, its `field` compared as configured. A message
//   of the wrong shape (no such field, a wrong type) is logged and ignored: the sensor keeps its last
//   good value and goes stale when no good message comes for timeout_s.
// - Actions: published on every change and again after a reconnection (or sent as a service call).
// - Pose: PoseWithCovarianceStamped, PoseStamped or Odometry, through the inverse calibration into
//   map coordinates; the region is the map piece containing it (sim::MapGeometry::locate).
// - Motion: the waypoints of sim::MotionPlanner (out through the face the two regions share),
//   either sent one at a time as Nav2 goals (PoseStamped on goal_topic), the last one a point well
//   inside the target region, or steered along by mnemo as geometry_msgs/Twist on cmd_vel for a
//   differential drive (turn toward the waypoint, drive while facing it, within the speed limits).
//   Arrival is the pose being in the target region. Stopping: a zero Twist, or the Nav2 goal
//   cancelled by calling the action's cancel service (action_msgs/srv/CancelGoal with a zero goal
//   id and stamp: every goal), or, with no cancel service, a goal at the robot's own pose. Over
//   ROS 1: the goals go to move_base's action (actionlib; a goal the action reports succeeded counts
//   as reached, one it aborts is sent again) or as PoseStamped on a goal topic, withdrawn on the
//   action's cancel topic (an empty actionlib_msgs/GoalID: every goal).
#pragma once

#include <map>
#include <memory>

#include "robot/robot.hpp"
#include "robot/robot_config.hpp"
#include "robot/topic_link.hpp"
#include "sim/geometry.hpp"
#include "sim/motion_planner.hpp"

namespace mnemo::robot {

class TopicRobot : public Robot {
 public:
  TopicRobot(const RobotConfig& config, const sim::MapGeometry& geometry, std::unique_ptr<TopicLink> link);

  std::optional<std::string> wait_ready(double seconds) override;
  std::optional<std::string> hold(double time) override;
  void stop() override;
  void shutdown() override;
  std::vector<std::string> take_log() override;

  bool read(const std::string& sensor) override;
  void set(const std::string& action, bool value) override;
  Pose pose() const override;
  int region() const override;
  bool goto_region(int from, int to) override;

 private:
  struct SensorState {
    const SensorTopic* spec = nullptr;
    bool value = false, seen = false;
    std::uint64_t seq = 0;
    Clock::time_point good{};
    bool complained = false;
  };
  struct RobotPose {
    Pose map;            // map coordinates
    Pose robot;          // the robot's frame
    double yaw = 0;      // in the robot's frame
    Clock::time_point arrived{};
  };
  void update_pose() const;
  void update_sensor(SensorState& s);
  void send_action(const ActionTopic& a, bool value);
  void send_goal(Pose map_point, Pose map_from);
  void publish_twist(double linear, double angular);
  bool ros1_cancel_topic() const;
  std::optional<std::string> stale(Clock::time_point now);

  const RobotConfig& config_;
  const sim::MapGeometry& geo_;
  sim::MotionPlanner planner_;
  Affine2 to_map_;
  std::unique_ptr<TopicLink> link_;
  std::map<std::string, SensorState> sensors_;
  std::map<std::string, bool> actions_;  // the values set so far
  std::uint64_t actions_sent_on_ = 0;    // the connection they were last sent on

  mutable std::optional<RobotPose> pose_;
  mutable std::uint64_t pose_seq_ = 0;
  mutable int region_ = -1;
  mutable std::vector<std::string> log_;

  // The motion under way.
  int from_ = -1, to_ = -1;
  std::vector<Pose> waypoints_;  // map coordinates, the first not yet reached at `next_`
  std::size_t next_ = 0;
  std::uint64_t goal_sent_on_ = 0;  // connection of the goal last sent (0: none)
  std::size_t goal_sent_ = SIZE_MAX;
  std::uint64_t goal_id_ = 0;       // the action's goal of waypoint goal_sent_
  Clock::time_point goal_sent_at_{};
  bool moving_ = false;             // a command that moves the robot is in force
};

}  // namespace mnemo::robot
