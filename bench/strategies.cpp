// mnemo-strategy-bench (issue #27): what the robot does under the standard and the eager strategy.
// Each task with an environment liveness is simulated for one hour under rare, short events (every
// sensor pulses for 0.2 s, the gaps exponential with a mean of 120 s, three seeds), and the run's
// figures are printed side by side, one markdown table row per task:
//   goals/h      system livenesses reached per simulated hour
//   idle-forced  seconds a run stands still (the pose unchanged over a tick) although the system can
//                force its current goal without the environment's help (the state lies in a forced
//                layer of the eager strategy's layers: synth/eager_layers.hpp) and the tick's step
//                does not meet that goal (standing where the goal holds is not idling)
// Three strategies: standard, eager ranked by steps (the task's move costs left out: no map
// distances, no cooperative waiting place), and eager (the default: the map's distances).
// A second table, routes: on tasks with no events, the first goal's time and path, by steps
// against by distance.
// Not a test: figures for the README's benchmark section. Usage: mnemo-strategy-bench [SHARED_DIR];
// `mnemo-strategy-bench --picture FILE` writes docs/strategies-map.svg instead: the issue's patrol
// for 30 s with no call, both strategies' paths on the six-room map.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "automaton/explicit_strategy.hpp"
#include "draw/map_svg.hpp"
#include "english/compile.hpp"
#include "exec/task_model.hpp"
#include "ltlmop/region_map.hpp"
#include "sim/simulate.hpp"
#include "synth/run_synthesis.hpp"
#include "synth/symbolic_strategy.hpp"

using namespace mnemo;

namespace {

struct Task {
  std::string name, spec_path, start;
};

struct Figures {
  double goals = 0, idle_forced = 0, rechoices = 0;
};

std::string scenario_text(const english::CompiledTask& task, const std::string& start, std::uint64_t seed) {
  std::string events;
  for (const auto& s : task_execution_model(task).sensors)
    events += std::string(events.empty() ? "" : ", ") + R"({"sensor": ")" + s + R"(", "random": {"mean_gap": 120, "length": 0.2}})";
  return R"({"duration": 3600, "speed": 40, "seed": )" + std::to_string(seed) + R"(, "start": {"region": ")" + start +
         R"("}, "events": [)" + events + "]}";
}

Figures run(const english::CompiledTask& task, const Controller& controller, const SymbolicStrategy& eager_layers,
            StrategyKind kind, const std::string& start) {
  Figures f;
  std::vector<CompiledFormula> goals;
  for (const Formula& g : task.spec.livenesses(Part::SysLiveness)) goals.emplace_back(g);
  const ltlmop::RegionMap map(task.decomposition.pieces);
  ExecutionModel model = task_execution_model(task);
  model.keep_started_moves = kind == StrategyKind::Eager;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    ExplicitStrategy strategy(controller);
    sim::SimulationOptions options;
    options.spec = &task.spec;
    const sim::SimulationResult r =
        sim::simulate(strategy, model, map, sim::parse_scenario(scenario_text(task, start, seed), "bench.json"), options);
    f.goals += static_cast<double>(r.goals.size()) / 3;
    f.rechoices += static_cast<double>(r.rechoices_during_motion) / 3;
    for (std::size_t k = 1; k < r.trace.size(); ++k) {
      const TraceRow& a = r.trace[k - 1];
      const TraceRow& b = r.trace[k];
      if (a.pose.x != b.pose.x || a.pose.y != b.pose.y) continue;
      const ControllerState& from = controller.states[static_cast<std::size_t>(a.state)];
      const ControllerState& s = controller.states[static_cast<std::size_t>(b.state)];
      const std::size_t j = std::stoul(from.rank);
      if (goals[j](from.valuation, s.valuation)) continue;  // the goal met in place
      if (eager_layers.forced_progress(s.valuation, std::stoul(s.rank))) f.idle_forced += (b.time - a.time) / 3;
    }
  }
  return f;
}

// The first goal on a quiet run (no events), ranked by steps against by the map's distances:
// when it is reached, the path travelled to it, and goals reached in 10 minutes.
void routes(const std::string& source) {
  std::printf("\n| task (no events, 600 s) | first goal s, by steps | by distance | path to it, by steps | by distance "
              "| goals, by steps | by distance |\n|---|---|---|---|---|---|---|\n");
  for (const Task& t : std::vector<Task>{{"detour: patrol start and dock", source + "/tests/english/detour/patrol.spec", "start"},
                                         {"issue 27: patrol lab and ward1", source + "/tests/english/six_rooms/patrol.spec", "lobby"}}) {
    english::CompiledTask task = english::compile_task(t.spec_path);
    double first[2] = {-1, -1}, path[2] = {0, 0};
    std::size_t goals[2] = {0, 0};
    for (int by_distance = 0; by_distance < 2; ++by_distance) {
      english::CompiledTask variant = task;
      if (!by_distance) variant.spec.move_costs.clear();
      const RunSynthesis s = synthesize_for_run(variant.spec, {});
      ExplicitStrategy strategy(*s.result.controller);
      sim::SimulationOptions options;
      options.spec = &variant.spec;
      const ltlmop::RegionMap map(variant.decomposition.pieces);
      const sim::SimulationResult r = sim::simulate(
          strategy, task_execution_model(variant), map,
          sim::parse_scenario(R"({"duration": 600, "speed": 40, "start": {"region": ")" + t.start + R"("}})", "quiet.json"),
          options);
      goals[by_distance] = r.goals.size();
      if (r.goals.empty()) continue;
      // The first goal met after leaving the start (a goal met where the robot starts is no route).
      for (const auto& g : r.goals)
        if (g.time > 0.5) {
          first[by_distance] = g.time;
          break;
        }
      Pose last = r.trace.front().pose;
      for (const TraceRow& row : r.trace) {
        if (row.time > first[by_distance]) break;
        path[by_distance] += std::hypot(row.pose.x - last.x, row.pose.y - last.y);
        last = row.pose;
      }
    }
    std::printf("| %s | %.1f | %.1f | %.0f | %.0f | %zu | %zu |\n", t.name.c_str(), first[0], first[1], path[0], path[1],
                goals[0], goals[1]);
  }
}

int picture(const std::string& path) {
  const english::CompiledTask task = english::compile_task(std::string(MNEMO_SOURCE_DIR) + "/tests/english/six_rooms/patrol.spec");
  const ltlmop::RegionMap map(task.decomposition.pieces);
  std::vector<sim::SimulationResult> runs;
  for (StrategyKind kind : {StrategyKind::Standard, StrategyKind::Eager}) {
    RunSynthesisOptions options;
    options.strategy = kind;
    const RunSynthesis s = synthesize_for_run(task.spec, options);
    ExplicitStrategy strategy(*s.result.controller);
    ExecutionModel model = task_execution_model(task);
    model.keep_started_moves = kind == StrategyKind::Eager;
    sim::SimulationOptions sim_options;
    sim_options.spec = &task.spec;
    runs.push_back(sim::simulate(strategy, model, map,
                                 sim::parse_scenario(R"({"duration": 30, "speed": 40, "start": {"region": "lobby"}})", "none.json"),
                                 sim_options));
  }
  std::ofstream(path) << draw::paths_svg(
      map, {{"--strategy standard: to the lab, then waits there for the call (goals reached: " +
                 std::to_string(runs[0].goals.size()) + ")", &runs[0]},
            {"--strategy eager (the default): patrols lab and ward1 (goals reached: " + std::to_string(runs[1].goals.size()) +
                 ")", &runs[1]}});
  std::printf("wrote %s\n", path.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 && std::string(argv[1]) == "--picture") return picture(argv[2]);
  const std::string source = MNEMO_SOURCE_DIR;
  const std::string shared = argc > 1 ? argv[1] : source + "/../shared";
  std::vector<Task> tasks = {
      {"issue 27: patrol, infinitely often call", source + "/tests/english/six_rooms/patrol.spec", "lobby"},
      {"issue 27: stay until call, visit ward2", source + "/tests/english/six_rooms/after_call.spec", "lobby"},
      {"missions: stay in hall until go, patrol", source + "/bench/strategy_tasks/wait_go.spec", "hall"},
      {"missions: call -> office eventually, patrol", source + "/bench/strategy_tasks/call_office.spec", "hall"}};
  const std::string waiter = shared + "/corpus/ltlmop/robotWaiter/robotWaiter.spec";
  if (std::filesystem::exists(waiter)) tasks.push_back({"corpus: robotWaiter (infinitely often food_ready)", waiter, "kitchen"});
  std::printf("| task | goals/h standard | eager by steps | eager | idle-forced s/h standard | by steps | eager | "
              "re-choices/h standard | by steps | eager |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Task& t : tasks) {
    const english::CompiledTask task = english::compile_task(t.spec_path);
    english::CompiledTask by_steps_task = task;
    by_steps_task.spec.move_costs.clear();
    RunSynthesisOptions options;
    options.strategy = StrategyKind::Standard;
    const RunSynthesis standard = synthesize_for_run(task.spec, options);
    options.strategy = StrategyKind::Eager;
    const RunSynthesis eager = synthesize_for_run(task.spec, options);
    const RunSynthesis by_steps = synthesize_for_run(by_steps_task.spec, options);
    options.symbolic = true;
    RunSynthesis layers = synthesize_for_run(task.spec, options);
    if (!standard.result.controller || !eager.result.controller || !by_steps.result.controller || !layers.result.symbolic) {
      std::printf("| %s | unrealizable or too large | | | | | | | | |\n", t.name.c_str());
      continue;
    }
    const SymbolicStrategy forced(*layers.result.symbolic);
    const Figures s = run(task, *standard.result.controller, forced, StrategyKind::Standard, t.start);
    const Figures b = run(task, *by_steps.result.controller, forced, StrategyKind::Eager, t.start);
    const Figures e = run(task, *eager.result.controller, forced, StrategyKind::Eager, t.start);
    std::printf("| %s | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.1f | %.1f | %.1f |\n", t.name.c_str(), s.goals, b.goals,
                e.goals, s.idle_forced, b.idle_forced, e.idle_forced, s.rechoices, b.rechoices, e.rechoices);
  }
  routes(source);
}
