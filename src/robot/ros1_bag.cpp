#include "robot/ros1_bag.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <rosbag/bag.h>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>

#include <cctype>
#include <cstdio>
#include <map>
#include <stdexcept>

namespace mnemo::robot {

namespace {

// A ROS graph name of a proposition ("between$r1$and$r2$" has characters a topic may not).
std::string topic_name(const std::string& prop) {
  std::string out;
  for (char c : prop) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "p" + out;
  return "/mnemo/prop/" + out;
}

}  // namespace

struct Ros1Bag::Impl {
  std::string path, part;
  rosbag::Bag bag;
  bool open = false;
  std::uint32_t seq = 0;
  std::string region = "\n", target = "\n";  // never a region's name: the first step writes both
  std::map<std::string, bool> values;
};

Ros1Bag::Ros1Bag(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->part = path + ".part";
  try {
    impl_->bag.open(impl_->part, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(std::string("cannot write the bag: ") + e.what());
  }
  impl_->open = true;
}

Ros1Bag::~Ros1Bag() {
  try {
    close();
  } catch (...) {  // a destructor does not throw; close() said what went wrong when called itself
  }
}

void Ros1Bag::write(const BagStep& step) {
  Impl& p = *impl_;
  if (!p.open) return;
  const ros::Time t(step.stamp);
  geometry_msgs::PoseStamped pose;
  pose.header.seq = p.seq++;
  pose.header.stamp = t;
  pose.header.frame_id = "map";
  pose.pose.position.x = step.x;
  pose.pose.position.y = step.y;
  pose.pose.orientation.w = 1;
  p.bag.write("/mnemo/pose", t, pose);
  auto text = [&](const char* topic, const std::string& now, std::string& last) {
    if (now == last) return;
    last = now;
    std_msgs::String s;
    s.data = now;
    p.bag.write(topic, t, s);
  };
  text("/mnemo/region", step.region, p.region);
  text("/mnemo/target", step.target, p.target);
  for (const auto& [name, value] : step.values) {
    auto it = p.values.find(name);
    if (it != p.values.end() && it->second == value) continue;
    p.values[name] = value;
    std_msgs::Bool b;
    b.data = value;
    p.bag.write(topic_name(name), t, b);
  }
}

void Ros1Bag::close() {
  Impl& p = *impl_;
  if (!p.open) return;
  p.open = false;
  p.bag.close();
  if (std::rename(p.part.c_str(), p.path.c_str()) != 0) throw std::runtime_error("cannot name the bag " + p.path);
}

}  // namespace mnemo::robot
