// A stand-in robot for the tests: a real rosbridge v2 server (Boost.Beast WebSocket on 127.0.0.1, a
// port the OS chooses) with point-robot physics.
//
// It answers the client ops of ROSBRIDGE_PROTOCOL.md (advertise, publish, subscribe, unsubscribe,
// call_service) and publishes the robot's pose and the scripted sensors on the topics subscribed.
// The robot follows Nav2-style goals (PoseStamped on the goal topic, straight at `speed`, cancelled
// through the cancel service) or velocities (Twist on cmd_vel, a unicycle; a Twist older than half
// a second counts as zero, as robots' watchdogs do). Time runs `time_scale` times the wall clock.
// Faults on demand: drop every connection (and refuse new ones for a while), go silent on a topic,
// send raw text (malformed JSON, wrong message types). Everything received is recorded.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mnemo::test {

struct StandInOptions {
  std::string pose_topic = "/amcl_pose", pose_type = "geometry_msgs/PoseWithCovarianceStamped";
  std::string goal_topic = "/goal_pose", cmd_vel = "/cmd_vel";
  std::string cancel_service = "/navigate_to_pose/_action/cancel_goal";
  double x = 0, y = 0, yaw = 0;  // the start, in the robot's frame
  double speed = 0.5;            // toward a goal, units a second of robot time
  double time_scale = 1;
  double hz = 100;               // physics and publishing, a wall second
};

// What the sensor script sees and sets, under the stand-in's lock.
struct StandInWorld {
  double time = 0;  // robot time since the server started
  double x = 0, y = 0, yaw = 0;
  double travelled = 0;  // the odometer: metres moved, step by step of the physics
  std::function<void(const std::string& topic, nlohmann::json msg)> set;  // the message sent on `topic` from now on
};

struct Received {
  double time = 0;  // robot time
  nlohmann::json message;
};

class StandInRobot {
 public:
  explicit StandInRobot(StandInOptions options = {});
  ~StandInRobot();
  StandInRobot(const StandInRobot&) = delete;
  StandInRobot& operator=(const StandInRobot&) = delete;

  std::string url() const;
  // Called every physics step; may set sensor messages (initially none is published).
  void script(std::function<void(StandInWorld&)> f);
  void set_topic(const std::string& topic, nlohmann::json msg);
  void drop_connections(double refuse_for_s = 0);
  void silence(const std::string& topic, bool silent);
  void send_raw(const std::string& text);

  std::vector<Received> received() const;
  // Messages published by the client on `topic`.
  std::vector<Received> published(const std::string& topic) const;
  int zero_twists() const;
  int cancels() const;
  int connections() const;
  StandInWorld world() const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

// Waits up to `seconds` (polling) for `pred`; true when it held.
bool eventually(const std::function<bool()>& pred, double seconds);

}  // namespace mnemo::test
