#include "sim/robot.hpp"

#include <cmath>

namespace mnemo::sim {

SimulatedRobot::SimulatedRobot(const MapGeometry& geometry, Pose start, double speed, double dt)
    : geo_(geometry), planner_(geometry), pose_(start), region_(geometry.locate(start)), speed_(speed), dt_(dt) {}

bool SimulatedRobot::goto_region(int from, int to) {
  if (from == to || to < 0) {
    plan_ = {};
    return true;
  }
  if (plan_.waypoints.empty() || plan_.from != from || plan_.to != to) {
    plan_ = planner_.plan(pose_, from, to);
    next_ = 1;
  }
  double budget = speed_ * dt_;
  const std::size_t inner = plan_.waypoints.size() - 2;
  while (budget > 0 && next_ <= inner) {
    Pose w = plan_.waypoints[next_];
    double d = std::hypot(w.x - pose_.x, w.y - pose_.y);
    if (d <= budget) {
      travelled_ += d;
      budget -= d;
      pose_ = w;
      ++next_;
    } else {
      pose_ = {pose_.x + (w.x - pose_.x) * budget / d, pose_.y + (w.y - pose_.y) * budget / d};
      travelled_ += budget;
      budget = 0;
    }
  }
  if (next_ > inner) {  // at `inner`: cross the face in this same step
    Pose entry = plan_.waypoints.back();
    travelled_ += std::hypot(entry.x - pose_.x, entry.y - pose_.y);
    pose_ = entry;
    region_ = to;
    plan_ = {};
    return true;
  }
  region_ = geo_.locate(pose_, region_);
  return false;
}

}  // namespace mnemo::sim
