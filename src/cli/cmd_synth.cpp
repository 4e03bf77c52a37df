// `mnemo synth SPEC`: decide realizability and, when an output is asked for, write the controller.
//
// The controller is only extracted when some output file is requested (extraction costs time and
// memory on large specifications); without one, synth decides realizability alone. Every output is
// rendered in memory before the first is written, and each is written atomically, so that an
// unrealizable specification, bad input or an error leaves no output file behind.
#include <chrono>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "analysis/explain.hpp"
#include "analysis/problem.hpp"
#include "cli/commands.hpp"
#include "cli/load_spec.hpp"
#include "cli/outputs.hpp"
#include "io/aut.hpp"
#include "io/controller_json.hpp"
#include "io/dot.hpp"
#include "io/symbolic_file.hpp"
#include "io/text_file.hpp"
#include "synth/portfolio.hpp"
#include "synth/synthesis.hpp"

namespace mnemo::cli {

namespace {

struct SynthArgs {
  std::string spec;
  std::string aut, json, dot, symbolic;
  std::string semantics;
  bool realizability_only = false;
  bool stats = false;
  int jobs = 1;
  StrategyKind strategy = StrategyKind::Eager;
  std::size_t max_controller_size = SynthesisOptions{}.max_controller_size;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int run_synth(const SynthArgs& args) {
  using Clock = std::chrono::steady_clock;
  int to_stdout = (args.aut == "-") + (args.json == "-") + (args.dot == "-") + (args.symbolic == "-");
  if (to_stdout > 1)
    throw InputError(SourceLocation{}, "only one of --aut, --json, --dot, --symbolic can be '-' (standard output)");
  bool want_controller = !args.aut.empty() || !args.json.empty() || !args.dot.empty();
  bool want_symbolic = !args.symbolic.empty();
  for (const std::string* path : {&args.aut, &args.json, &args.dot, &args.symbolic}) check_writable(*path);
  // With a file on stdout, stdout holds that file alone and the result line moves to stderr.
  std::ostream& report = to_stdout ? std::cerr : std::cout;

  auto start = Clock::now();
  LoadedSpec loaded = load_spec(args.spec);
  double parse_time = seconds_since(start);

  SynthesisOptions options;
  options.semantics = chosen_semantics(args.semantics, loaded.default_semantics);
  options.extract_controller = want_controller;
  options.symbolic_controller = want_symbolic;
  options.max_controller_size = args.max_controller_size;
  options.strategy = args.strategy;
  PortfolioOptions portfolio;
  portfolio.configurations = portfolio_configurations(options, args.jobs);
  start = Clock::now();
  SynthesisResult result;
  try {
    result = synthesize_portfolio(loaded.spec, portfolio);
  } catch (const ControllerTooLarge&) {
    report << "RESULT: realizable\n";  // the verdict stands; only the controller is out of reach
    throw;
  }
  double synthesis_time = seconds_since(start);

  std::size_t symbolic_bytes = 0;
  auto print_stats = [&](double write_time) {
    if (!args.stats) return;
    std::cerr << fmt::format("stat time.parse {:.6f}\nstat time.synthesis {:.6f}\n", parse_time, synthesis_time);
    if (write_time >= 0) std::cerr << fmt::format("stat time.write {:.6f}\n", write_time);
    std::cerr << fmt::format("stat spec.inputs {}\nstat spec.outputs {}\n", loaded.spec.inputs().size(),
                             loaded.spec.outputs().size());
    if (result.symbolic) std::cerr << fmt::format("stat symbolic.file_bytes {}\n", symbolic_bytes);
    if (result.controller) {
      std::size_t transitions = 0;
      for (const ControllerState& s : result.controller->states) transitions += s.successors.size();
      std::cerr << fmt::format("stat controller.states {}\nstat controller.transitions {}\n",
                               result.controller->states.size(), transitions);
    }
    for (const SynthesisStat& s : result.stats) std::cerr << fmt::format("stat {} {}\n", s.name, s.value);
  };

  if (!result.realizable) {
    report << "RESULT: unrealizable\n";
    // Say why, in the user's sentences (the cause and a core); a bare verdict was asked for otherwise.
    if (!args.realizability_only) {
      analysis::Problem problem = analysis::load_problem(args.spec);
      problem.semantics = options.semantics;
      report << analysis::unrealizability_report(problem);
    }
    print_stats(-1);
    return static_cast<int>(ExitCode::Unrealizable);
  }
  if (!want_controller && !want_symbolic) {
    report << "RESULT: realizable\n";
    print_stats(-1);
    return static_cast<int>(ExitCode::Ok);
  }
  if (want_controller && !result.controller)
    throw std::logic_error("synthesis found the specification realizable but returned no controller");
  if (want_symbolic && !result.symbolic)
    throw std::logic_error("synthesis found the specification realizable but returned no symbolic controller");

  start = Clock::now();
  Controller empty;
  Controller& controller = result.controller ? *result.controller : empty;
  if (controller.num_inputs == 0 && controller.variables == loaded.spec.names())
    controller.num_inputs = loaded.spec.inputs().size();
  std::vector<Output> outputs;
  if (!args.aut.empty()) outputs.push_back({args.aut, write_aut(controller)});
  if (!args.json.empty()) outputs.push_back({args.json, write_controller_json(controller)});
  if (!args.dot.empty()) outputs.push_back({args.dot, write_dot(controller)});
  if (want_symbolic) {
    outputs.push_back({args.symbolic, write_symbolic_file(*result.symbolic)});
    symbolic_bytes = outputs.back().content.size();
  }
  write_all(outputs);
  std::string stdout_content;
  for (const Output& out : outputs)
    if (out.path == "-") stdout_content = out.content;
  double write_time = seconds_since(start);

  report << "RESULT: realizable\n";
  std::size_t transitions = 0;
  for (const ControllerState& s : controller.states) transitions += s.successors.size();
  for (const Output& out : outputs) {
    if (out.path == "-") continue;
    if (want_symbolic && out.path == args.symbolic)
      std::cerr << fmt::format("wrote {} (symbolic: {} BDD nodes, {} goals, {} bytes)\n", out.path,
                               result.symbolic->nodes.size(), result.symbolic->goals.size(), out.content.size());
    else
      std::cerr << fmt::format("wrote {} ({} states, {} transitions)\n", out.path, controller.states.size(), transitions);
  }
  std::cout << stdout_content << std::flush;
  print_stats(write_time);
  return static_cast<int>(ExitCode::Ok);
}

}  // namespace

Command add_synth_command(CLI::App& parent) {
  auto args = std::make_shared<SynthArgs>();
  CLI::App* app = parent.add_subcommand(
      "synth",
      "Synthesize a controller for a GR(1) specification. Prints 'RESULT: realizable' (exit 0) or "
      "'RESULT: unrealizable' (exit 1); bad input: exit 2. Without an output option only realizability is decided.");
  app->add_option("SPEC", args->spec, "the specification (.slugsin, or an LTLMoP .spec task)")->required();
  auto* aut = app->add_option("--aut", args->aut, "write the controller in .aut format ('-': standard output)");
  auto* json = app->add_option("--json", args->json, "write the controller as JSON, slugs' --jsonOutput shape ('-': stdout)");
  auto* dot = app->add_option("--dot", args->dot, "write the controller as a Graphviz graph ('-': stdout)");
  auto* symbolic = app->add_option("--symbolic", args->symbolic,
                                   "write the controller symbolically (BDDs, docs/symbolic.md), for 'mnemo execute', "
                                   "'verify' and 'simulate --symbolic'; every realizable specification has one ('-': stdout)");
  add_semantics_option(app, args->semantics);
  app->add_flag("--realizability-only", args->realizability_only,
                "decide realizability only (the default without output options)")
      ->excludes(aut)
      ->excludes(json)
      ->excludes(dot)
      ->excludes(symbolic);
  app->add_option("--jobs", args->jobs,
                  "processes racing different engine configurations, the first answer kept (a second starts "
                  "after 1 s without an answer); default 1")
      ->check(CLI::Range(1, 64));
  app->add_option("--max-controller-size", args->max_controller_size,
                  "stop extraction past this many states and transitions together (exit 4); default " +
                      std::to_string(args->max_controller_size))
      ->check(CLI::PositiveNumber);
  add_strategy_option(app, args->strategy);
  app->add_flag("--stats", args->stats, "print times per phase and the engine's figures on stderr, one 'stat NAME VALUE' a line");
  return {app, [args] { return run_synth(*args); }};
}

}  // namespace mnemo::cli
