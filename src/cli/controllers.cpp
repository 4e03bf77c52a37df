#include "cli/controllers.hpp"

#include <fmt/format.h>

#include "automaton/explicit_strategy.hpp"
#include "diag/diagnostic.hpp"
#include "io/aut.hpp"
#include "io/controller_json.hpp"
#include "io/symbolic_file.hpp"
#include "io/text_file.hpp"
#include "synth/symbolic_strategy.hpp"
#include "synth/synthesis.hpp"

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
  SynthesisOptions synthesis;
  synthesis.semantics = options.semantics;
  synthesis.max_controller_size = options.max_controller_size;
  synthesis.extract_controller = !options.symbolic;
  synthesis.symbolic_controller = options.symbolic;
  std::string note;
  SynthesisResult result;
  try {
    result = synthesize(spec, synthesis);
  } catch (const ControllerTooLarge& e) {
    note = fmt::format("the explicit controller is over --max-controller-size ({}); running the symbolic controller",
                       e.bound);
    synthesis.extract_controller = false;
    synthesis.symbolic_controller = true;
    result = synthesize(spec, synthesis);
  }
  RunnableController out;
  if (!result.realizable) return out;
  if (result.symbolic) {
    out.strategy = std::make_unique<SymbolicStrategy>(*result.symbolic);
  } else {
    Controller& c = *result.controller;
    c.num_inputs = spec.inputs().size();
    out = explicit_controller(std::move(c));
  }
  out.note = note;
  return out;
}

}  // namespace mnemo::cli
