// The studio's compile endpoint: a task as the page is editing it (the .spec text, and the .regions
// text or the file the task names), compiled in process by english::compile_spec, and the answer the
// page draws from: located diagnostics, the settings, the names to highlight, each sentence's
// compiled view in `mnemo compile --explain`'s words (english/explain.hpp), and the map with its
// pieces and locative areas.
//
// File names in diagnostics are paths relative to the studio's folder, so `rendered` is what
// `mnemo compile` prints when run in that folder.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "english/compile.hpp"
#include "synth/strategy_kind.hpp"
#include "studio/task_folder.hpp"

namespace mnemo::studio {

// The fields shared by compile, synthesize and runs. Throws ApiError 400 for missing fields or
// wrong types.
struct TaskRequest {
  std::string path;                         // the .spec, relative to the folder
  std::string text;                         // its text as edited
  std::optional<std::string> regions_text;  // the .regions as edited, else the file the task names
  bool stay_there = true;
  // How a controller is extracted (synth/strategy_kind.hpp), for synthesize and runs; compile
  // accepts and ignores it.
  StrategyKind strategy = StrategyKind::Eager;
};
TaskRequest task_request(const nlohmann::json& body);

// The pieces of a task before compiling: the parsed .spec and map (the map's file name relative
// to the folder). Throws InputError (bad input, located) or ApiError (a path outside the folder).
struct TaskSources {
  ltlmop::SpecFile file;
  std::optional<ltlmop::RegionMap> map;  // absent when the .spec is bad
};

// Compiles; throws InputError, located in the request's text, or ApiError.
english::CompiledTask compile_request(const TaskFolder& folder, const TaskRequest& request);

// The whole answer of POST /api/compile (ok=false with the diagnostic when the task is bad; as
// much of settings, names and map as could be read). Throws ApiError only for paths outside the folder.
nlohmann::json compile_answer(const TaskFolder& folder, const TaskRequest& request);

// Pieces of the answer, for the other endpoints.
nlohmann::json map_json(const ltlmop::RegionMap& map);                   // {"regions", "boundary", "obstacles"}
nlohmann::json map_json(const decompose::Decomposition& d);              // ... and "pieces", "locatives"
nlohmann::json sentences_json(const english::CompiledTask& task);

}  // namespace mnemo::studio
