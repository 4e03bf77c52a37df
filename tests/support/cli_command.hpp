// One subcommand of `mnemo` (src/cli/cmd_*.cpp) run in the test's own process, driven through CLI11
// as main() drives it, with what it prints on standard output and error captured. For the tests that
// link one command's file rather than the whole binary (tests/cli runs the binary).
#pragma once

#include <algorithm>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"

namespace mnemo::test_support {

struct CommandRun {
  int code = -1;
  std::string out, err;
};

// Runs `NAME ARGS` with the command `add` puts on the line. An exception (InputError for bad input,
// CLI11's for bad usage) propagates as main() would catch it, the streams given back first.
inline CommandRun run_cli_command(cli::Command (*add)(CLI::App&), const std::string& name, std::vector<std::string> args) {
  CLI::App app{"mnemo"};
  cli::Command command = add(app);
  args.insert(args.begin(), name);
  std::reverse(args.begin(), args.end());  // CLI11 takes a vector in reverse order
  app.parse(args);
  std::ostringstream out, err;
  std::streambuf* old_out = std::cout.rdbuf(out.rdbuf());
  std::streambuf* old_err = std::cerr.rdbuf(err.rdbuf());
  struct Restore {
    std::streambuf *out, *err;
    ~Restore() {
      std::cout.rdbuf(out);
      std::cerr.rdbuf(err);
    }
  } restore{old_out, old_err};
  CommandRun run;
  run.code = command.run();
  run.out = out.str();
  run.err = err.str();
  return run;
}

}  // namespace mnemo::test_support
