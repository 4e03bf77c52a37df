// `mnemo studio [FOLDER] [--port N] [--host H] [--web DIR] [--no-token]`: the local web studio over
// the tasks in FOLDER (src/studio/). Prints one line, `studio: http://HOST:PORT/?token=SECRET`, and
// serves until SIGINT or SIGTERM, then ends its runs and synthesis processes and exits 0. Listens on
// 127.0.0.1 unless --host says otherwise, and warns when that is not a loopback address (all of
// 127.0.0.0/8, ::1, localhost are this machine only): the API reads and writes the
// folder's files and can drive a robot. The secret is new at each start; every request must carry
// it (studio/request_guard.hpp). --no-token, for scripts, is refused beyond loopback addresses.
//
// Exit codes: 0 stopped by a signal, 2 bad usage (FOLDER not a folder, an address that cannot be
// used, --no-token with a --host that is not loopback).
#include <signal.h>

#include <filesystem>
#include <iostream>
#include <optional>
#include <system_error>

#include "cli/commands.hpp"
#include "diag/diagnostic.hpp"
#include "studio/request_guard.hpp"
#include "studio/server.hpp"
#include "studio/studio.hpp"

namespace mnemo::cli {

namespace {

struct StudioArgs {
  std::string folder = ".";
  std::string host = "127.0.0.1";
  unsigned short port = 0;
  std::string web = MNEMO_STUDIO_WEB_DIR;
  bool no_token = false;
};

int run_studio(const StudioArgs& args) {
  std::error_code ec;
  if (!std::filesystem::is_directory(args.folder, ec))
    throw InputError(SourceLocation{}, "'" + args.folder + "' is not a folder", {"mnemo studio serves the tasks in a folder"});
  if (args.no_token && !studio::loopback_host(args.host))
    throw InputError(SourceLocation{},
                     "--no-token cannot go with --host " + args.host + ": without its secret the studio serves anyone who reaches it",
                     {"--no-token is for scripts on this machine (--host 127.0.0.1, the default)"});
  ::signal(SIGPIPE, SIG_IGN);  // a page that goes away mid-answer is no reason to die
  studio::StudioOptions options;
  options.folder = args.folder;
  options.web_dir = args.web;
  studio::Studio studio(options);
  std::string host = args.host == "localhost" ? "127.0.0.1" : args.host;
  // Said before listening, so that it is said even when the address cannot be used. All of
  // 127.0.0.0/8 and ::1 are this machine only.
  if (!studio::loopback_host(args.host))
    std::cerr << "mnemo: warning: the studio listens on " << args.host
              << ", not only on this machine: whoever has its address and secret can read and write the files in " << args.folder
              << " and drive its robots\n";
  std::optional<studio::Server> server;
  const std::string token = args.no_token ? "" : studio::new_token();
  try {
    studio::ServerOptions server_options;
    server_options.host = host;
    server_options.port = args.port;
    server_options.stop_on_signals = true;
    server_options.token = token;
    server.emplace(studio, server_options);
  } catch (const std::exception& e) {
    throw InputError(SourceLocation{}, "cannot listen on " + args.host + ":" + std::to_string(args.port) + ": " + e.what(),
                     {"choose another --port, or 0 to let the system choose"});
  }
  std::string shown = host.find(':') != std::string::npos ? "[" + host + "]" : host;
  std::cout << "studio: http://" << shown << ":" << server->port() << "/"
            << (token.empty() ? "" : "?token=" + token) << std::endl;
  server->run();
  return static_cast<int>(ExitCode::Ok);
}

}  // namespace

Command add_studio_command(CLI::App& parent) {
  auto args = std::make_shared<StudioArgs>();
  CLI::App* app = parent.add_subcommand("studio", "serve the web studio over the tasks in FOLDER: edit, compile, "
                                                  "synthesize and watch a run in the browser");
  app->add_option("FOLDER", args->folder, "the folder of tasks (default: the current folder)");
  app->add_option("--port", args->port, "the port (default 0: the system chooses)");
  app->add_option("--host", args->host, "the address to listen on (default 127.0.0.1: this machine only)");
  app->add_option("--web", args->web, "the folder of the built page (default: the build's studio-web)");
  app->add_flag("--no-token", args->no_token,
                "ask no secret of the requests (for scripts; only with a loopback --host); Host and Origin are still checked");
  return {app, [args] { return run_studio(*args); }};
}

}  // namespace mnemo::cli
