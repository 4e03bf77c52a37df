// One JSON-lines conversation with a robot: a request a line, one answer a line, each answer awaited
// at most a timeout. Over a TCP connection (Boost.Asio) or a child process's standard input and
// output (fork/exec with two pipes).
//
// A child is started in a folder given (ROBOT.json's), is reaped when it exits, and is ended when
// the channel is: its input closed, then SIGTERM after a second, then SIGKILL. Writing to a robot
// that has gone away must not kill mnemo, so the channel ignores SIGPIPE for the process.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace mnemo::robot {

class LineChannel {
 public:
  // Throws std::runtime_error when the program cannot be started or the address not reached.
  static std::unique_ptr<LineChannel> spawn(const std::vector<std::string>& command, const std::string& folder);
  static std::unique_ptr<LineChannel> connect(const std::string& host, const std::string& port, double timeout_s);
  ~LineChannel();
  LineChannel(const LineChannel&) = delete;
  LineChannel& operator=(const LineChannel&) = delete;

  // Sends `request` and waits for the answer line. nullopt when the link is broken or no answer came
  // within the timeout; `error` then says which. An answer that is not a JSON object is an error too,
  // and the channel stays usable.
  std::optional<nlohmann::json> request(const nlohmann::json& request, double timeout_s, std::string& error);
  bool broken() const { return broken_; }

 private:
  struct Impl;
  explicit LineChannel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  bool broken_ = false;
};

}  // namespace mnemo::robot
