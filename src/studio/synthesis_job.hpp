// What a synthesis child computes for the studio, and how its answer is read back.
//
// The child synthesizes the compiled task with LTLMoP's robotics semantics (as `mnemo simulate`);
// when it is unrealizable it explains it as `mnemo explain` does (src/analysis/explain.hpp): the
// cause, the core sentences (line and text) and the environment's play in sentences. For a live
// run the controller comes back too, in synth/result_codec's bytes: the explicit one, or the
// symbolic one when asked or when the explicit one would be over kMaxLiveController (the server
// keeps a live run's explicit controller in its own memory; a symbolic one runs in a child).
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>

#include "automaton/controller.hpp"
#include "automaton/symbolic_controller.hpp"
#include "english/compile.hpp"
#include "synth/strategy_kind.hpp"

namespace mnemo::studio {

// States and transitions together: amba_03's 228 million transitions would take the server 5 GB.
constexpr std::size_t kMaxLiveController = 5'000'000;

// The work to run in a child (studio/child_job.hpp).
// The task's text as edited and how it was compiled, for the repairs of an unrealizable answer.
struct RepairRequest {
  std::string text;
  bool stay_there = true;
};

// `max_controller` is the bound past which the controller is symbolic. With a RepairRequest, an
// unrealizable answer lists the repairs `mnemo explain --fix` finds (analysis/repair.hpp), checked
// on the edited text read back with the task's own map.
std::function<std::string()> synthesis_work(english::CompiledTask task, bool with_controller, bool symbolic = false,
                                            std::size_t max_controller = kMaxLiveController,
                                            std::optional<RepairRequest> repair = std::nullopt,
                                            StrategyKind strategy = StrategyKind::Eager);

struct SynthesisAnswer {
  // {"realizable", "states", "transitions", "seconds", "cause", "cause_id", "core": [{"line",
  // "column", "text"}], "play": [...], "diagnostics": [], "controller": "explicit" | "symbolic",
  // "note", "repairs": [{"kind", "sentences": [{"line", "text"}], "after_line", "comment_out",
  // "checked", "text": the whole repaired task}] (unrealizable, with the text)}
  nlohmann::json result;
  // When asked for and realizable, one of them.
  std::optional<Controller> controller;
  std::optional<SymbolicController> symbolic;
};
// Throws std::runtime_error for bytes that are not such an answer.
SynthesisAnswer read_synthesis_answer(const std::string& bytes);

}  // namespace mnemo::studio
