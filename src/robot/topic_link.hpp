// A link to a ROS graph as a ROS robot over topics (robot/topic_robot.hpp) uses it: topics to
// subscribe and advertise, messages as JSON (rosbridge's encoding: a field a key, a time
// {"secs", "nsecs"} in ROS 1), service calls, the latest message of each topic with its arrival
// time, and whether the graph is reachable. Two links: rosbridge v2 over a WebSocket
// (robot/rosbridge_client.hpp) and a native ROS 1 node (robot/ros1/ros1_link.hpp, built when roscpp
// is found).
//
// Publishing while the link is down drops the message and says so: a robot command is never queued
// to arrive late. A link that speaks a navigation action (ROS 1's actionlib) offers it through
// send_goal / goal_state / cancel_goals.
#pragma once

#include <chrono>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mnemo::robot {

using Clock = std::chrono::steady_clock;

struct TopicMessage {
  nlohmann::json msg;
  Clock::time_point arrived;
  std::uint64_t seq = 0;  // grows with every message of any topic
};

// A navigation goal in the robot's frame.
struct NavGoal {
  double x = 0, y = 0, yaw = 0;
  std::string frame_id = "map";
};

enum class GoalState { Pending, Active, Succeeded, Failed };

class TopicLink {
 public:
  virtual ~TopicLink() = default;

  virtual void advertise(const std::string& topic, const std::string& type) = 0;
  virtual void subscribe(const std::string& topic, const std::string& type) = 0;
  // False (and nothing sent) when the link is down.
  virtual bool publish(const std::string& topic, const nlohmann::json& msg) = 0;
  virtual bool call_service(const std::string& service, const nlohmann::json& args, const std::string& type = {}) = 0;

  virtual std::optional<TopicMessage> latest(const std::string& topic) const = 0;
  virtual bool connected() const = 0;
  virtual std::uint64_t connections() const = 0;  // links made so far: a reconnection makes it grow
  virtual Clock::time_point connected_since() const = 0;
  virtual bool wait_connected(double seconds) const = 0;
  // Messages to show the user (malformed input, status messages, lost links), oldest first.
  virtual std::vector<std::string> take_log() = 0;
  // What the user knows the link by: "ws://127.0.0.1:9090", "the ROS master at http://...".
  virtual std::string describe() const = 0;
  // The prefix of this link's log lines: "rosbridge", "ros1".
  virtual std::string name() const = 0;

  // What the link still waits for once connected (an action server), or nullopt.
  virtual std::optional<std::string> waiting_for() const { return std::nullopt; }

  // The navigation action, where the link has one (`action`: its name, "/move_base", said before
  // any goal): a goal replaces the one before; its id.
  virtual void use_action(const std::string& action) { throw std::logic_error(name() + " has no navigation action " + action); }
  virtual std::uint64_t send_goal(const NavGoal&) { throw std::logic_error(name() + " has no navigation action"); }
  virtual GoalState goal_state(std::uint64_t /*id*/) const { return GoalState::Failed; }
  virtual void cancel_goals() {}
};

}  // namespace mnemo::robot
