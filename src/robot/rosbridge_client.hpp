// A rosbridge v2 client: JSON over a WebSocket, as ROSBRIDGE_PROTOCOL.md (rosbridge_suite) defines
// it: {"op": "advertise" | "unadvertise" | "publish" | "subscribe" | "unsubscribe" | "call_service"}
// from the client, {"op": "publish" | "service_response" | "status"} from the server.
//
// One I/O thread (Boost.Beast over Asio) owns the socket. It keeps the latest message of each
// subscribed topic with its arrival time; it logs and ignores what is malformed (not JSON, no op, a
// publish without topic or msg); when the link drops it reconnects with exponential back-off and
// sends every advertise and subscribe again. Publishing while the link is down drops the message and
// says so: a robot command is never queued to arrive late.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace mnemo::robot {

using Clock = std::chrono::steady_clock;

struct TopicMessage {
  nlohmann::json msg;
  Clock::time_point arrived;
  std::uint64_t seq = 0;  // grows with every message of any topic
};

struct RosbridgeOptions {
  double connect_timeout_s = 2;
  double backoff_min_s = 0.05, backoff_max_s = 1;
};

class RosbridgeClient {
 public:
  // Starts connecting at once (in the background). Throws std::invalid_argument on a URL that is not
  // ws://host:port[/path].
  explicit RosbridgeClient(const std::string& url, RosbridgeOptions options = {});
  // Writes what was sent (for at most a second), closes the WebSocket and joins the thread.
  ~RosbridgeClient();
  RosbridgeClient(const RosbridgeClient&) = delete;
  RosbridgeClient& operator=(const RosbridgeClient&) = delete;

  void advertise(const std::string& topic, const std::string& type);
  void subscribe(const std::string& topic, const std::string& type);
  void unsubscribe(const std::string& topic);
  // False (and nothing sent) when the link is down.
  bool publish(const std::string& topic, const nlohmann::json& msg);
  bool call_service(const std::string& service, const nlohmann::json& args, const std::string& type = {});

  std::optional<TopicMessage> latest(const std::string& topic) const;
  bool connected() const;
  std::uint64_t connections() const;  // links made so far: a reconnection makes it grow
  Clock::time_point connected_since() const;
  bool wait_connected(double seconds) const;
  // Messages to show the user (malformed input, status messages, lost links), oldest first.
  std::vector<std::string> take_log();

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace mnemo::robot
