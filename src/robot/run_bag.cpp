#include "robot/run_bag.hpp"

#include <chrono>
#include <stdexcept>

#include "diag/diagnostic.hpp"
#ifdef MNEMO_ROS1
#include "robot/ros1_bag.hpp"
#endif

namespace mnemo::robot {

#ifdef MNEMO_ROS1
namespace {

class BagSink : public RunSink {
 public:
  explicit BagSink(const std::string& path) : path_(path), bag_(open(path)) {}
  void on_step(const Run& run, const RunStep& step) override {
    BagStep b;
    // Stamped on the wall clock when the step was taken, as a ROS user's other bags are (so that the
    // bag lines up with theirs, and a step's delay after a message is seen).
    b.stamp = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    b.x = step.row.pose.x;
    b.y = step.row.pose.y;
    auto name = [&](int r) -> std::string {
      const auto& names = run.model().region_names;
      if (r < 0) return "";
      if (static_cast<std::size_t>(r) < names.size()) return names[r];
      std::string unnamed = "#";  // appended: GCC 12 misreads "#" + s as overlapping copies (-Werror=restrict)
      unnamed += std::to_string(r);
      return unnamed;
    };
    b.region = name(step.row.region);
    b.target = name(step.row.target_region);
    const auto& columns = run.columns();
    for (std::size_t i = 0; i < columns.size() && i < step.row.values.size(); ++i) b.values.emplace_back(columns[i], step.row.values[i]);
    bag_->write(b);
  }
  void on_end(const Run&, double) override {
    try {
      bag_->close();
    } catch (const std::runtime_error& e) {
      throw InputError(SourceLocation::whole_file(path_), e.what());
    }
  }

 private:
  static std::unique_ptr<Ros1Bag> open(const std::string& path) {
    try {
      return std::make_unique<Ros1Bag>(path);
    } catch (const std::runtime_error& e) {
      throw InputError(SourceLocation::whole_file(path), e.what(), {"expected a file mnemo may write"});
    }
  }
  std::string path_;
  std::unique_ptr<Ros1Bag> bag_;
};

}  // namespace

std::unique_ptr<RunSink> make_bag_sink(const std::string& path) { return std::make_unique<BagSink>(path); }
#else
std::unique_ptr<RunSink> make_bag_sink(const std::string& path) {
  throw InputError(SourceLocation::whole_file(path), "this mnemo was built without ROS 1, so it cannot write a bag",
                   {"expected librosbag-dev and libroscpp-dev installed when mnemo is built (scripts/install-deps.sh test)"});
}
#endif

}  // namespace mnemo::robot
