#include "robot/make_robot.hpp"

#include <stdexcept>

#include "diag/diagnostic.hpp"
#include "robot/jsonl_robot.hpp"
#include "robot/rosbridge_client.hpp"
#include "robot/sim_robot.hpp"
#include "robot/topic_robot.hpp"
#ifdef MNEMO_ROS1
#include "robot/ros1_link.hpp"
#endif

namespace mnemo::robot {

bool ros1_built() {
#ifdef MNEMO_ROS1
  return true;
#else
  return false;
#endif
}

std::unique_ptr<Robot> make_robot(const RobotConfig& config, const sim::MapGeometry& geometry, const ExecutionModel& model,
                                  const std::vector<sim::Place>& places) {
  switch (config.transport) {
    case Transport::Rosbridge:
      return std::make_unique<TopicRobot>(config, geometry, std::make_unique<RosbridgeClient>(config.url));
    case Transport::Ros1:
#ifdef MNEMO_ROS1
      try {
        return std::make_unique<TopicRobot>(config, geometry, std::make_unique<Ros1Link>(config.master_uri, config.node_name));
      } catch (const std::invalid_argument& e) {
        throw InputError(config.where.count("master_uri") ? config.where.at("master_uri") : config.where.at("transport"), e.what(),
                         {"expected one ROS master for every ros1 robot of a process"});
      }
#else
      throw InputError(config.where.at("transport"), "this mnemo was built without ROS 1 (roscpp was not found)",
                       {"expected libroscpp-dev, libactionlib-dev and libmove-base-msgs-dev installed when mnemo is built "
                        "(scripts/install-deps.sh test installs them), or \"transport\": \"rosbridge\""});
#endif
    case Transport::Sim:
      return std::make_unique<SimRobot>(config, geometry, model, places);
    case Transport::Jsonl:
      return std::make_unique<JsonlRobot>(config, geometry);
  }
  return nullptr;
}

}  // namespace mnemo::robot
