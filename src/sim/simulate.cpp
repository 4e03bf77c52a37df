#include "sim/simulate.hpp"

#include <chrono>
#include <cmath>
#include <thread>

#include "exec/executor.hpp"
#include "sim/geometry.hpp"
#include "sim/robot.hpp"

namespace mnemo::sim {

namespace {

// Actions are recorded as they are sent, with the time of the tick sending them.
class RecordingActuators : public ActuatorHandler {
 public:
  void set(const std::string& action, bool value) override { sent.push_back({0, action, value, {}, -1}); }
  std::vector<PropositionChange> sent;
};

}  // namespace

SimulationResult simulate(const Controller& controller, const ExecutionModel& model_in, const ltlmop::RegionMap& map,
                          Scenario scenario, const SimulationOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  ExecutionModel model = model_in;
  for (const auto& [name, value] : scenario.initial_actions) model.initial_actions[name] = value;
  if (model.region_names.empty())
    for (const auto& r : map.regions) model.region_names.push_back(r.name);

  MapGeometry geo(map);
  SimulationResult result;
  result.places = options.places ? *options.places : places_of_map(map);
  const Pose start = check_scenario(scenario, model, geo, result.places);
  result.columns = controller.variables;
  result.model = model;
  result.seed = options.seed.value_or(scenario.seed);
  result.duration = options.duration.value_or(scenario.duration);
  if (!(result.duration > 0) || !fits_one_run(result.duration, scenario.rate))
    throw InputError(SourceLocation::whole_file(scenario.path), "a run of " + std::to_string(result.duration) + " s is out of range",
                     {"expected a duration above 0 with duration * rate at most " + std::to_string(kMaxTicks) + " ticks"});
  const double dt = 1.0 / scenario.rate;
  SimulatedRobot robot(geo, start, scenario.speed.value_or(geo.scale() / 30), dt);
  ScenarioSensors sensors(scenario, result.seed, result.duration);
  RecordingActuators actuators;
  Executor exec(controller, model, {sensors, actuators, robot, robot});
  std::optional<RuntimeMonitor> monitor;
  if (options.spec) monitor.emplace(*options.spec, controller);
  result.num_goals = monitor ? monitor->num_goals() : 0;

  const ResolvedModel& cols = exec.model();
  std::vector<bool> goal_active(result.num_goals, false);
  auto note_goals = [&](int from, int to, double t) {
    if (!monitor) return;
    std::vector<bool> now(result.num_goals, false);
    for (int g : monitor->goals_satisfied(from, to)) now[static_cast<std::size_t>(g)] = true;
    for (std::size_t g = 0; g < now.size(); ++g)
      if (now[g] && !goal_active[g]) result.goals.push_back({t, static_cast<int>(g), monitor->goal_text(g)});
    goal_active = now;
  };
  auto note_memory = [&](int from, int to, double t) {
    for (int m : cols.memory) {
      bool before = from < 0 ? false : controller.states[static_cast<std::size_t>(from)].valuation[static_cast<std::size_t>(m)];
      bool after = controller.states[static_cast<std::size_t>(to)].valuation[static_cast<std::size_t>(m)];
      if (before != after) result.memory_changes.push_back(
            {t, controller.variables[static_cast<std::size_t>(m)], after, robot.pose(), robot.region()});
    }
  };
  auto flush_actions = [&](double t) {
    for (auto& a : actuators.sent) {
      a.time = t;
      a.pose = robot.pose();
      a.region = robot.region();
      result.action_changes.push_back(a);
    }
    actuators.sent.clear();
  };

  sensors.advance(0, robot.region());
  exec.start(scenario.start_where);
  flush_actions(0);
  note_memory(-1, exec.current_state(), 0);
  note_goals(-1, exec.current_state(), 0);
  if (monitor)
    if (auto v = monitor->check_start(exec.current_state(), 0)) result.violations.push_back(*v);

  const long long ticks = static_cast<long long>(std::floor(result.duration * scenario.rate + 1e-9));
  bool stuck = false;
  result.trace.reserve(static_cast<std::size_t>(ticks) + 1);
  for (long long k = 0; k <= ticks; ++k) {
    const double t = static_cast<double>(k) / scenario.rate;
    if (options.realtime)
      std::this_thread::sleep_until(wall_start + std::chrono::duration<double>(t));
    sensors.advance(t, robot.region());
    TickReport r = exec.tick();
    if (r.stuck && !stuck) {
      std::string reads;
      for (int s : cols.sensors)
        reads += " " + controller.variables[static_cast<std::size_t>(s)] + "=" + (exec.readings()[static_cast<std::size_t>(s)] ? "1" : "0");
      result.warnings.push_back("t=" + std::to_string(t) + ": no successor of state " + std::to_string(exec.current_state()) +
                                " accepts the readings" + reads + " (the environment broke its assumptions); waiting");
    }
    stuck = r.stuck;
    if (r.rechose) ++result.rechoices_during_motion;
    if (r.committed) {
      result.commits.push_back({t, r.from, r.to,
                                controller.states[static_cast<std::size_t>(r.from)].valuation ==
                                    controller.states[static_cast<std::size_t>(r.to)].valuation});
      flush_actions(t);
      note_memory(r.from, r.to, t);
      note_goals(r.from, r.to, t);
      if (monitor)
        if (auto v = monitor->check_step(r.from, r.to, t)) result.violations.push_back(*v);
    }
    TraceRow row;
    row.time = t;
    row.pose = robot.pose();
    row.region = robot.region();
    row.state = exec.current_state();
    row.chosen = exec.chosen_state();
    row.target_region = exec.target_region();
    row.values = controller.states[static_cast<std::size_t>(row.state)].valuation;
    for (int s : cols.sensors) row.values[static_cast<std::size_t>(s)] = exec.readings()[static_cast<std::size_t>(s)];
    result.trace.push_back(std::move(row));
  }
  result.distance = robot.distance();
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace mnemo::sim
