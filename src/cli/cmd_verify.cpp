// `mnemo verify SPEC AUT`: check that an explicit controller implements a specification.
//
// A symbolic controller (synth --symbolic) is checked on BDDs (synth/symbolic_verify.hpp): its
// sets must be a sound rank certificate for the specification.
//
// The .aut file may come from mnemo, slugs or LTLMoP; its columns are matched to the specification's
// propositions by name, so a column order other than the specification's is fine, and a missing
// proposition is bad input (exit 2), not a violation.
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/load_spec.hpp"
#include "explicit/explicit.hpp"
#include "io/aut.hpp"
#include "io/symbolic_file.hpp"
#include "io/text_file.hpp"
#include "synth/symbolic_verify.hpp"

namespace mnemo::cli {

namespace {

struct VerifyArgs {
  std::string spec;
  std::string aut;
  std::string semantics;
};

// The first state line of the file, for pointing at its list of columns.
SourceLocation first_state_line(const std::string& path, const std::string& text) {
  std::size_t start = text.find("State");
  if (start == std::string::npos) return SourceLocation::whole_file(path);
  std::size_t line_start = text.rfind('\n', start);
  line_start = line_start == std::string::npos ? 0 : line_start + 1;
  int line = 1;
  for (std::size_t i = 0; i < line_start; ++i) line += text[i] == '\n';
  std::size_t end = text.find('\n', start);
  std::string line_text = text.substr(line_start, end == std::string::npos ? std::string::npos : end - line_start);
  if (!line_text.empty() && line_text.back() == '\r') line_text.pop_back();
  std::size_t bracket = line_text.find('<');
  int column = bracket == std::string::npos ? 0 : static_cast<int>(bracket) + 1;
  return SourceLocation{path, line, column, 1, line_text};
}

int run_verify(const VerifyArgs& args) {
  LoadedSpec loaded = load_spec(args.spec);
  const Gr1Spec& spec = loaded.spec;
  std::string aut_text = read_text_file(args.aut);
  const InitSemantics semantics = chosen_semantics(args.semantics, loaded.default_semantics);
  if (looks_symbolic(aut_text)) {
    const SymbolicController symbolic = parse_symbolic_file(aut_text, args.aut);
    const SymbolicVerifyResult result = verify_symbolic(spec, symbolic, semantics, args.aut);
    if (!result.ok) {
      std::cout << "VIOLATION: " << result.violation << "\n";
      return static_cast<int>(ExitCode::Unrealizable);
    }
    std::cout << "VERIFIED: " << args.aut << " (symbolic: " << symbolic.nodes.size() << " BDD nodes, "
              << symbolic.goals.size() << " goals) implements " << args.spec << "\n";
    return static_cast<int>(ExitCode::Ok);
  }
  Controller controller = parse_aut(aut_text, args.aut);

  if (controller.states.empty()) {
    controller.variables = spec.names();  // no states: nothing to match, let the verifier judge
  } else {
    for (const Variable& v : spec.variables) {
      if (controller.column(v.name)) continue;
      std::vector<std::string> notes = {"the controller must have a column for every proposition of " + args.spec};
      std::string near = closest_name(v.name, controller.variables);
      if (!near.empty()) notes.push_back("the controller has '" + near + "'");
      throw InputError(first_state_line(args.aut, aut_text),
                       std::string(v.owner == Owner::Env ? "input" : "output") + " '" + v.name +
                           "' of the specification is not a column of the controller",
                       notes);
    }
  }
  // The .aut format does not say which columns are inputs; the specification does.
  std::vector<int> inputs = spec.inputs();
  bool inputs_first = inputs.size() <= controller.variables.size();
  for (std::size_t i = 0; inputs_first && i < inputs.size(); ++i)
    inputs_first = controller.variables[i] == spec.variables[static_cast<std::size_t>(inputs[i])].name;
  if (inputs_first) controller.num_inputs = inputs.size();

  VerifyResult result = verify_controller(spec, controller, semantics);
  if (!result.ok) {
    std::cout << "VIOLATION: " << result.violation << "\n";
    return static_cast<int>(ExitCode::Unrealizable);
  }
  std::size_t transitions = 0;
  for (const ControllerState& s : controller.states) transitions += s.successors.size();
  std::cout << "VERIFIED: " << args.aut << " (" << controller.states.size() << " states, " << transitions
            << " transitions) implements " << args.spec << "\n";
  return static_cast<int>(ExitCode::Ok);
}

}  // namespace

Command add_verify_command(CLI::App& parent) {
  auto args = std::make_shared<VerifyArgs>();
  CLI::App* app = parent.add_subcommand(
      "verify",
      "Check that a controller (.aut from mnemo, slugs or LTLMoP, or a symbolic one from 'synth --symbolic') "
      "implements a specification. Prints "
      "'VERIFIED: ...' (exit 0) or 'VIOLATION: <the first violation>' (exit 1); bad input: exit 2.");
  app->add_option("SPEC", args->spec, "the specification (.slugsin, or an LTLMoP .spec task)")->required();
  app->add_option("AUT", args->aut, "the controller (.aut, or a symbolic controller file)")->required();
  add_semantics_option(app, args->semantics);
  return {app, [args] { return run_verify(*args); }};
}

}  // namespace mnemo::cli
