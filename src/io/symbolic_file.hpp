// The symbolic controller's file (docs/symbolic.md): a magic line, a one-line JSON header (variables,
// semantics, variable order, roots, the environment's safety requirements with their source), the
// node table one node a line, and an end line with a checksum of everything before it.
//
// parse_symbolic_file checks everything a loader relies on (the magic line, the header's fields and
// types, every node and root referring to an earlier node, variables in range, the goal layers'
// shapes, the checksum), so a truncated or damaged file is a located InputError, never a crash.
#pragma once

#include <string>

#include "automaton/symbolic_controller.hpp"

namespace mnemo {

std::string write_symbolic_file(const SymbolicController& file);
// Throws InputError located in `path` (line and column) for anything that is not such a file.
SymbolicController parse_symbolic_file(const std::string& text, const std::string& path);
SymbolicController read_symbolic_file(const std::string& path);
// Whether the text starts as a symbolic controller file does (for commands taking either kind).
bool looks_symbolic(const std::string& text);

}  // namespace mnemo
