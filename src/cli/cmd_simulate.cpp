// `mnemo simulate SPEC.spec --scenario FILE [--seed N] [--duration S] [--no-stay-there] [--realtime]
//  --out DIR`: compile, synthesize (robotics semantics, as LTLMoP) and run the controller as a hybrid
// controller on the simulated robot, writing the trace, the summary and both pictures into DIR.
//
// The controller is explicit unless --symbolic asks for the symbolic one, or the explicit one would
// be over --max-controller-size (then the symbolic one runs, and standard error says so).
//
// Exit codes: 0 the run finished without a safety violation, 1 the task is unrealizable or the
// runtime monitor saw a violation, 2 bad input (spec, map or scenario).
#include <iostream>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/controllers.hpp"
#include "cli/load_spec.hpp"
#include "draw/outputs.hpp"
#include "english/compile.hpp"
#include "exec/task_model.hpp"
#include "sim/geometry.hpp"
#include "sim/places.hpp"
#include "sim/report.hpp"
#include "sim/scenario.hpp"
#include "sim/simulate.hpp"
#include "synth/synthesis.hpp"

namespace mnemo::cli {

namespace {

struct SimulateArgs {
  std::string spec, scenario, out;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration;
  bool no_stay_there = false;
  bool realtime = false;
  bool symbolic = false;
  StrategyKind strategy = StrategyKind::Eager;
  std::size_t max_controller_size = SynthesisOptions{}.max_controller_size;
};

int run_simulate(const SimulateArgs& args) {
  english::CompileOptions compile_options;
  compile_options.stay_there = !args.no_stay_there;
  english::CompiledTask task = english::compile_task(args.spec, compile_options);
  report_warnings(task.warnings);
  // Read the scenario before the (longer) synthesis, so that its errors come at once.
  sim::Scenario scenario = sim::read_scenario(args.scenario);
  // The scenario's own duration was checked as it was read; one from the command line is checked
  // here, against the scenario's rate, rather than after the synthesis.
  if (args.duration && !sim::fits_one_run(*args.duration, scenario.rate))
    throw InputError(SourceLocation{},
                     fmt::format("--duration {:g} is too long: {:g} ticks at the scenario's rate of {:g} a second",
                                 *args.duration, *args.duration * scenario.rate, scenario.rate),
                     {fmt::format("expected at most {:g} s (a run has at most {} ticks)",
                                  static_cast<double>(sim::kMaxTicks) / scenario.rate, sim::kMaxTicks)});
  // The controller runs on the pieces of the map (regions may overlap; locatives and the free
  // space `others` are pieces of their own); the scenario names the user's places over them.
  const decompose::Decomposition& d = task.decomposition;
  const std::vector<sim::Place> places = sim::places_of(d);
  ExecutionModel model = task_execution_model(task);
  model.keep_started_moves = args.strategy == StrategyKind::Eager;  // standard: LTLMoP's re-choice too
  {  // the scenario's names and start, checked before the synthesis too
    sim::Scenario probe = scenario;
    const sim::MapGeometry geometry(d.pieces);
    sim::check_scenario(probe, model, geometry, places);
  }

  RunnableOptions runnable;
  runnable.semantics = InitSemantics::Robotics;
  runnable.symbolic = args.symbolic;
  runnable.strategy = args.strategy;
  runnable.max_controller_size = args.max_controller_size;
  RunnableController controller = runnable_controller(task.spec, runnable);
  if (!controller.strategy) {
    std::cout << "RESULT: unrealizable\n";
    std::cerr << "mnemo: the task cannot be done; 'mnemo explain " << args.spec << "' says why\n";
    return static_cast<int>(ExitCode::Unrealizable);
  }
  if (!controller.note.empty()) std::cerr << "mnemo: " << controller.note << "\n";
  if (controller.table) std::cout << "RESULT: realizable (" << controller.table->states.size() << " controller states)\n";
  else std::cout << "RESULT: realizable (symbolic controller)\n";

  sim::SimulationOptions options;
  options.seed = args.seed;
  options.duration = args.duration;
  options.realtime = args.realtime;
  options.spec = &task.spec;
  options.places = &places;
  sim::SimulationResult run =
      sim::simulate(*controller.strategy, model, d.pieces, std::move(scenario), options);

  std::cout << sim::summary_text(run, d.pieces);
  for (const std::string& file : draw::write_simulation_outputs(args.out, run, d)) std::cout << "wrote " << file << "\n";
  return static_cast<int>(run.violations.empty() ? ExitCode::Ok : ExitCode::Unrealizable);
}

}  // namespace

Command add_simulate_command(CLI::App& parent) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* app = parent.add_subcommand(
      "simulate", "compile, synthesize and run a task on the simulated robot; write trace, summary and pictures");
  app->add_option("SPEC", args->spec, "the task (LTLMoP .spec)")->required();
  app->add_option("--scenario", args->scenario, "the sensors' story (JSON; see docs/scenario.md)")->required();
  app->add_option("--out", args->out, "folder for trace.jsonl, summary.json, map.svg, timeline.svg")->required();
  app->add_option("--seed", args->seed, "seed of the scenario's random pulses (default: the scenario's)");
  app->add_option("--duration", args->duration, "simulated seconds (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  app->add_flag("--no-stay-there", args->no_stay_there,
                "leave out the stay-there conditions, to show how memory is forgotten during motion");
  app->add_flag("--realtime", args->realtime, "run at the speed of the wall clock, for watching");
  app->add_flag("--symbolic", args->symbolic,
                "run the symbolic controller (moves computed as they are needed) instead of the explicit one");
  add_strategy_option(app, args->strategy);
  app->add_option("--max-controller-size", args->max_controller_size,
                  "past this many explicit states and transitions, run the symbolic controller instead; default " +
                      std::to_string(args->max_controller_size))
      ->check(CLI::PositiveNumber);
  return {app, [args] { return run_simulate(*args); }};
}

}  // namespace mnemo::cli
