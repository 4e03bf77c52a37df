// `mnemo studio-child KIND --parent PID --memory BYTES`: not for users (hidden from --help). The
// studio starts its synthesis and symbolic-controller processes as this command (posix_spawn of
// its own binary, studio/child_process.hpp) rather than forking its threaded server; what each
// KIND does is studio/child_main.hpp's.
#include <unistd.h>

#include "cli/commands.hpp"
#include "studio/child_main.hpp"

namespace mnemo::cli {

namespace {

struct ChildArgs {
  std::string kind;
  long parent = 0;
  std::size_t memory = std::size_t{8} << 30;
};

}  // namespace

Command add_studio_child_command(CLI::App& parent) {
  auto args = std::make_shared<ChildArgs>();
  CLI::App* app = parent.add_subcommand("studio-child", "a process of mnemo studio's (not for users)");
  app->group("");  // hidden
  app->add_option("KIND", args->kind)->required();
  app->add_option("--parent", args->parent)->required();
  app->add_option("--memory", args->memory)->required();
  // _exit: the child wrote its answer unbuffered; the server's atexit handlers are not its own.
  return {app, [args]() -> int { _exit(studio::studio_child_main(args->kind, static_cast<pid_t>(args->parent), args->memory)); }};
}

}  // namespace mnemo::cli
