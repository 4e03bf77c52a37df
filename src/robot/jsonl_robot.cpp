#include "robot/jsonl_robot.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include <fmt/format.h>

namespace mnemo::robot {

using nlohmann::json;

namespace {

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

}  // namespace

JsonlRobot::JsonlRobot(const RobotConfig& config, const sim::MapGeometry& geometry)
    : config_(config), geo_(geometry), planner_(geometry), to_map_(config.calibration.inverse().value_or(Affine2{})) {
  if (!config.command.empty()) {
    try {
      channel_ = LineChannel::spawn(config.command, std::filesystem::path(config.path).parent_path().string());
    } catch (const std::runtime_error& e) {
      throw InputError(config.where.count("command") ? config.where.at("command") : SourceLocation::whole_file(config.path),
                       e.what(), {"the command runs in ROBOT.json's folder"});
    }
  } else {
    reconnect();
  }
}

void JsonlRobot::reconnect() {
  const auto colon = config_.address.rfind(':');
  try {
    channel_ = LineChannel::connect(config_.address.substr(0, colon), config_.address.substr(colon + 1),
                                    std::min(2.0, config_.timeout_s * 2));
    down_.clear();
    backoff_ = 0;
    actions_stale_ = true;
  } catch (const std::runtime_error& e) {
    if (backoff_ == 0) log_.push_back(std::string("jsonl: ") + e.what() + "; retrying");
    down_ = e.what();
    backoff_ = backoff_ == 0 ? 0.05 : std::min(backoff_ * 2, 1.0);
    retry_at_ = now_s() + backoff_;
  }
}

std::optional<json> JsonlRobot::ask(json request) {
  if (!channel_) return std::nullopt;
  request["t"] = time_;
  std::string error;
  std::optional<json> answer = channel_->request(request, config_.timeout_s, error);
  if (!answer) {
    log_.push_back("jsonl: " + error + " (after " + request.dump() + ")");
    if (channel_->broken()) {
      down_ = error;
      channel_.reset();  // a child is ended with it
      if (config_.command.empty()) retry_at_ = now_s() + (backoff_ = 0.05);
      else down_ += "; the robot program is not restarted";
    }
    return std::nullopt;
  }
  if (answer->contains("error")) log_.push_back("jsonl: the robot says: " + (*answer)["error"].dump());
  return answer;
}

bool JsonlRobot::fetch_pose() {
  auto a = ask({{"op", "pose"}});
  if (!a) return false;
  if (!a->contains("x") || !a->contains("y") || !(*a)["x"].is_number() || !(*a)["y"].is_number()) {
    log_.push_back("jsonl: ignored a pose without numeric \"x\" and \"y\": " + a->dump());
    return false;
  }
  map_pose_ = to_map_.apply({(*a)["x"].get<double>(), (*a)["y"].get<double>()});
  have_pose_ = true;
  region_ = geo_.locate(map_pose_, region_);
  return true;
}

std::optional<std::string> JsonlRobot::hold(double) {
  if (!channel_ && config_.command.empty() && now_s() >= retry_at_) reconnect();
  if (!channel_) return "the link to the robot is down: " + down_;
  if (!fetch_pose()) return channel_ ? std::string("no pose from the robot") : "the link to the robot is down: " + down_;
  if (region_ < 0) return fmt::format("the pose ({:.3g}, {:.3g}) is outside every region of the map", map_pose_.x, map_pose_.y);
  if (actions_stale_) {  // a new link: withdraw the old motion, say every action again
    actions_stale_ = false;
    stop();
    for (const auto& [name, value] : actions_) ask({{"op", "set"}, {"action", name}, {"value", value}});
  }
  return std::nullopt;
}

std::optional<std::string> JsonlRobot::wait_ready(double seconds) {
  const double deadline = now_s() + seconds;
  for (;;) {
    auto why = hold(0);
    if (!why || now_s() >= deadline) return why;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

bool JsonlRobot::read(const std::string& sensor) {
  auto a = ask({{"op", "read"}, {"sensor", sensor}});
  if (a && a->contains("value") && (*a)["value"].is_boolean()) return (*a)["value"].get<bool>();
  if (a) log_.push_back("jsonl: ignored an answer without a true/false \"value\" for sensor '" + sensor + "': " + a->dump());
  return false;
}

void JsonlRobot::set(const std::string& action, bool value) {
  actions_[action] = value;
  ask({{"op", "set"}, {"action", action}, {"value", value}});
}

void JsonlRobot::stop() {
  moving_ = false;
  from_ = to_ = -1;
  waypoints_.clear();
  ask({{"op", "stop"}});
}

void JsonlRobot::shutdown() {
  stop();
  for (auto& [name, value] : actions_) {
    const ActionTopic* a = config_.action(name);
    value = a ? a->safe : false;
    ask({{"op", "set"}, {"action", name}, {"value", value}});
  }
}

bool JsonlRobot::goto_region(int from, int to) {
  if (from == to || to < 0) {
    if (moving_) stop();
    return true;
  }
  if (region_ == to) return true;
  if (!have_pose_) return false;
  if (from != from_ || to != to_ || waypoints_.empty()) {
    from_ = from;
    to_ = to;
    waypoints_.clear();
    next_ = 0;
    try {
      sim::MotionPlan plan = planner_.plan(map_pose_, region_ >= 0 ? region_ : from, to);
      waypoints_.assign(plan.waypoints.begin() + 1, plan.waypoints.end());
    } catch (const InputError& e) {
      log_.push_back("jsonl: no path through a shared face (" + e.diagnostic().message + "); heading for the target directly");
    }
    waypoints_.push_back(geo_.interior_point(to));
  }
  const double near = 1e-3 * geo_.scale();
  while (next_ + 1 < waypoints_.size() &&
         std::hypot(waypoints_[next_].x - map_pose_.x, waypoints_[next_].y - map_pose_.y) <= near)
    ++next_;
  const Pose p = config_.calibration.apply(waypoints_[next_]);
  moving_ = true;
  ask({{"op", "goto"}, {"x", p.x}, {"y", p.y}, {"dt", 1.0 / config_.rate}});
  fetch_pose();
  return region_ == to;
}

}  // namespace mnemo::robot
