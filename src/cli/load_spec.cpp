#include "cli/load_spec.hpp"

#include <filesystem>
#include <iostream>

#include "diag/diagnostic.hpp"
#include "english/compile.hpp"
#include "io/slugsin.hpp"

namespace mnemo {

LoadedSpec load_spec(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  if (extension == ".slugsin") return {read_slugsin(path), InitSemantics::Standard};
  if (extension == ".spec") {
    english::CompiledTask task = english::compile_task(path);
    report_warnings(task.warnings);
    return {std::move(task.spec), InitSemantics::Robotics};
  }
  throw InputError(SourceLocation::whole_file(path),
                   extension.empty() ? "cannot tell the format of a file without an extension"
                                     : "unknown specification format '" + extension + "'",
                   {"expected a .slugsin file (slugs' input format) or a .spec file (LTLMoP's structured English)"});
}

void report_warnings(const std::vector<Diagnostic>& warnings) {
  for (const Diagnostic& d : warnings) std::cerr << render(d, "mnemo");
}

}  // namespace mnemo
