// The studio's network face: HTTP/1.1 and WebSocket on Boost.Beast (Boost 1.74), carrying each
// request to Studio::handle (studio/studio.hpp) and each WebSocket /api/runs/ID/live to its LiveRun.
//
// Asynchronous Beast over one io_context run by a few threads, so a slow request (a compile, a
// run's synthesis) never holds the others; synthesis itself happens in child processes. Each
// connection is a strand, not a thread. Bodies over `body_limit` are answered 413 (the rest of the
// upload is read and dropped for a few seconds so that the client sees the answer), malformed
// HTTP 400. A request's headers must arrive within `header_timeout` of the connection's start or
// of the last answer (a slow-loris client, or an idle keep-alive connection, is closed then), its
// body within 60 s more. Every request passes studio/request_guard.hpp's checks (Host, Origin, the
// secret) on its headers, before its body is read. stop() is safe from any thread and from a
// signal_set.
#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>

namespace mnemo::studio {

class Studio;

struct ServerOptions {
  std::string host = "127.0.0.1";
  unsigned short port = 0;  // 0: the system chooses
  int threads = 4;
  std::size_t body_limit = std::size_t{4} << 20;
  std::chrono::milliseconds header_timeout{10'000};
  // The secret every request must carry (studio/request_guard.hpp); "" asks none (--no-token).
  // Host and Origin are checked either way.
  std::string token;
  // SIGINT and SIGTERM stop the server, from its construction on (before anyone is told the
  // address, so that a signal sent as soon as the address is known is never missed).
  bool stop_on_signals = false;
};

class Server {
 public:
  // Binds and listens; throws std::system_error when the address cannot be used.
  Server(Studio& studio, const ServerOptions& options);
  ~Server();

  unsigned short port() const;
  // Serves until stop() (or, with stop_on_signals, SIGINT/SIGTERM); then ends the studio's runs
  // and jobs and returns once every thread has ended.
  void run();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mnemo::studio
