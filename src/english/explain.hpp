// `mnemo compile --explain`: every sentence with its place, the formulas it became and in which part
// of the GR(1) specification, then every memory proposition with what it remembers in English.
// Formulas are shown over the task's propositions (regions by name, `stay_there` for X bits <-> bits),
// as the paper writes them, not on the region bits (locatives in words, in brackets); last, each
// region name with the map pieces it covers; with `fastslow: True`, the completions the robot senses.
#pragma once

#include <string>
#include <vector>

#include "english/compile.hpp"

namespace mnemo::english {

std::string part_description(Part p);  // "system safety", "environment initial", ...
std::string explain(const CompiledTask& task);

// The pieces of explain()'s wording, for other faces that show one sentence at a time (the studio):
// the task's names as formulas show them (locatives bracketed in words), a sentence's form
// ("<form> (Table I type <t>)"), one requirement ("G (...)" over those names), and what a memory
// proposition remembers ("remembers ... (from line N); stays there when it turns true").
std::vector<std::string> shown_names(const CompiledTask& task);
std::string form_words(Form form);
std::string requirement_words(const CompiledRequirement& r, const std::vector<std::string>& shown);
std::string memory_words(const CompiledTask& task, const CompiledMemory& m);

}  // namespace mnemo::english
