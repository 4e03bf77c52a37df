// The execution model of a compiled task (english/compile.hpp): the compiler knows which
// propositions are sensors, actions, customs, memory propositions and region bits, and which
// region each code stands for; this says it in the executor's terms.
//
// The region codes stand for the pieces of the decomposed map (decompose/decomposition.hpp): the
// controller runs on task.decomposition.pieces, never on the original, overlapping regions.
#pragma once

#include "english/compile.hpp"
#include "exec/execution_model.hpp"
#include "ltlmop/region_map.hpp"

namespace mnemo {

// Sensors: the spec's inputs; actions: the enabled actions; memory: the task's memory
// propositions; region bits: `bit0 ...` (or task.region_props, one per region) over task.regions
// (in code order) looked up in `map`; every
// other output a custom. Throws std::invalid_argument when a region of the task is not in the map.
ExecutionModel task_execution_model(const english::CompiledTask& task, const ltlmop::RegionMap& map);

// The same over the task's own pieces map, task.decomposition.pieces: code k is piece k.
ExecutionModel task_execution_model(const english::CompiledTask& task);

}  // namespace mnemo
