// `mnemo play SPEC [--script FILE] [--seed N] [--max-steps N]`: the task played in the terminal,
// one move a line (src/analysis/play_session.hpp). Realizable: the user is the environment and the
// controller (cli/controllers.hpp: explicit, or symbolic when too large) answers; unrealizable: the
// user is the robot against the environment's counterstrategy.
//
// Exit 0 when the play ends (the input, `quit`, the loop, --max-steps), 2 for bad input.
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <memory>

#include "analysis/environment_game.hpp"
#include "analysis/robot_game.hpp"
#include "cli/commands.hpp"
#include "cli/controllers.hpp"
#include "cli/load_spec.hpp"
#include "diag/diagnostic.hpp"

namespace mnemo::cli {

namespace {

struct PlayArgs {
  std::string spec, script, semantics;
  std::uint64_t seed = 1;
  std::size_t max_steps = 200;
  bool symbolic = false;
  StrategyKind strategy = StrategyKind::Eager;
};

int run_play(const PlayArgs& args) {
  analysis::Problem problem = analysis::load_problem(args.spec);
  report_warnings(problem.warnings);
  problem.semantics = chosen_semantics(args.semantics, problem.semantics);
  std::ifstream script;
  if (!args.script.empty()) {
    script.open(args.script);
    if (!script) throw InputError(SourceLocation::whole_file(args.script), "cannot read the script file");
  }
  std::istream& in = args.script.empty() ? std::cin : script;
  analysis::SessionOptions session;
  session.max_steps = args.max_steps;
  session.echo = !args.script.empty() || !::isatty(STDIN_FILENO);  // a transcript reads as a dialogue
  RunnableOptions options;
  options.semantics = problem.semantics;
  options.symbolic = args.symbolic;
  options.strategy = args.strategy;
  RunnableController controller = runnable_controller(problem.spec, options);
  if (!controller.note.empty()) std::cerr << "mnemo: " << controller.note << "\n";
  if (controller.strategy) {
    analysis::EnvironmentGame game(problem, *controller.strategy, args.seed);
    analysis::play_session(game, in, std::cout, session);
  } else {
    analysis::RobotGame game(problem, args.seed);
    analysis::play_session(game, in, std::cout, session);
  }
  std::cout << std::flush;
  return static_cast<int>(ExitCode::Ok);
}

}  // namespace

Command add_play_command(CLI::App& parent) {
  auto args = std::make_shared<PlayArgs>();
  CLI::App* app = parent.add_subcommand(
      "play", "play a task in the terminal, one move a line: realizable, you are the environment and the "
              "controller answers; unrealizable, you are the robot against the environment's counterstrategy");
  app->add_option("SPEC", args->spec, "the specification (.slugsin, or an LTLMoP .spec task)")->required();
  app->add_option("--script", args->script, "read the moves from this file instead of standard input");
  app->add_option("--seed", args->seed, "seed of the 'random' move; default 1");
  app->add_option("--max-steps", args->max_steps, "stop after this many moves; default 200")->check(CLI::PositiveNumber);
  add_strategy_option(app, args->strategy);
  app->add_flag("--symbolic", args->symbolic, "play against the symbolic controller even when the explicit one fits");
  add_semantics_option(app, args->semantics);
  return {app, [args] { return run_play(*args); }};
}

}  // namespace mnemo::cli
