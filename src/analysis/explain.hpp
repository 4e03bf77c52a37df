// Everything `mnemo explain` tells about a specification: whether it is synthesizable, why not in
// plain words (classify.hpp), the core of the user's sentences to blame (core.hpp), and how the
// environment wins (counterstrategy.hpp, play.hpp); as text for people and JSON for tools.
//
// For a realizable specification no problem is reported, except where it is realizable only because
// the environment's assumptions cannot hold (the environment-side causes): that is a warning, with
// the core of the assumptions to blame; the verdict stays "realizable".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/best_play.hpp"
#include "analysis/classify.hpp"
#include "analysis/core.hpp"
#include "analysis/counterstrategy.hpp"
#include "analysis/problem.hpp"

namespace mnemo::analysis {

struct ExplainOptions {
  bool find_core = true;
  bool counterstrategy = true;  // extract it and tell a play (only when unrealizable)
  std::size_t max_states = 20000;
};

struct Explanation {
  Classification classification;
  std::optional<Core> core;                        // when a problem is found and asked for
  std::optional<Counterstrategy> counterstrategy;  // when unrealizable and asked for
  std::optional<BestPlay> best_play;  // the robot trying its best (best_play.hpp)
  std::vector<std::string> play;      // best_play told in sentences
  double classify_seconds = 0, core_seconds = 0, counterstrategy_seconds = 0;

  bool problem() const { return classification.cause != Cause::None; }
};

Explanation explain(const Problem& problem, const ExplainOptions& options = {});

// "RESULT: ...", the cause, the blamed goals, the core (file:line: text), the play.
std::string explanation_text(const Problem& problem, const Explanation& e);
// {"realizable", "cause", "cause_words", "goals", "core", "checks", "play", "play_steps",
//  "counterstrategy"}; play_steps: {"passive", "goal", "named_goal", "start", "steps": [{"inputs",
//  "outputs", "region", "memory", "distance", "stands_still", "options", "cited": [sentence + "why"]}],
//  "loop_start", "dead_end", "truncated"}.
std::string explanation_json(const Problem& problem, const Explanation& e);

// For `mnemo synth`'s unrealizable path: the cause and the core, with line numbers and text
// (each requirement of a .slugsin specification is a sentence), without the counterstrategy.
std::string unrealizability_report(const Problem& problem);
std::string unrealizability_report(const Gr1Spec& spec, InitSemantics semantics);

}  // namespace mnemo::analysis
