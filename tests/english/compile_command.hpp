// `mnemo compile` (src/cli/cmd_compile.cpp) driven through CLI11 as main() drives it, for the tests
// that link that one file of the command line.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "cli/commands.hpp"

namespace mnemo::cli {
Command add_compile_command(CLI::App& parent);
}

namespace mnemo::english::testing {

// Runs `compile ARGS`: the exit code; an InputError propagates as main() would catch it.
inline int run_compile(std::vector<std::string> args) {
  CLI::App app{"mnemo"};
  cli::Command c = cli::add_compile_command(app);
  args.insert(args.begin(), "compile");
  std::reverse(args.begin(), args.end());  // CLI11 takes a vector in reverse order
  app.parse(args);
  return c.run();
}

}  // namespace mnemo::english::testing
