// `mnemo run TASK.spec --robot ROBOT.json [--out DIR] [--duration S] [--no-stay-there]
//  [--time-scale X] [--on-violation stop|wait] [--symbolic] [--bag FILE]`: compile, synthesize (robotics semantics) and execute
// the controller in real time on the robot ROBOT.json names (docs/robots.md), through the one run
// loop (exec/run.hpp), streaming trace.jsonl and writing the summary and pictures into DIR at the end.
//
// However the run ends (the duration, Ctrl-C, SIGTERM, a broken assumption, an error), the robot is
// stopped and every action set to its safe value. Exit codes: 0 the run ended by time or signal with
// the safety kept, 1 unrealizable, a broken assumption (unless --on-violation wait) or a monitored
// violation, 2 bad input (task, ROBOT.json, scenario) or a robot that is not ready in time.
#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/controllers.hpp"
#include "cli/load_spec.hpp"
#include "draw/outputs.hpp"
#include "english/compile.hpp"
#include "exec/run.hpp"
#include "exec/run_recorder.hpp"
#include "exec/task_model.hpp"
#include "robot/make_robot.hpp"
#include "robot/robot_run.hpp"
#include "robot/run_bag.hpp"
#include "sim/geometry.hpp"
#include "sim/places.hpp"
#include "sim/report.hpp"
#include "sim/simulate.hpp"

namespace mnemo::cli {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop.store(true); }

struct RunArgs {
  std::string spec, robot, out = "out/run", bag;
  std::optional<double> duration, time_scale;
  bool no_stay_there = false, symbolic = false;
  StrategyKind strategy = StrategyKind::Eager;
  std::string on_violation = "stop";
};

// Says on standard error what the robot and the run go through, as it happens.
class Narrator : public RunSink {
 public:
  explicit Narrator(bool stop_on_violation) : stop_(stop_on_violation) {}
  void on_hold(const Run&, double time, const std::string& reason) override {
    std::cerr << fmt::format("mnemo: t={:.2f}: holding: {}; the robot is stopped\n", time, reason);
    held_ = true;
  }
  void on_step(const Run&, const RunStep& step) override {
    if (held_) std::cerr << fmt::format("mnemo: t={:.2f}: resumed\n", step.row.time);
    held_ = false;
    if (!step.events.broken.empty() || (step.tick.stuck && !stuck_)) {
      broke = true;
      const Severity severity = stop_ ? Severity::Error : Severity::Warning;
      std::vector<std::string> notes;
      if (!step.events.warning.empty()) notes.push_back(step.events.warning);
      if (step.events.broken.empty())
        std::cerr << render({severity, {}, fmt::format("t={:.2f}: the readings break the task's assumptions", step.row.time), notes}, "mnemo");
      for (const BrokenAssumption& b : step.events.broken)
        std::cerr << render({severity, b.where,
                             fmt::format("t={:.2f}: the environment broke this assumption: {}", step.row.time, b.requirement),
                             notes});
      std::cerr << (stop_ ? "mnemo: stopping the run\n" : "mnemo: waiting (--on-violation wait)\n");
      if (stop_) g_stop.store(true);
    }
    stuck_ = step.tick.stuck;
    if (step.events.violation) violated = true;
  }
  bool broke = false, violated = false;

 private:
  bool stop_;
  bool held_ = false, stuck_ = false;
};

int run_run(const RunArgs& args) {
  english::CompileOptions compile_options;
  compile_options.stay_there = !args.no_stay_there;
  english::CompiledTask task = english::compile_task(args.spec, compile_options);
  report_warnings(task.warnings);
  // Everything about the robot is checked before the (longer) synthesis and before anything moves.
  const robot::RobotConfig config = robot::read_robot_config(args.robot);
  ExecutionModel model = task_execution_model(task);
  model.keep_started_moves = args.strategy == StrategyKind::Eager;  // standard: LTLMoP's re-choice too
  robot::check_robot_config(config, model);
  const decompose::Decomposition& d = task.decomposition;
  const std::vector<sim::Place> places = sim::places_of(d);
  const sim::MapGeometry geometry(d.pieces);
  std::unique_ptr<robot::Robot> robot = robot::make_robot(config, geometry, model, places);
  const robot::RobotRunSetup setup = robot::robot_run_setup(config, *robot, model);
  const double rate = setup.rate;
  const double duration = args.duration.value_or(setup.duration);
  if (duration > 0 && !sim::fits_one_run(duration, rate))
    throw InputError(SourceLocation{}, fmt::format("--duration {:g} is too long at {:g} ticks a second", duration, rate),
                     {fmt::format("expected at most {:g} s", static_cast<double>(sim::kMaxTicks) / rate)});
  std::filesystem::create_directories(args.out);
  if (!args.bag.empty() && !robot::ros1_built()) robot::make_bag_sink(args.bag);  // says why, before the synthesis

  RunnableOptions controller_options;
  controller_options.symbolic = args.symbolic;
  controller_options.strategy = args.strategy;
  RunnableController controller = runnable_controller(task.spec, controller_options);
  if (!controller.strategy) {
    std::cout << "RESULT: unrealizable\n";
    std::cerr << "mnemo: the task cannot be done; 'mnemo explain " << args.spec << "' says why\n";
    return static_cast<int>(ExitCode::Unrealizable);
  }
  if (!controller.note.empty()) std::cerr << "mnemo: " << controller.note << "\n";
  if (controller.table)
    std::cout << "RESULT: realizable (" << controller.table->states.size() << " controller states)" << std::endl;
  else
    std::cout << "RESULT: realizable (symbolic controller)" << std::endl;

  g_stop.store(false);
  if (auto missing = robot::wait_for_robot(*robot, config, &g_stop)) {
    robot->shutdown();
    throw InputError(config.where.count("url") ? config.where.at("url") : SourceLocation::whole_file(config.path),
                     "the robot is not ready: " + *missing, {"expected the robot to answer within a few seconds"});
  }
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);

  Run run(*controller.strategy, model, robot->handlers(), &task.spec);
  RunRecorder recorder;
  sim::TraceStream trace((std::filesystem::path(args.out) / "trace.jsonl").string(), d.pieces, places);
  Narrator narrator(args.on_violation == "stop");
  DriveOptions options;
  options.rate = rate;
  options.duration = duration;
  options.wall_clock = true;
  options.time_scale = args.time_scale.value_or(config.time_scale);
  options.stop = &g_stop;
  options.sinks = {&recorder, &trace, &narrator};
  std::unique_ptr<RunSink> bag = args.bag.empty() ? nullptr : robot::make_bag_sink(args.bag);
  if (bag) options.sinks.push_back(bag.get());
  const auto wall_start = std::chrono::steady_clock::now();
  robot::drive_robot(run, *robot, setup.start_where, options,
                     [](const std::string& line) { std::cerr << "mnemo: " << line << "\n"; });
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  std::cerr << "mnemo: the robot is stopped and every action is at its safe value\n";

  sim::SimulationResult result{std::move(recorder.result), places};
  result.duration = result.trace.empty() ? 0 : result.trace.back().time;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  std::cout << sim::summary_text(result, d.pieces);
  for (const std::string& file : draw::write_simulation_outputs(args.out, result, d)) std::cout << "wrote " << file << "\n";
  const bool failed = (narrator.broke && args.on_violation == "stop") || narrator.violated || !result.violations.empty();
  return static_cast<int>(failed ? ExitCode::Unrealizable : ExitCode::Ok);
}

}  // namespace

Command add_run_command(CLI::App& parent) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* app = parent.add_subcommand(
      "run", "compile, synthesize and execute a task in real time on a robot (rosbridge, jsonl or the simulator)");
  app->add_option("SPEC", args->spec, "the task (LTLMoP .spec)")->required();
  app->add_option("--robot", args->robot, "the robot and how each proposition reaches it (JSON; see docs/robots.md)")
      ->required();
  app->add_option("--out", args->out, "folder for trace.jsonl (streamed), summary.json, map.svg, timeline.svg")
      ->capture_default_str();
  app->add_option("--duration", args->duration, "seconds of run time (default: until Ctrl-C; sim: the scenario's)")
      ->check(CLI::PositiveNumber);
  app->add_option("--bag", args->bag,
                  "also record the run as a ROS 1 bag: pose, region, target region and every proposition (docs/robots.md)");
  app->add_flag("--no-stay-there", args->no_stay_there,
                "leave out the stay-there conditions, to show how memory is forgotten during motion");
  app->add_flag("--symbolic", args->symbolic, "run a symbolic controller (each move computed when needed)");
  add_strategy_option(app, args->strategy);
  app->add_option("--time-scale", args->time_scale, "run time per wall second (for a simulator or a stand-in robot)")
      ->check(CLI::PositiveNumber);
  app->add_option("--on-violation", args->on_violation,
                  "when the environment breaks an assumption: 'stop' (exit 1) or 'wait' for readings that fit")
      ->check(CLI::IsMember({"stop", "wait"}))
      ->capture_default_str();
  return {app, [args] { return run_run(*args); }};
}

}  // namespace mnemo::cli
