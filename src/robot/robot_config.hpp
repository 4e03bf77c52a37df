// ROBOT.json: which robot `mnemo run` drives and how each proposition of the task reaches it.
// The schema is documented in docs/robots.md.
//
// Reading is in two steps, both before anything moves: read_robot_config() checks the file alone
// (unknown keys, wrong types, bad values: an InputError at file:line:column), check_robot_config()
// checks it against the task (an unknown proposition, at its key, with the closest name; a sensor or
// an action of the task the file does not map).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "diag/diagnostic.hpp"
#include "exec/execution_model.hpp"
#include "robot/calibration.hpp"

namespace mnemo::robot {

enum class Transport { Rosbridge, Ros1, Jsonl, Sim };

// A sensor proposition read from a topic: true when the message's `field` (a dotted path, "data" by
// default) compares with `value` by `op`; with no op, when the field is true (or a nonzero number).
struct SensorTopic {
  std::string name, topic, type = "std_msgs/Bool", field = "data";
  std::string op;                // "", "==", "!=", "<", "<=", ">", ">="
  nlohmann::json value;          // compared with, when op is given
  std::optional<double> timeout_s;  // replaces the robot's; 0: never stale (a topic sent on change only)
  SourceLocation where;          // the name's key
};

// An action proposition: published on `topic` as {field: value} (std_msgs/Bool), or sent as the
// service call `service` with args {service_field: value} (std_srvs/SetBool). A jsonl robot's
// actions give only `safe`.
struct ActionTopic {
  std::string name, topic, type = "std_msgs/Bool", field = "data";
  std::string service, service_type = "std_srvs/SetBool", service_field = "data";
  bool safe = false;             // the value set when the run stops
  SourceLocation where;
};

struct PoseTopic {
  std::string topic = "/amcl_pose", type = "geometry_msgs/PoseWithCovarianceStamped";
};

struct Motion {
  // Goal: PoseStamped goals on a topic; Action: ROS 1 move_base's action (actionlib); CmdVel: mnemo steers.
  enum class Kind { Goal, Action, CmdVel } kind = Kind::Goal;
  std::string topic;             // goal_topic (PoseStamped), the action's name ("/move_base") or cmd_vel (Twist)
  // Goal: how a goal is withdrawn (rosbridge: Nav2's NavigateToPose cancel service; ros1: an empty
  // actionlib_msgs/GoalID on move_base's cancel topic; empty: by a goal at the robot's own pose).
  std::string cancel_service = "/navigate_to_pose/_action/cancel_goal";
  std::string cancel_topic = "/move_base/cancel";
  double max_linear = 0.22, max_angular = 2.84;  // CmdVel, m/s and rad/s (TurtleBot 3 Burger)
  double tolerance = 0.05;       // Goal: a waypoint counts as reached this close (robot units)
};

struct RobotConfig {
  std::string path;
  Transport transport = Transport::Sim;
  // rosbridge
  std::string url = "ws://127.0.0.1:9090";
  // ros1: the master (empty: ROS_MASTER_URI, else http://127.0.0.1:11311) and mnemo's node name
  std::string master_uri, node_name = "mnemo";
  std::vector<SensorTopic> sensors;
  std::vector<ActionTopic> actions;
  PoseTopic pose;                // rosbridge and ros1, as are sensors, actions, motion, calibration, frame_id
  Motion motion;
  Affine2 calibration;           // map -> robot
  std::string frame_id = "map";
  // jsonl: a TCP address ("host:port") or a child process
  std::string address;
  std::vector<std::string> command;
  // sim
  std::string scenario;          // path, relative to the robot file's folder
  double time_scale = 1;
  std::optional<double> speed;   // sim: map units per second (default: map diagonal / 30)
  // all
  double timeout_s = 1;          // a pose or sensor older than this is stale (wall seconds)
  double rate = 20;              // ticks per second of run time
  // Fast-slow (`fastslow: True`): how long each action takes to complete, in run seconds (an action
  // whose completion `<action>_ac` is mapped as a sensor is complete when the robot says so).
  struct Duration {
    std::string action;
    double seconds = 0;
    SourceLocation where;
  };
  std::vector<Duration> durations;
  std::map<std::string, SourceLocation> where;  // of each top-level key written

  const SensorTopic* sensor(const std::string& name) const;
  const ActionTopic* action(const std::string& name) const;
};

// Throws InputError (file:line:column) on malformed JSON, unknown keys, wrong types, bad values.
RobotConfig parse_robot_config(const std::string& text, const std::string& path);
RobotConfig read_robot_config(const std::string& path);

// Checks the propositions against the task's: throws InputError at the unknown name (did you mean)
// or, for a rosbridge or ros1 robot, at the file when a sensor or action of the task is not mapped.
void check_robot_config(const RobotConfig& config, const ExecutionModel& model);

}  // namespace mnemo::robot
