// What a synthesis child computes for the studio, and how its answer is read back.
//
// The child synthesizes the compiled task with LTLMoP's robotics semantics (as `mnemo simulate`);
// when it is unrealizable it explains it as `mnemo explain` does (src/analysis/explain.hpp): the
// cause, the core sentences (line and text) and the environment's play in sentences. For a live
// run the explicit controller comes back too, in synth/result_codec's bytes.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>

#include "automaton/controller.hpp"
#include "english/compile.hpp"

namespace mnemo::studio {

// The work to run in a child (studio/child_job.hpp).
std::function<std::string()> synthesis_work(english::CompiledTask task, bool with_controller);

struct SynthesisAnswer {
  // {"realizable", "states", "transitions", "seconds", "cause", "cause_id", "core": [{"line",
  // "column", "text"}], "play": [...], "diagnostics": []}
  nlohmann::json result;
  std::optional<Controller> controller;  // when asked for and realizable
};
// Throws std::runtime_error for bytes that are not such an answer.
SynthesisAnswer read_synthesis_answer(const std::string& bytes);

}  // namespace mnemo::studio
