// mnemo as a node of a ROS 1 graph (roscpp; built only when the Debian packages are found): the
// TopicLink a ROS robot runs over (robot/topic_robot.hpp), without rosbridge in between.
//
// - Subscriptions take any message type (topic_tools::ShapeShifter) and give it as rosbridge's JSON
//   (robot/ros1_message_json.hpp), so a sensor maps by the same rules over both links; a message of
//   another type than ROBOT.json says is logged and ignored.
// - Publishing is typed: std_msgs/Bool (actions, latched: a node that starts later hears the value),
//   geometry_msgs/PoseStamped (goals), geometry_msgs/Twist (cmd_vel), actionlib_msgs/GoalID (cancel).
//   Services are std_srvs/SetBool, called on a thread of their own so that the run never waits.
// - Navigation: move_base's action through actionlib's SimpleActionClient (a goal replaces the one
//   before; its state; cancel every goal).
// - The master is watched (a call every 0.2 s): while it is unreachable the link is down (the run
//   holds, although the node's own connections still carry messages); when it is back, maybe a new
//   master knowing nothing, every publication and subscription is registered with it again (roscpp
//   does not do so by itself) and the link is up again, one connection more.
// - Nothing waits for the master: the node starts (roscpp's ros::start, which blocks without a
//   master) on the watching thread once the master answers; what was asked before is set up then.
//
// roscpp allows one node a process: the first link starts it under `node_name`, and it lives until
// the process ends (a studio runs several robots one after another); a link to another master than
// the node's is refused.
#pragma once

#include <memory>
#include <string>

#include "robot/topic_link.hpp"

namespace mnemo::robot {

class Ros1Link : public TopicLink {
 public:
  // `master_uri` empty: ROS_MASTER_URI, else http://127.0.0.1:11311. Throws std::invalid_argument
  // when the process's node already joined another master.
  Ros1Link(const std::string& master_uri, const std::string& node_name);
  // Lets what was published go out (roscpp has no flush: at most half a second), then leaves the
  // graph: every subscription, publication and the action client are withdrawn.
  ~Ros1Link() override;
  Ros1Link(const Ros1Link&) = delete;
  Ros1Link& operator=(const Ros1Link&) = delete;

  void advertise(const std::string& topic, const std::string& type) override;
  void subscribe(const std::string& topic, const std::string& type) override;
  bool publish(const std::string& topic, const nlohmann::json& msg) override;
  bool call_service(const std::string& service, const nlohmann::json& args, const std::string& type = {}) override;
  std::optional<TopicMessage> latest(const std::string& topic) const override;
  bool connected() const override;
  std::uint64_t connections() const override;
  Clock::time_point connected_since() const override;
  bool wait_connected(double seconds) const override;
  std::vector<std::string> take_log() override;
  std::string describe() const override;
  std::string name() const override { return "ros1"; }
  std::optional<std::string> waiting_for() const override;

  void use_action(const std::string& action) override;
  std::uint64_t send_goal(const NavGoal& goal) override;
  GoalState goal_state(std::uint64_t id) const override;
  void cancel_goals() override;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace mnemo::robot
