#include "synth/run_synthesis.hpp"

namespace mnemo {

RunSynthesis synthesize_for_run(const Gr1Spec& spec, const RunSynthesisOptions& options) {
  SynthesisOptions synthesis;
  synthesis.semantics = options.semantics;
  synthesis.max_controller_size = options.max_controller_size;
  synthesis.extract_controller = !options.symbolic;
  synthesis.symbolic_controller = options.symbolic;
  synthesis.strategy = options.strategy;
  RunSynthesis out;
  try {
    out.result = synthesize(spec, synthesis);
  } catch (const ControllerTooLarge&) {
    out.too_large = true;
    synthesis.extract_controller = false;
    synthesis.symbolic_controller = true;
    out.result = synthesize(spec, synthesis);
  }
  if (out.result.controller) out.result.controller->num_inputs = spec.inputs().size();
  return out;
}

}  // namespace mnemo
