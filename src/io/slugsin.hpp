// slugs' input format (.slugsin), read and written exactly as slugs does.
//
// Sections [INPUT] [OUTPUT] (one proposition a line) and [ENV_INIT] [SYS_INIT] [ENV_TRANS]
// [SYS_TRANS] [ENV_LIVENESS] [SYS_LIVENESS] (one formula a line, in prefix notation over
// `! & | ^ 1 0`, `x'` for x in the next state, and slugs' buffers: `$ N f1 ... fN` evaluates to fN
// and lets `? i` inside it stand for f(i+1)). A line whose first non-blank character is `#` is a
// comment. Which propositions a section may read is checked as slugs does (gr1/spec.hpp).
#pragma once

#include <string>

#include "gr1/spec.hpp"

namespace mnemo {

// Parses slugsin text; `file` names it in diagnostics. Throws InputError (file:line:column).
Gr1Spec parse_slugsin(const std::string& text, const std::string& file);
// Reads and parses a file; a missing or unreadable file is an InputError too.
Gr1Spec read_slugsin(const std::string& path);

// The specification in slugsin form, one requirement a line, comments naming each requirement's
// origin where it has one.
std::string write_slugsin(const Gr1Spec& spec);

}  // namespace mnemo
