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

#include <memory>
#include <string>

#include "robot/topic_link.hpp"

namespace mnemo::robot {

struct RosbridgeOptions {
  double connect_timeout_s = 2;
  double backoff_min_s = 0.05, backoff_max_s = 1;
};

class RosbridgeClient : public TopicLink {
 public:
  // Starts connecting at once (in the background). Throws std::invalid_argument on a URL that is not
  // ws://host:port[/path].
  explicit RosbridgeClient(const std::string& url, RosbridgeOptions options = {});
  // Writes what was sent (for at most a second), closes the WebSocket and joins the thread.
  ~RosbridgeClient() override;
  RosbridgeClient(const RosbridgeClient&) = delete;
  RosbridgeClient& operator=(const RosbridgeClient&) = delete;

  void advertise(const std::string& topic, const std::string& type) override;
  void subscribe(const std::string& topic, const std::string& type) override;
  void unsubscribe(const std::string& topic);
  bool publish(const std::string& topic, const nlohmann::json& msg) override;
  bool call_service(const std::string& service, const nlohmann::json& args, const std::string& type = {}) override;

  std::optional<TopicMessage> latest(const std::string& topic) const override;
  bool connected() const override;
  std::uint64_t connections() const override;
  Clock::time_point connected_since() const override;
  bool wait_connected(double seconds) const override;
  std::vector<std::string> take_log() override;
  std::string describe() const override { return url_; }
  std::string name() const override { return "rosbridge"; }

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
  std::string url_;
};

}  // namespace mnemo::robot
