#include "robot/topic_robot.hpp"

#include <algorithm>
#include <cmath>
#include <thread>
#include <variant>

#include <fmt/format.h>

namespace mnemo::robot {

using nlohmann::json;

namespace {

double seconds_between(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// The value at a dotted path ("pose.pose.position.x") of a message, or null.
const json* field_at(const json& msg, const std::string& path) {
  const json* v = &msg;
  std::size_t begin = 0;
  while (begin <= path.size()) {
    const std::size_t dot = std::min(path.find('.', begin), path.size());
    const std::string key = path.substr(begin, dot - begin);
    if (!v->is_object() || !v->contains(key)) return nullptr;
    v = &(*v)[key];
    begin = dot + 1;
  }
  return v;
}

// The sensor's truth in `msg`, or an explanation of why the message does not say.
std::variant<bool, std::string> sensor_value(const SensorTopic& s, const json& msg) {
  const json* f = field_at(msg, s.field);
  if (!f) return "no field '" + s.field + "'";
  if (s.op.empty()) {
    if (f->is_boolean()) return f->get<bool>();
    if (f->is_number()) return f->get<double>() != 0;
    return "field '" + s.field + "' is " + std::string(f->type_name()) + ", not true/false";
  }
  if (s.value.is_number()) {
    if (!f->is_number()) return "field '" + s.field + "' is " + std::string(f->type_name()) + ", not a number";
    const double x = f->get<double>(), y = s.value.get<double>();
    if (s.op == "==") return x == y;
    if (s.op == "!=") return x != y;
    if (s.op == "<") return x < y;
    if (s.op == "<=") return x <= y;
    if (s.op == ">") return x > y;
    return x >= y;
  }
  if (f->type() != s.value.type())
    return "field '" + s.field + "' is " + std::string(f->type_name()) + ", not " + s.value.type_name();
  return (*f == s.value) == (s.op == "==");
}

struct ParsedPose {
  Pose p;
  double yaw = 0;
};

std::variant<ParsedPose, std::string> parse_pose(const std::string& type, const json& msg) {
  const json* pose = field_at(msg, type == "geometry_msgs/PoseStamped" ? "pose" : "pose.pose");
  if (!pose) return std::string("no pose in the message");
  const json* x = field_at(*pose, "position.x");
  const json* y = field_at(*pose, "position.y");
  if (!x || !y || !x->is_number() || !y->is_number()) return std::string("no numeric position.x and position.y");
  ParsedPose out{{x->get<double>(), y->get<double>()}, 0};
  if (const json* q = field_at(*pose, "orientation"); q && q->is_object()) {
    auto get = [&](const char* k) {
      return q->contains(k) && (*q)[k].is_number() ? (*q)[k].get<double>() : (std::string(k) == "w" ? 1.0 : 0.0);
    };
    const double qx = get("x"), qy = get("y"), qz = get("z"), qw = get("w");
    out.yaw = std::atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz));
  }
  if (!std::isfinite(out.p.x) || !std::isfinite(out.p.y) || !std::isfinite(out.yaw)) return std::string("a position that is not finite");
  return out;
}

double wrap(double a) { return std::remainder(a, 2 * M_PI); }

}  // namespace

TopicRobot::TopicRobot(const RobotConfig& config, const sim::MapGeometry& geometry, std::unique_ptr<TopicLink> link)
    : config_(config),
      geo_(geometry),
      planner_(geometry),
      to_map_(config.calibration.inverse().value_or(Affine2{})),
      link_(std::move(link)) {
  for (const auto& s : config.sensors) {
    sensors_[s.name].spec = &s;
    link_->subscribe(s.topic, s.type);
  }
  for (const auto& a : config.actions)
    if (a.service.empty()) link_->advertise(a.topic, a.type);
  link_->subscribe(config.pose.topic, config.pose.type);
  if (config.motion.kind == Motion::Kind::Action) link_->use_action(config.motion.topic);
  if (config.motion.kind != Motion::Kind::Action)
    link_->advertise(config.motion.topic,
                     config.motion.kind == Motion::Kind::Goal ? "geometry_msgs/PoseStamped" : "geometry_msgs/Twist");
  if (ros1_cancel_topic()) link_->advertise(config.motion.cancel_topic, "actionlib_msgs/GoalID");
}

bool TopicRobot::ros1_cancel_topic() const {
  return config_.transport == Transport::Ros1 && config_.motion.kind == Motion::Kind::Goal && !config_.motion.cancel_topic.empty();
}

std::vector<std::string> TopicRobot::take_log() {
  std::vector<std::string> out = link_->take_log();
  out.insert(out.end(), log_.begin(), log_.end());
  log_.clear();
  return out;
}

void TopicRobot::update_pose() const {
  auto m = link_->latest(config_.pose.topic);
  if (!m || m->seq == pose_seq_) return;
  pose_seq_ = m->seq;
  auto parsed = parse_pose(config_.pose.type, m->msg);
  if (auto* why = std::get_if<std::string>(&parsed)) {
    log_.push_back(link_->name() + ": ignored a pose on " + config_.pose.topic + ": " + *why + " (expected " + config_.pose.type + ")");
    return;
  }
  const ParsedPose& p = std::get<ParsedPose>(parsed);
  pose_ = RobotPose{to_map_.apply(p.p), p.p, p.yaw, m->arrived};
  region_ = geo_.locate(pose_->map, region_);
}

void TopicRobot::update_sensor(SensorState& s) {
  auto m = link_->latest(s.spec->topic);
  if (!m || m->seq == s.seq) return;
  s.seq = m->seq;
  auto v = sensor_value(*s.spec, m->msg);
  if (auto* why = std::get_if<std::string>(&v)) {
    if (!s.complained)
      log_.push_back(link_->name() + ": ignored a message on " + s.spec->topic + " (sensor '" + s.spec->name + "'): " + *why);
    s.complained = true;
    return;
  }
  s.complained = false;
  s.value = std::get<bool>(v);
  s.seen = true;
  s.good = m->arrived;
}

std::optional<std::string> TopicRobot::stale(Clock::time_point now) {
  // Every topic is looked at, whichever reason holds, so that what was wrong in it is logged.
  update_pose();
  for (auto& [name, s] : sensors_) update_sensor(s);
  if (!link_->connected()) return "lost the link to " + link_->describe() + "; reconnecting";
  if (auto what = link_->waiting_for()) return *what;
  if (!pose_ || pose_->arrived < link_->connected_since())
    return "waiting for a pose on " + config_.pose.topic + (link_->connections() > 1 ? " after reconnecting" : "");
  if (double age = seconds_between(pose_->arrived, now); age > config_.timeout_s)
    return fmt::format("no pose on {} for {:.1f} s", config_.pose.topic, age);
  for (auto& [name, s] : sensors_) {
    const double timeout = s.spec->timeout_s.value_or(config_.timeout_s);
    if (!s.seen) return "waiting for a message on " + s.spec->topic + " (sensor '" + name + "')";
    if (double age = seconds_between(s.good, now); timeout > 0 && age > timeout)
      return fmt::format("no message on {} (sensor '{}') for {:.1f} s", s.spec->topic, name, age);
  }
  if (region_ < 0)
    return fmt::format("the pose ({:.3g}, {:.3g}) is outside every region of the map", pose_->map.x, pose_->map.y);
  return std::nullopt;
}

std::optional<std::string> TopicRobot::wait_ready(double seconds) {
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  link_->wait_connected(seconds);
  for (;;) {
    auto why = stale(Clock::now());
    if (!why || Clock::now() >= deadline) return why;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

std::optional<std::string> TopicRobot::hold(double) {
  auto why = stale(Clock::now());
  if (why) return why;
  // Back after a lost link: withdraw what the robot may still be doing and say every action again
  // (the robot side may have restarted) before the run goes on.
  if (actions_sent_on_ != link_->connections()) {
    if (actions_sent_on_ != 0) stop();
    actions_sent_on_ = link_->connections();
    for (const auto& [name, value] : actions_)
      if (const ActionTopic* a = config_.action(name)) send_action(*a, value);
  }
  return std::nullopt;
}

bool TopicRobot::read(const std::string& sensor) {
  auto it = sensors_.find(sensor);
  if (it == sensors_.end()) return false;
  update_sensor(it->second);
  return it->second.value;
}

void TopicRobot::send_action(const ActionTopic& a, bool value) {
  bool sent = a.service.empty() ? link_->publish(a.topic, json{{a.field, value}})
                                : link_->call_service(a.service, json{{a.service_field, value}}, a.service_type);
  if (!sent) log_.push_back(fmt::format("{}: action '{}' = {} not sent: the link is down", link_->name(), a.name, value));
}

void TopicRobot::set(const std::string& action, bool value) {
  actions_[action] = value;
  if (const ActionTopic* a = config_.action(action)) send_action(*a, value);
}

Pose TopicRobot::pose() const {
  update_pose();
  return pose_ ? pose_->map : Pose{};
}

int TopicRobot::region() const {
  update_pose();
  return region_;
}

void TopicRobot::publish_twist(double linear, double angular) {
  link_->publish(config_.motion.topic, json{{"linear", {{"x", linear}, {"y", 0.0}, {"z", 0.0}}},
                                             {"angular", {{"x", 0.0}, {"y", 0.0}, {"z", angular}}}});
}

void TopicRobot::send_goal(Pose map_point, Pose map_from) {
  const Pose p = config_.calibration.apply(map_point);
  const Pose dir = config_.calibration.apply_vector({map_point.x - map_from.x, map_point.y - map_from.y});
  const double yaw = (dir.x == 0 && dir.y == 0) ? (pose_ ? pose_->yaw : 0) : std::atan2(dir.y, dir.x);
  if (config_.motion.kind == Motion::Kind::Action) {
    goal_id_ = link_->send_goal(NavGoal{p.x, p.y, yaw, config_.frame_id});
    return;
  }
  // A zero stamp asks for the latest transform, as Nav2's own tools send goals.
  link_->publish(config_.motion.topic,
                  json{{"header", {{"frame_id", config_.frame_id}, {"stamp", {{"sec", 0}, {"nanosec", 0}}}}},
                       {"pose",
                        {{"position", {{"x", p.x}, {"y", p.y}, {"z", 0.0}}},
                         {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(yaw / 2)}, {"w", std::cos(yaw / 2)}}}}}});
}

void TopicRobot::stop() {
  moving_ = false;
  from_ = to_ = -1;
  waypoints_.clear();
  goal_sent_ = SIZE_MAX;
  if (config_.motion.kind == Motion::Kind::CmdVel) {
    publish_twist(0, 0);
  } else if (config_.motion.kind == Motion::Kind::Action) {
    link_->cancel_goals();
  } else if (config_.transport == Transport::Ros1) {
    if (ros1_cancel_topic())
      link_->publish(config_.motion.cancel_topic, json{{"stamp", {{"secs", 0}, {"nsecs", 0}}}, {"id", ""}});
    else if (pose_)
      send_goal(pose_->map, pose_->map);
  } else if (!config_.motion.cancel_service.empty()) {
    json zero_uuid = json::array();
    for (int i = 0; i < 16; ++i) zero_uuid.push_back(0);
    link_->call_service(config_.motion.cancel_service,
                         json{{"goal_info", {{"goal_id", {{"uuid", zero_uuid}}}, {"stamp", {{"sec", 0}, {"nanosec", 0}}}}}},
                         "action_msgs/srv/CancelGoal");
  } else if (pose_) {
    send_goal(pose_->map, pose_->map);
  }
}

void TopicRobot::shutdown() {
  stop();
  for (const auto& a : config_.actions) {
    actions_[a.name] = a.safe;
    send_action(a, a.safe);
  }
  // ROS 1 orders messages per connection only: a goal published just before the cancel may reach
  // move_base after it, on the goal topic's own connection. The cancel is said again once that goal
  // has had time to arrive.
  if (ros1_cancel_topic()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    link_->publish(config_.motion.cancel_topic, json{{"stamp", {{"secs", 0}, {"nsecs", 0}}}, {"id", ""}});
  }
}

bool TopicRobot::goto_region(int from, int to) {
  update_pose();
  if (from == to || to < 0) {
    if (moving_) stop();
    return true;
  }
  if (region_ == to) {
    if (config_.motion.kind == Motion::Kind::CmdVel && moving_) {
      publish_twist(0, 0);
      moving_ = false;
    }
    from_ = to_ = -1;
    return true;
  }
  if (!pose_) return false;
  const Pose here = pose_->map;
  if (from != from_ || to != to_ || waypoints_.empty()) {
    from_ = from;
    to_ = to;
    waypoints_.clear();
    next_ = 0;
    goal_sent_ = SIZE_MAX;
    try {
      // From where the robot really is: a real robot may have come to rest in another region.
      sim::MotionPlan plan = planner_.plan(here, region_ >= 0 ? region_ : from, to);
      const std::size_t last = plan.waypoints.size() - 1;
      for (std::size_t i = 1; i < last; ++i) waypoints_.push_back(plan.waypoints[i]);
      if (config_.motion.kind == Motion::Kind::CmdVel) waypoints_.push_back(plan.waypoints[last]);
    } catch (const InputError& e) {
      log_.push_back(link_->name() + ": no path from region " + std::to_string(region_) + " to region " + std::to_string(to) +
                     " through a shared face (" + e.diagnostic().message + "); heading for the target directly");
    }
    waypoints_.push_back(geo_.interior_point(to));
  }
  if (config_.motion.kind != Motion::Kind::CmdVel) {
    const bool action = config_.motion.kind == Motion::Kind::Action;
    auto reached = [&](Pose w) {
      const Pose a = config_.calibration.apply(w);
      return std::hypot(a.x - pose_->robot.x, a.y - pose_->robot.y) <= config_.motion.tolerance;
    };
    // The action says when a waypoint is reached by its own tolerance (move_base's xy_goal_tolerance).
    auto succeeded = [&] { return action && goal_sent_ == next_ && link_->goal_state(goal_id_) == GoalState::Succeeded; };
    while (next_ + 1 < waypoints_.size() && (reached(waypoints_[next_]) || succeeded())) ++next_;
    bool resend = false;
    // At most once a second: a server that refuses every goal is not flooded.
    if (action && goal_sent_ == next_ && link_->goal_state(goal_id_) == GoalState::Failed &&
        seconds_between(goal_sent_at_, Clock::now()) > 1) {
      log_.push_back(fmt::format("{}: {} gave up the goal ({:.3g}, {:.3g}); sending it again", link_->name(),
                                 config_.motion.topic, waypoints_[next_].x, waypoints_[next_].y));
      resend = true;
    }
    if (resend || goal_sent_ != next_ || goal_sent_on_ != link_->connections()) {
      send_goal(waypoints_[next_], next_ == 0 ? here : waypoints_[next_ - 1]);
      goal_sent_ = next_;
      goal_sent_on_ = link_->connections();
      goal_sent_at_ = Clock::now();
    }
  } else {
    const double near = 0.01 * geo_.scale();
    while (next_ + 1 < waypoints_.size() &&
           std::hypot(waypoints_[next_].x - here.x, waypoints_[next_].y - here.y) <= near)
      ++next_;
    const Pose target = config_.calibration.apply(waypoints_[next_]);
    const double dx = target.x - pose_->robot.x, dy = target.y - pose_->robot.y;
    const double err = wrap(std::atan2(dy, dx) - pose_->yaw);
    // Turn toward the waypoint, and drive only while roughly facing it, slowing near it so that a
    // waypoint is not overshot into a third region.
    const double angular = std::clamp(3.0 * err, -config_.motion.max_angular, config_.motion.max_angular);
    const double linear = std::abs(err) < 0.6 ? std::min(config_.motion.max_linear, 1.5 * std::hypot(dx, dy)) * std::cos(err) : 0.0;
    publish_twist(linear, angular);
  }
  moving_ = true;
  return false;
}

}  // namespace mnemo::robot
