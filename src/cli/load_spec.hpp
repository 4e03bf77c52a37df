// The one place where a path on the command line becomes a GR(1) specification.
//
// Each input format brings the initial-state semantics its tools use by default, which `--semantics`
// may override: a `.slugsin` file is slugs' (standard semantics); a `.spec` file is LTLMoP's
// structured English, compiled with its default options (robotics semantics, as LTLMoP).
#pragma once

#include <string>

#include "gr1/spec.hpp"

namespace mnemo {

struct LoadedSpec {
  Gr1Spec spec;
  InitSemantics default_semantics = InitSemantics::Standard;
};

// Throws InputError for a missing file, an unknown format, or malformed contents.
LoadedSpec load_spec(const std::string& path);

}  // namespace mnemo
