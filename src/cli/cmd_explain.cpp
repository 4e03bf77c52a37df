// `mnemo explain SPEC [--counterstrategy FILE] [--json] [--semantics ...]`: why a specification
// cannot be synthesized, in the user's own sentences (src/analysis/explain.hpp): the cause, the
// core of sentences to blame, and the environment's winning strategy with a play of it.
//
// Exit code as `mnemo synth`: 0 realizable (a warning when only because the assumptions cannot
// hold), 1 unrealizable, 2 bad input. The counterstrategy file is written only when unrealizable:
// `.json` in the controller JSON shape, anything else as `.aut` with JTLV's `(i,j)` ranks.
// `--fix` adds the repairs (src/analysis/repair.hpp), each checked; `--fix-out FILE` writes the task
// with the first one applied (all-or-nothing, and only when there is one: else exit 1, no file).
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "analysis/explain.hpp"
#include "analysis/repair.hpp"
#include "cli/commands.hpp"
#include "cli/load_spec.hpp"
#include "io/aut.hpp"
#include "io/controller_json.hpp"
#include "io/text_file.hpp"

namespace mnemo::cli {

namespace {

struct ExplainArgs {
  std::string spec;
  std::string counterstrategy;
  std::string semantics;
  bool json = false;
  bool no_core = false;
  bool fix = false;
  std::string fix_out;
};

int run_explain(const ExplainArgs& args) {
  analysis::Problem problem = analysis::load_problem(args.spec);
  report_warnings(problem.warnings);  // as compile and synth do: no CompileOption ignored in silence
  problem.semantics = chosen_semantics(args.semantics, problem.semantics);
  analysis::ExplainOptions options;
  options.find_core = !args.no_core;
  analysis::Explanation e = analysis::explain(problem, options);
  if (!args.counterstrategy.empty() && e.counterstrategy) {
    const Controller& c = e.counterstrategy->automaton;
    bool json = std::filesystem::path(args.counterstrategy).extension() == ".json";
    write_text_file(args.counterstrategy, json ? write_controller_json(c) : write_aut(c));
    std::cerr << "wrote " << args.counterstrategy << " (" << c.states.size() << " states)\n";
  }
  if (!args.fix && args.fix_out.empty()) {
    std::cout << (args.json ? analysis::explanation_json(problem, e) : analysis::explanation_text(problem, e));
    return static_cast<int>(e.classification.realizable ? ExitCode::Ok : ExitCode::Unrealizable);
  }
  const std::string text = read_text_file(args.spec);
  const analysis::RepairReport repairs = analysis::find_repairs(problem, e, text, analysis::reread_as_file(problem));
  if (args.json) {
    nlohmann::json j = nlohmann::json::parse(analysis::explanation_json(problem, e));
    j["repair"] = analysis::repairs_json(problem, repairs);
    std::cout << j.dump(1) << "\n";
  } else {
    std::cout << analysis::explanation_text(problem, e) << analysis::repairs_text(problem, repairs);
  }
  if (!args.fix_out.empty()) {
    if (repairs.repairs.empty()) {
      std::cerr << "no repair to write: " << args.fix_out << " was not written\n";
    } else {
      write_text_file(args.fix_out, analysis::repaired_text(text, repairs.repairs.front()));
      std::cerr << "wrote " << args.fix_out << " (the task with repair 1)\n";
    }
  }
  return static_cast<int>(e.classification.realizable ? ExitCode::Ok : ExitCode::Unrealizable);
}

}  // namespace

Command add_explain_command(CLI::App& parent) {
  auto args = std::make_shared<ExplainArgs>();
  CLI::App* app = parent.add_subcommand(
      "explain", "say why a specification cannot be synthesized: the cause, the sentences to blame (a core), "
                 "and how the environment wins (a counterstrategy)");
  app->add_option("SPEC", args->spec, "the specification (.slugsin, or an LTLMoP .spec task)")->required();
  app->add_option("--counterstrategy", args->counterstrategy,
                  "write the environment's winning strategy here when unrealizable (.aut, or .json)");
  app->add_flag("--json", args->json, "print the explanation as JSON, for tools");
  app->add_flag("--no-core", args->no_core, "skip the search for the core (classification and play only)");
  app->add_flag("--fix", args->fix,
                "also list repairs, best first, each checked: environment assumptions in the task's own "
                "sentences, or weakenings of the goals where no assumption can help");
  app->add_option("--fix-out", args->fix_out,
                  "write the task with the first repair applied here (implies --fix; every original line kept)");
  add_semantics_option(app, args->semantics);
  return {app, [args] { return run_explain(*args); }};
}

}  // namespace mnemo::cli
