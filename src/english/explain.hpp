// `mnemo compile --explain`: every sentence with its place, the formulas it became and in which part
// of the GR(1) specification, then every memory proposition with what it remembers in English.
// Formulas are shown over the task's propositions (regions by name, `stay_there` for X bits <-> bits),
// as the paper writes them, not on the region bits (locatives in words, in brackets); last, each
// region name with the map pieces it covers.
#pragma once

#include <string>

#include "english/compile.hpp"

namespace mnemo::english {

std::string part_description(Part p);  // "system safety", "environment initial", ...
std::string explain(const CompiledTask& task);

}  // namespace mnemo::english
