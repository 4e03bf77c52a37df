#include "stand_in.hpp"

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <mutex>
#include <set>
#include <thread>

namespace mnemo::test {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

struct StandInRobot::Impl {
  struct Session {
    explicit Session(tcp::socket s) : ws(std::move(s)) {}
    websocket::stream<beast::tcp_stream> ws;
    beast::flat_buffer buffer;
    std::deque<std::string> queue;
    bool writing = false, open = false;
    std::set<std::string> subscribed;
  };

  explicit Impl(StandInOptions o) : options(o), acceptor(io), timer(io) {
    world.x = o.x, world.y = o.y, world.yaw = o.yaw;
    tcp::endpoint ep(net::ip::make_address("127.0.0.1"), 0);
    acceptor.open(ep.protocol());
    acceptor.set_option(net::socket_base::reuse_address(true));
    acceptor.bind(ep);
    acceptor.listen();
    port = acceptor.local_endpoint().port();
  }

  StandInOptions options;
  net::io_context io;
  tcp::acceptor acceptor;
  net::steady_timer timer;
  std::thread thread;
  unsigned short port = 0;
  std::vector<std::shared_ptr<Session>> sessions;  // the I/O thread's alone
  Clock::time_point last_step = Clock::now();

  mutable std::mutex mutex;  // guards what follows
  StandInWorld world;
  std::function<void(StandInWorld&)> script;
  std::map<std::string, json> topics;  // sensor messages published each step
  std::set<std::string> silent;
  std::vector<Received> received;
  std::optional<std::pair<double, double>> goal;
  double v = 0, w = 0;
  Clock::time_point twist_at{};
  int zero_twists = 0, cancels = 0, connections = 0;
  Clock::time_point refuse_until{};

  void accept() {
    acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
      if (ec) return;
      bool refuse;
      {
        std::lock_guard lock(mutex);
        refuse = Clock::now() < refuse_until;
      }
      if (!refuse) {
        auto s = std::make_shared<Session>(std::move(socket));
        sessions.push_back(s);
        s->ws.async_accept([this, s](beast::error_code e) {
          if (e) return close(s);
          s->open = true;
          {
            std::lock_guard lock(mutex);
            ++connections;
          }
          read(s);
        });
      }
      accept();
    });
  }

  void close(const std::shared_ptr<Session>& s) {
    s->open = false;
    beast::error_code ignored;
    beast::get_lowest_layer(s->ws).socket().close(ignored);
    std::erase(sessions, s);
  }

  void read(const std::shared_ptr<Session>& s) {
    s->ws.async_read(s->buffer, [this, s](beast::error_code ec, std::size_t) {
      if (ec) return close(s);
      std::string text = beast::buffers_to_string(s->buffer.data());
      s->buffer.consume(s->buffer.size());
      handle(s, text);
      if (s->open) read(s);
    });
  }

  void send(const std::shared_ptr<Session>& s, std::string text) {
    if (!s->open || s->queue.size() > 10000) return;
    s->queue.push_back(std::move(text));
    if (!s->writing) write(s);
  }

  void write(const std::shared_ptr<Session>& s) {
    s->writing = true;
    s->ws.async_write(net::buffer(s->queue.front()), [this, s](beast::error_code ec, std::size_t) {
      s->writing = false;
      if (ec) return close(s);
      s->queue.pop_front();
      if (!s->queue.empty()) write(s);
    });
  }

  void handle(const std::shared_ptr<Session>& s, const std::string& text) {
    json m = json::parse(text, nullptr, false);
    std::lock_guard lock(mutex);
    received.push_back({world.time, m.is_discarded() ? json(text) : m});
    if (!m.is_object() || !m.contains("op") || !m["op"].is_string()) return;
    const std::string op = m["op"];
    const std::string topic = m.value("topic", std::string());
    if (op == "subscribe") {
      s->subscribed.insert(topic);
    } else if (op == "unsubscribe") {
      s->subscribed.erase(topic);
    } else if (op == "publish" && m.contains("msg")) {
      const json& msg = m["msg"];
      if (topic == options.cmd_vel) {
        v = msg.value("/linear/x"_json_pointer, 0.0);
        w = msg.value("/angular/z"_json_pointer, 0.0);
        twist_at = Clock::now();
        if (v == 0 && w == 0) ++zero_twists;
      } else if (topic == options.goal_topic) {
        goal = std::pair{msg.value("/pose/position/x"_json_pointer, 0.0), msg.value("/pose/position/y"_json_pointer, 0.0)};
      }
    } else if (op == "call_service") {
      if (m.value("service", std::string()) == options.cancel_service) {
        ++cancels;
        goal.reset();
      }
      json r{{"op", "service_response"}, {"service", m.value("service", std::string())}, {"values", json::object()}, {"result", true}};
      if (m.contains("id")) r["id"] = m["id"];
      net::post(io, [this, s, t = r.dump()] { send(s, t); });
    }
  }

  void step() {
    const auto now = Clock::now();
    const double dt_wall = std::chrono::duration<double>(now - last_step).count();
    last_step = now;
    std::vector<std::pair<std::string, std::string>> out;  // topic, text
    {
      std::lock_guard lock(mutex);
      const double dt = dt_wall * options.time_scale;
      world.time += dt;
      const double x0 = world.x, y0 = world.y;
      if (goal) {
        const double dx = goal->first - world.x, dy = goal->second - world.y, d = std::hypot(dx, dy);
        const double step_len = std::min(d, options.speed * dt);
        if (d > 1e-12) {
          world.x += dx / d * step_len;
          world.y += dy / d * step_len;
          world.yaw = std::atan2(dy, dx);
        }
      } else if (std::chrono::duration<double>(now - twist_at).count() < 0.5) {
        world.yaw += w * dt;
        world.x += v * std::cos(world.yaw) * dt;
        world.y += v * std::sin(world.yaw) * dt;
      }
      world.travelled += std::hypot(world.x - x0, world.y - y0);
      if (script) {
        world.set = [this](const std::string& topic, json msg) { topics[topic] = std::move(msg); };
        script(world);
        world.set = nullptr;
      }
      json pose{{"position", {{"x", world.x}, {"y", world.y}, {"z", 0.0}}},
                {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(world.yaw / 2)}, {"w", std::cos(world.yaw / 2)}}}};
      json msg{{"header", {{"frame_id", "map"}}}};
      if (options.pose_type == "geometry_msgs/PoseStamped")
        msg["pose"] = pose;
      else
        msg["pose"] = json{{"pose", pose}};
      if (!silent.count(options.pose_topic))
        out.emplace_back(options.pose_topic, json{{"op", "publish"}, {"topic", options.pose_topic}, {"msg", msg}}.dump());
      for (const auto& [topic, m] : topics)
        if (!silent.count(topic)) out.emplace_back(topic, json{{"op", "publish"}, {"topic", topic}, {"msg", m}}.dump());
    }
    for (const auto& s : std::vector(sessions))
      for (const auto& [topic, text] : out)
        if (s->subscribed.count(topic)) send(s, text);
    timer.expires_after(std::chrono::microseconds(static_cast<long long>(1e6 / options.hz)));
    timer.async_wait([this](beast::error_code ec) {
      if (!ec) step();
    });
  }
};

StandInRobot::StandInRobot(StandInOptions options) : impl_(std::make_shared<Impl>(options)) {
  Impl* p = impl_.get();
  net::post(p->io, [p] {
    p->accept();
    p->step();
  });
  p->thread = std::thread([p] {
    auto guard = net::make_work_guard(p->io);
    p->io.run();
  });
}

StandInRobot::~StandInRobot() {
  Impl* p = impl_.get();
  net::post(p->io, [p] {
    beast::error_code ignored;
    p->acceptor.close(ignored);
    p->timer.cancel();
    for (const auto& s : std::vector(p->sessions)) p->close(s);
  });
  net::post(p->io, [p] { p->io.stop(); });
  p->thread.join();
}

std::string StandInRobot::url() const { return "ws://127.0.0.1:" + std::to_string(impl_->port); }

void StandInRobot::script(std::function<void(StandInWorld&)> f) {
  std::lock_guard lock(impl_->mutex);
  impl_->script = std::move(f);
}

void StandInRobot::set_topic(const std::string& topic, json msg) {
  std::lock_guard lock(impl_->mutex);
  impl_->topics[topic] = std::move(msg);
}

void StandInRobot::drop_connections(double refuse_for_s) {
  Impl* p = impl_.get();
  {
    std::lock_guard lock(p->mutex);
    p->refuse_until = Clock::now() + std::chrono::milliseconds(static_cast<long long>(refuse_for_s * 1000));
  }
  net::post(p->io, [p] {
    for (const auto& s : std::vector(p->sessions)) p->close(s);
  });
}

void StandInRobot::silence(const std::string& topic, bool silent) {
  std::lock_guard lock(impl_->mutex);
  if (silent)
    impl_->silent.insert(topic);
  else
    impl_->silent.erase(topic);
}

void StandInRobot::send_raw(const std::string& text) {
  Impl* p = impl_.get();
  net::post(p->io, [p, text] {
    for (const auto& s : std::vector(p->sessions)) p->send(s, text);
  });
}

std::vector<Received> StandInRobot::received() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->received;
}

std::vector<Received> StandInRobot::published(const std::string& topic) const {
  std::lock_guard lock(impl_->mutex);
  std::vector<Received> out;
  for (const auto& r : impl_->received)
    if (r.message.is_object() && r.message.value("op", "") == "publish" && r.message.value("topic", "") == topic)
      out.push_back({r.time, r.message["msg"]});
  return out;
}

int StandInRobot::zero_twists() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->zero_twists;
}

int StandInRobot::cancels() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->cancels;
}

int StandInRobot::connections() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->connections;
}

StandInWorld StandInRobot::world() const {
  std::lock_guard lock(impl_->mutex);
  StandInWorld w = impl_->world;
  w.set = nullptr;
  return w;
}

bool eventually(const std::function<bool()>& pred, double seconds) {
  const auto until = Clock::now() + std::chrono::milliseconds(static_cast<long long>(seconds * 1000));
  while (Clock::now() < until) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return pred();
}

}  // namespace mnemo::test
