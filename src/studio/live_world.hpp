// What one live run is made of (studio/live_run.hpp), shared by its two loops: the simulated
// point's (live_run.cpp) and a robot's (live_run_robot.cpp). Private to the studio's live runs.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "exec/run.hpp"
#include "exec/run_recorder.hpp"
#include "robot/robot.hpp"
#include "robot/robot_config.hpp"
#include "robot/robot_run.hpp"
#include "sim/geometry.hpp"
#include "sim/manual_sensors.hpp"
#include "sim/places.hpp"
#include "sim/robot.hpp"
#include "sim/scenario.hpp"
#include "sim/simulate.hpp"
#include "studio/live_run.hpp"

namespace mnemo::studio {

class NoActuators : public ActuatorHandler {
 public:
  void set(const std::string&, bool) override {}
};

// The page's buttons, and the scenario's story when there is one: a sensor is on when either says so.
class PageSensors : public SensorHandler {
 public:
  explicit PageSensors(sim::ManualSensors& manual) : manual_(manual) {}
  void play(sim::ScenarioSensors* scenario) { scenario_ = scenario; }
  bool read(const std::string& sensor) override {
    bool by_hand = manual_.read(sensor);  // read in any case: a pulse waits for its first read
    return (scenario_ && scenario_->read(sensor)) || by_hand;
  }

 private:
  sim::ManualSensors& manual_;
  sim::ScenarioSensors* scenario_ = nullptr;
};

// Everything one run is made of, built in dependency order; restart builds a new one.
struct LiveRun::World {
  std::shared_ptr<const RunPlan> plan;
  ExecutionModel model;
  std::vector<sim::Place> places;
  sim::MapGeometry geometry;
  sim::Scenario setup;  // the scenario, or an empty one carrying the start
  Pose start;
  std::unique_ptr<Strategy> strategy;
  std::optional<sim::SimulatedRobot> robot;  // the built-in point, without a ROBOT.json
  std::shared_ptr<const robot::RobotConfig> config;
  std::unique_ptr<robot::Robot> device;      // the robot of ROBOT.json (then `robot` is empty)
  robot::RobotRunSetup robot_setup;
  sim::ManualSensors manual;
  std::optional<sim::ScenarioSensors> scenario_sensors;
  PageSensors sensors;
  NoActuators actuators;
  std::optional<Run> run;
  RunRecorder recorder;
  double time = 0;
  long ticks = 0;
  double duration = 0;  // a scenario's; 0: until kMaxTicks
  nlohmann::json pending_events = nlohmann::json::array();
  std::optional<RunStep> last;


  World(std::shared_ptr<const RunPlan> p, const LiveRunOptions& options);
  sim::SimulationResult result_so_far() const;
};

// The events of a start or a tick as the page's "step" messages carry them.
void add_events(nlohmann::json& out, const RunEvents& events);

}  // namespace mnemo::studio
