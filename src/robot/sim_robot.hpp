// The built-in simulator as a robot for `mnemo run`: sim::SimulatedRobot for pose and motion, the
// scenario's sensors (sim::ScenarioSensors), driven by the run's clock (real time, or faster with
// time_scale). With the scenario's rate it ticks as `mnemo simulate` does, so the two runs agree.
#pragma once

#include <memory>

#include "robot/robot.hpp"
#include "robot/robot_config.hpp"
#include "sim/robot.hpp"
#include "sim/scenario.hpp"

namespace mnemo::robot {

class SimRobot : public Robot {
 public:
  // Reads and checks the scenario (InputError at its place).
  SimRobot(const RobotConfig& config, const sim::MapGeometry& geometry, const ExecutionModel& model,
           const std::vector<sim::Place>& places);

  const sim::Scenario& scenario() const { return scenario_; }
  double rate() const { return rate_; }

  std::optional<std::string> wait_ready(double) override { return std::nullopt; }
  void before_tick(double time) override { sensors_->advance(time, robot_->region()); }
  std::optional<std::string> hold(double) override { return std::nullopt; }
  void stop() override { robot_->goto_region(robot_->region(), robot_->region()); }
  void shutdown() override { stop(); }

  bool read(const std::string& sensor) override { return sensors_->read(sensor); }
  void set(const std::string&, bool) override {}
  Pose pose() const override { return robot_->pose(); }
  int region() const override { return robot_->region(); }
  bool goto_region(int from, int to) override { return robot_->goto_region(from, to); }

 private:
  sim::Scenario scenario_;
  double rate_;
  std::unique_ptr<sim::SimulatedRobot> robot_;
  std::unique_ptr<sim::ScenarioSensors> sensors_;
};

}  // namespace mnemo::robot
