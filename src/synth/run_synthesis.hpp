// Synthesis for a run: the explicit controller when it fits, else the symbolic one.
//
// A run (`mnemo simulate`, `run`, `execute`, the studio's live run) needs a controller, of either
// kind (automaton/strategy.hpp). It gets the explicit one unless it asks for a symbolic one or the
// explicit one is over `max_controller_size` states and transitions; then the fixpoint is solved
// again keeping the strategy symbolically (synth/symbolic_export.hpp), which every realizable
// specification has, of the fixpoint's size.
#pragma once

#include <cstddef>
#include "synth/synthesis.hpp"

namespace mnemo {

struct RunSynthesisOptions {
  InitSemantics semantics = InitSemantics::Robotics;
  bool symbolic = false;  // a symbolic controller even when the explicit one would fit
  std::size_t max_controller_size = 100'000'000;
  StrategyKind strategy = StrategyKind::Eager;
};

struct RunSynthesis {
  SynthesisResult result;  // realizable, with exactly one of controller and symbolic when it is
  bool too_large = false;  // symbolic because the explicit controller was over the bound
};

RunSynthesis synthesize_for_run(const Gr1Spec& spec, const RunSynthesisOptions& options);

}  // namespace mnemo
