// A run recorded as a ROS 1 bag (librosbag; built with the ros1 transport), readable by `rosbag
// info`, `rostopic echo -b` and rqt_bag: the robot's pose (/mnemo/pose, geometry_msgs/PoseStamped
// in the region file's coordinates, frame "map"), the region it is in and the region it is going to
// (/mnemo/region, /mnemo/target, std_msgs/String, on change), and each proposition of the
// controller (/mnemo/prop/NAME, std_msgs/Bool, at the start and on change). The bag is written
// beside the file as FILE.part and renamed when closed, so a run cut short leaves no half a bag
// under the name asked for. Its header keeps every ROS type out of the rest of mnemo.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace mnemo::robot {

struct BagStep {
  double stamp = 0;  // seconds since the epoch
  double x = 0, y = 0;
  std::string region, target;  // "" for none
  std::vector<std::pair<std::string, bool>> values;
};

class Ros1Bag {
 public:
  // Throws std::runtime_error when the file cannot be opened.
  explicit Ros1Bag(const std::string& path);
  ~Ros1Bag();
  Ros1Bag(const Ros1Bag&) = delete;
  Ros1Bag& operator=(const Ros1Bag&) = delete;
  void write(const BagStep& step);
  // Closes the bag and gives it its name (also done by the destructor).
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mnemo::robot
