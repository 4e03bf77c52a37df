// The one place where a path on the command line becomes a GR(1) specification.
//
// Each input format brings the initial-state semantics its tools use by default, which `--semantics`
// may override: a `.slugsin` file is slugs' (standard semantics); a `.spec` file is LTLMoP's
// structured English, compiled with its default options (robotics semantics, as LTLMoP).
#pragma once

#include <string>
#include <vector>

#include "gr1/spec.hpp"

namespace mnemo {

struct LoadedSpec {
  Gr1Spec spec;
  InitSemantics default_semantics = InitSemantics::Standard;
};

// Throws InputError for a missing file, an unknown format, or malformed contents. A .spec file's
// warnings (english/option_warnings.hpp) are reported on the way.
LoadedSpec load_spec(const std::string& path);

// Prints a compiled task's warnings and notes to standard error, through the one renderer. They
// change no exit code.
void report_warnings(const std::vector<Diagnostic>& warnings);

}  // namespace mnemo
