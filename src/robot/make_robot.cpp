#include "robot/make_robot.hpp"

#include "robot/jsonl_robot.hpp"
#include "robot/rosbridge_robot.hpp"
#include "robot/sim_robot.hpp"

namespace mnemo::robot {

std::unique_ptr<Robot> make_robot(const RobotConfig& config, const sim::MapGeometry& geometry, const ExecutionModel& model,
                                  const std::vector<sim::Place>& places) {
  switch (config.transport) {
    case Transport::Rosbridge:
      return std::make_unique<RosbridgeRobot>(config, geometry);
    case Transport::Sim:
      return std::make_unique<SimRobot>(config, geometry, model, places);
    case Transport::Jsonl:
      return std::make_unique<JsonlRobot>(config, geometry);
  }
  return nullptr;
}

}  // namespace mnemo::robot
