#include "sim/simulate.hpp"

#include <chrono>

#include "automaton/explicit_strategy.hpp"
#include "exec/run.hpp"
#include "sim/geometry.hpp"
#include "sim/robot.hpp"

namespace mnemo::sim {

namespace {

// The simulated robot has no actuators: the run records the actions it sends.
class NoActuators : public ActuatorHandler {
 public:
  void set(const std::string&, bool) override {}
};

}  // namespace

SimulationResult simulate(Strategy& strategy, const ExecutionModel& model_in, const ltlmop::RegionMap& map,
                          Scenario scenario, const SimulationOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  ExecutionModel model = model_in;
  apply_scenario(scenario, model);
  if (model.region_names.empty())
    for (const auto& r : map.regions) model.region_names.push_back(r.name);

  MapGeometry geo(map);
  std::vector<Place> places = options.places ? *options.places : places_of_map(map);
  const Pose start = check_scenario(scenario, model, geo, places);
  const std::uint64_t seed = options.seed.value_or(scenario.seed);
  const double duration = options.duration.value_or(scenario.duration);
  if (!(duration > 0) || !fits_one_run(duration, scenario.rate))
    throw InputError(SourceLocation::whole_file(scenario.path), "a run of " + std::to_string(duration) + " s is out of range",
                     {"expected a duration above 0 with duration * rate at most " + std::to_string(kMaxTicks) + " ticks"});
  SimulatedRobot robot(geo, start, scenario.speed.value_or(geo.scale() / 30), 1.0 / scenario.rate);
  ScenarioSensors sensors(scenario, seed, duration);
  NoActuators actuators;
  Run run(strategy, model, {sensors, actuators, robot, robot}, options.spec);

  RunRecorder recorder;
  recorder.result.trace.reserve(static_cast<std::size_t>(duration * scenario.rate) + 2);
  DriveOptions drive_options;
  drive_options.rate = scenario.rate;
  drive_options.duration = duration;
  drive_options.wall_clock = options.realtime;
  drive_options.before_tick = [&](double t) { sensors.advance(t, robot.region()); };
  drive_options.sinks = {&recorder};
  drive(run, scenario.start_where, drive_options);

  SimulationResult result{std::move(recorder.result), std::move(places)};
  result.seed = seed;
  result.duration = duration;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

SimulationResult simulate(const Controller& controller, const ExecutionModel& model, const ltlmop::RegionMap& map,
                          Scenario scenario, const SimulationOptions& options) {
  ExplicitStrategy strategy(controller);
  return simulate(strategy, model, map, std::move(scenario), options);
}

}  // namespace mnemo::sim
