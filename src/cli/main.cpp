// The `mnemo` command: one program, one subcommand per face of the library.
#include <CLI/CLI.hpp>

#include <iostream>

#include "diag/diagnostic.hpp"

int main(int argc, char** argv) {
  CLI::App app{"mnemo: provably correct high-level robot control"};
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : static_cast<int>(mnemo::ExitCode::BadInput);
  }
  return 0;
}
