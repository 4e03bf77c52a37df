// The `mnemo` command: one program, one subcommand per face of the library (cmd_<name>.cpp).
//
// Every error reaches the user from here: bad input (InputError) rendered with its location, exit 2;
// a controller over the size bound, exit 4; anything else is a bug in mnemo, reported in one line,
// exit 3.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>
#include <new>

#include "cli/commands.hpp"
#include "diag/diagnostic.hpp"
#include "synth/synthesis.hpp"

namespace {

// Every error the user sees goes through the one renderer: located ones as file:line:column, the
// others as "mnemo: error: ...".
void report(const mnemo::Diagnostic& d) { std::cerr << mnemo::render(d, "mnemo"); }

void report_error(std::string message, std::vector<std::string> notes) {
  report(mnemo::Diagnostic{mnemo::Severity::Error, {}, std::move(message), std::move(notes)});
}

int run_reporting_errors(const std::function<int()>& run) {
  using mnemo::ExitCode;
  try {
    return run();
  } catch (const mnemo::InputError& e) {
    report(e.diagnostic());
    return static_cast<int>(ExitCode::BadInput);
  } catch (const mnemo::ControllerTooLarge& e) {
    report_error(e.what(), {"--max-controller-size raises the bound; --realizability-only decides realizability alone"});
    return static_cast<int>(ExitCode::ControllerTooLarge);
  } catch (const std::bad_alloc&) {
    std::cerr << "mnemo: internal error: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "mnemo: internal error: " << e.what() << " (please report this)\n";
  } catch (...) {
    std::cerr << "mnemo: internal error: unknown exception (please report this)\n";
  }
  return static_cast<int>(ExitCode::Internal);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mnemo: provably correct high-level robot control.\n"
               "Compiles structured English tasks (LTLMoP's .spec) to GR(1), synthesizes controllers (from .spec\n"
               "or slugs' .slugsin) and checks them (.aut files).\n"
               "\n"
               // The table of README.md's "Exit codes", word for word (tests/docs/test_exit_codes.cpp).
               "Exit codes:\n"
               "  0  success: compiled (compile); realizable, the outputs written (synth, explain); realizable,\n"
               "     with no warning or without --werror (check); the controller implements the specification\n"
               "     (verify); the run ended keeping the safety (simulate, run, also when run is stopped by Ctrl-C,\n"
               "     SIGTERM or --duration); the input or the steps ended, refused inputs being answered, not exits\n"
               "     (execute); the play ended by the input, quit, its loop or --max-steps (play); stopped by\n"
               "     Ctrl-C or SIGTERM (studio)\n"
               "  1  unrealizable (synth, explain, check, simulate, run); a warning with --werror (check); a\n"
               "     violation (verify; the monitor of simulate and run; a broken assumption in run unless\n"
               "     --on-violation wait); the controller has no initial state (execute --env random)\n"
               "  2  bad input or usage, reported as one located message (every command; execute: also a truncated\n"
               "     or damaged controller file; run: also a robot that is not ready in time)\n"
               "  3  internal error: a bug in mnemo, please report it\n"
               "  4  realizable, but the explicit controller is over --max-controller-size: nothing is written\n"
               "     (synth; simulate and run run the symbolic controller instead)"};
  app.set_version_flag("--version", std::string("mnemo ") + MNEMO_VERSION);
  app.require_subcommand(1);
  std::vector<mnemo::cli::Command> commands = {mnemo::cli::add_compile_command(app),
                                               mnemo::cli::add_synth_command(app),
                                               mnemo::cli::add_verify_command(app),
                                               mnemo::cli::add_explain_command(app),
                                               mnemo::cli::add_simulate_command(app),
                                               mnemo::cli::add_execute_command(app),
                                               mnemo::cli::add_studio_command(app),
                                               mnemo::cli::add_studio_child_command(app),
                                               mnemo::cli::add_run_command(app),
                                               mnemo::cli::add_check_command(app),
                                               mnemo::cli::add_play_command(app)};
  // CLI11 would call an unknown command a missing one; say what was meant instead.
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const auto& command : commands)
      if (!command.app->get_group().empty()) names.push_back(command.app->get_name());  // not the hidden ones
    std::string given = argv[1];
    if (std::find(names.begin(), names.end(), given) == names.end() && given != "studio-child") {
      std::string near = mnemo::closest_name(given, names);
      std::string known;
      for (const std::string& n : names) known += (known.empty() ? "'" : ", '") + n + "'";
      report_error("unknown command '" + given + "'",
                   {near.empty() ? "the commands are " + known : "did you mean '" + near + "'?"});
      return static_cast<int>(mnemo::ExitCode::BadInput);
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    report_error(e.what(), {"run 'mnemo --help' or 'mnemo <command> --help' for usage"});
    return static_cast<int>(mnemo::ExitCode::BadInput);
  }
  for (const auto& command : commands)
    if (command.app->parsed()) return run_reporting_errors(command.run);
  return static_cast<int>(mnemo::ExitCode::BadInput);
}
