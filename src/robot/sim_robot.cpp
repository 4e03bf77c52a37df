#include "robot/sim_robot.hpp"

#include "sim/geometry.hpp"

namespace mnemo::robot {

SimRobot::SimRobot(const RobotConfig& config, const sim::MapGeometry& geometry, const ExecutionModel& model,
                   const std::vector<sim::Place>& places)
    : scenario_(sim::read_scenario(config.scenario)) {
  // The scenario's rate unless ROBOT.json says otherwise: the same ticks as `mnemo simulate`.
  rate_ = config.where.count("rate") ? config.rate : scenario_.rate;
  const Pose start = sim::check_scenario(scenario_, model, geometry, places);
  const double speed = config.speed.value_or(scenario_.speed.value_or(geometry.scale() / 30));
  robot_ = std::make_unique<sim::SimulatedRobot>(geometry, start, speed, 1.0 / rate_);
  sensors_ = std::make_unique<sim::ScenarioSensors>(scenario_, scenario_.seed, scenario_.duration);
}

}  // namespace mnemo::robot
