// `mnemo check SPEC [--json] [--werror] [--semantics ...]`: what may be wrong with a task even when
// it is realizable (issue 19): every check of analysis/checks/checks.hpp, each finding printed
// through the one diagnostics renderer as `file:line:col: warning: <what> [<check-id>]` with its
// notes, then a count.
//
// An unrealizable specification first gets the report `mnemo synth` prints for it (the cause and the
// core, analysis/explain.hpp), then the findings of the checks that still apply. Exit 0; 1 when
// unrealizable, or with --werror when there is a warning; 2 bad input.
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "analysis/checks/checks.hpp"
#include "analysis/checks/finding_json.hpp"
#include "analysis/explain.hpp"
#include "analysis/game_checks.hpp"
#include "analysis/sentence_game.hpp"
#include "cli/commands.hpp"
#include "cli/load_spec.hpp"

namespace mnemo::cli {

namespace {

struct CheckArgs {
  std::string spec;
  std::string semantics;
  bool json = false;
  bool werror = false;
};

bool is_realizable(const analysis::Problem& problem) {
  analysis::SentenceGame game(problem);  // destroyed before the checks make their own
  return analysis::realizable(game.game(), problem.semantics);
}

// The finding as the user reads it: the check's id after the message, to look the check up by.
Diagnostic with_id(const analysis::Finding& f) {
  Diagnostic shown = f.diagnostic;
  shown.message += " [" + f.check + "]";
  return shown;
}

std::string count_line(std::size_t n) {
  if (n == 0) return "no warnings";
  return std::to_string(n) + (n == 1 ? " warning" : " warnings");
}

int run_check(const CheckArgs& args) {
  analysis::Problem problem = analysis::load_problem(args.spec);
  report_warnings(problem.warnings);
  problem.semantics = chosen_semantics(args.semantics, problem.semantics);
  const bool realizable = is_realizable(problem);
  std::optional<analysis::Explanation> why;
  if (!realizable) {
    analysis::ExplainOptions options;  // what synth reports: the cause and the core, no counterstrategy
    options.counterstrategy = false;
    why = analysis::explain(problem, options);
  }
  const std::vector<analysis::Finding> findings = analysis::run_checks(problem);

  if (args.json) {
    nlohmann::json j;
    j["realizable"] = realizable;
    if (why) j["unrealizable"] = nlohmann::json::parse(analysis::explanation_json(problem, *why));
    nlohmann::json list = nlohmann::json::array();
    for (const analysis::Finding& f : findings) list.push_back(analysis::finding_json(problem, f));
    j["findings"] = list;
    j["count"] = findings.size();
    std::cout << j.dump(1) << "\n";
  } else {
    if (why) std::cout << analysis::explanation_text(problem, *why);
    for (const analysis::Finding& f : findings) std::cout << render(with_id(f));
    std::cout << count_line(findings.size()) << "\n";
  }
  if (!realizable) return static_cast<int>(ExitCode::Unrealizable);
  return static_cast<int>(args.werror && !findings.empty() ? ExitCode::Unrealizable : ExitCode::Ok);
}

}  // namespace

Command add_check_command(CLI::App& parent) {
  auto args = std::make_shared<CheckArgs>();
  std::string ids;
  for (const analysis::CheckInfo& c : analysis::all_checks())
    ids += std::string("\n  ") + c.id + ": " + c.summary;
  CLI::App* app = parent.add_subcommand(
      "check", "find what may be wrong with a task even when it is realizable; each finding is a warning "
               "'file:line:col: warning: ... [check-id]'. Exit 0; 1 when unrealizable or, with --werror, "
               "when there is a warning; 2 bad input. The checks:" + ids);
  app->add_option("SPEC", args->spec, "the specification (.slugsin, or an LTLMoP .spec task)")->required();
  app->add_flag("--json", args->json, "print the findings as JSON, for tools");
  app->add_flag("--werror", args->werror, "exit 1 when there is any warning");
  add_semantics_option(app, args->semantics);
  return {app, [args] { return run_check(*args); }};
}

}  // namespace mnemo::cli
