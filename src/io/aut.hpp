// The `.aut` text format of explicit controllers, shared by slugs, JTLV and LTLMoP.
//
// One state per entry, variables in the Controller's column order (inputs, then outputs):
//
//   State 0 with rank 0 -> <door:0, r1:1, r2:0>
//   	With successors : 1, 2
//   State 1 with rank (0,1) -> <door:1, r1:0, r2:1>
//   	With no successors.
//
// The writer produces exactly this (a dead end as JTLV's "With no successors.", which LTLMoP reads;
// slugs' empty "With successors : " is read too). The reader accepts what slugs, JTLV (ranks
// `(i,j)` in counterstrategies) and LTLMoP write: blank lines between entries, any rank text, state
// numbers in any order or with gaps (renumbered 0.. in increasing order). Every state must name the
// same variables in the same order. The format says neither which columns are inputs nor which
// states are initial: the reader leaves num_inputs 0 and initial empty for the caller to fill in.
#pragma once

#include <string>

#include "automaton/controller.hpp"

namespace mnemo {

std::string write_aut(const Controller& controller);

// Parses .aut text; `file` names it in diagnostics. Throws InputError (file:line:column).
Controller parse_aut(const std::string& text, const std::string& file);
// Reads and parses a file; a missing or unreadable file is an InputError too.
Controller read_aut(const std::string& path);

}  // namespace mnemo
