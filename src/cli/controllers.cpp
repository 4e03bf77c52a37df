#include "cli/controllers.hpp"

#include <fmt/format.h>

#include "automaton/explicit_strategy.hpp"
#include "diag/diagnostic.hpp"
#include "io/aut.hpp"
#include "io/controller_json.hpp"
#include "io/symbolic_file.hpp"
#include "io/text_file.hpp"
#include "synth/symbolic_strategy.hpp"
#include "synth/run_synthesis.hpp"

namespace mnemo::cli {

namespace {

RunnableController explicit_controller(Controller controller) {
  RunnableController out;
  out.table = std::make_unique<Controller>(std::move(controller));
  out.strategy = std::make_unique<ExplicitStrategy>(*out.table);
  return out;
}

}  // namespace

RunnableController read_controller(const std::string& path, const Gr1Spec* spec) {
  const std::string text = read_text_file(path);
  if (looks_symbolic(text)) {
    RunnableController out;
    out.strategy = std::make_unique<SymbolicStrategy>(parse_symbolic_file(text, path));
    return out;
  }
  const bool json = text.find_first_not_of(" \t\r\n") != std::string::npos && text[text.find_first_not_of(" \t\r\n")] == '{';
  Controller controller = json ? parse_controller_json(text, path) : parse_aut(text, path);
  if (json && spec == nullptr && controller.num_inputs > 0) {  // mnemo's JSON says which columns are inputs
    try {
      return explicit_controller(std::move(controller));
    } catch (const std::invalid_argument& e) {
      throw InputError(SourceLocation::whole_file(path), e.what());
    }
  }
  if (spec == nullptr)
    throw InputError(SourceLocation::whole_file(path), "an .aut controller does not say which of its columns are inputs",
                     {"give the specification with --spec"});
  // The columns must be the specification's, inputs first (as mnemo, slugs and LTLMoP write them).
  const std::vector<std::string> names = spec->names();
  if (!controller.states.empty() && controller.variables != names)
    throw InputError(SourceLocation::whole_file(path), "the controller's columns are not the specification's",
                     {fmt::format("expected, in this order: {}", fmt::join(names, " "))});
  controller.variables = names;
  if (!json || controller.num_inputs == 0) controller.num_inputs = spec->inputs().size();
  if (controller.num_inputs != spec->inputs().size())
    throw InputError(SourceLocation::whole_file(path), "the controller's inputs are not the specification's");
  try {
    return explicit_controller(std::move(controller));
  } catch (const std::invalid_argument& e) {
    throw InputError(SourceLocation::whole_file(path), e.what());
  }
}

RunnableController runnable_controller(const Gr1Spec& spec, const RunnableOptions& options) {
  RunSynthesis run = synthesize_for_run(spec, options);
  RunnableController out;
  if (!run.result.realizable) return out;
  if (run.result.symbolic)
    out.strategy = std::make_unique<SymbolicStrategy>(*run.result.symbolic);
  else
    out = explicit_controller(std::move(*run.result.controller));
  if (run.too_large)
    out.note = fmt::format("the explicit controller is over --max-controller-size ({}); running the symbolic controller",
                           options.max_controller_size);
  return out;
}

}  // namespace mnemo::cli
