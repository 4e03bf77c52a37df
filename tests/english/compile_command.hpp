// `mnemo compile` (src/cli/cmd_compile.cpp) driven through CLI11 as main() drives it, for the tests
// that link that one file of the command line.
#pragma once

#include <string>
#include <vector>

#include "support/cli_command.hpp"

namespace mnemo::english::testing {

// Runs `compile ARGS`: the exit code, and what it wrote on standard error in *err when asked; an
// InputError propagates as main() would catch it.
inline int run_compile(std::vector<std::string> args, std::string* err = nullptr) {
  test_support::CommandRun run = test_support::run_cli_command(cli::add_compile_command, "compile", std::move(args));
  if (err) *err = run.err;
  return run.code;
}

}  // namespace mnemo::english::testing
