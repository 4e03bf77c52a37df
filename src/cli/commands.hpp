// The subcommands of `mnemo`: each adds itself to the command line and returns what runs it.
//
// A command's run() returns its exit code (diag/diagnostic.hpp ExitCode) and reports bad input by
// throwing InputError; main() renders every error in one place.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <map>
#include <optional>
#include <string>

#include "gr1/spec.hpp"
#include "synth/strategy_kind.hpp"

namespace mnemo::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_synth_command(CLI::App& parent);
Command add_verify_command(CLI::App& parent);
Command add_compile_command(CLI::App& parent);
Command add_explain_command(CLI::App& parent);
Command add_simulate_command(CLI::App& parent);
Command add_execute_command(CLI::App& parent);
Command add_studio_command(CLI::App& parent);
Command add_studio_child_command(CLI::App& parent);  // hidden: the studio's own processes
Command add_run_command(CLI::App& parent);
Command add_check_command(CLI::App& parent);
Command add_play_command(CLI::App& parent);

// `--semantics standard|robotics`; the chosen value, or the input format's default when absent.
inline CLI::Option* add_semantics_option(CLI::App* app, std::string& value) {
  return app
      ->add_option("--semantics", value,
                   "initial states to win from: 'standard' (slugs' default: some outputs for each initial "
                   "input) or 'robotics' (LTLMoP's: every initial state); default: the format's own")
      ->check(CLI::IsMember({"standard", "robotics"}));
}

inline InitSemantics chosen_semantics(const std::string& value, InitSemantics format_default) {
  if (value == "standard") return InitSemantics::Standard;
  if (value == "robotics") return InitSemantics::Robotics;
  return format_default;
}

// `--strategy eager|standard` (synth/strategy_kind.hpp), for every command that extracts a controller.
inline CLI::Option* add_strategy_option(CLI::App* app, StrategyKind& value) {
  return app
      ->add_option("--strategy", value,
                   "how the controller moves, same verdict either way: 'eager' (default: forced progress first, "
                   "waits for the environment only where it must, and then where its help suffices) or "
                   "'standard' (the textbook GR(1) strategy, slugs' default; docs/strategies.md)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, StrategyKind>{{"eager", StrategyKind::Eager},
                                                                              {"standard", StrategyKind::Standard}}));
}

}  // namespace mnemo::cli
