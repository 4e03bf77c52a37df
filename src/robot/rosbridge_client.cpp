#include "robot/rosbridge_client.hpp"

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace mnemo::robot {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using nlohmann::json;

namespace {

std::chrono::milliseconds millis(double seconds) {
  return std::chrono::milliseconds(static_cast<long long>(seconds * 1000));
}

struct Url {
  std::string host, port, path;
};

Url parse_url(const std::string& url) {
  const std::string scheme = "ws://";
  if (url.rfind(scheme, 0) != 0) throw std::invalid_argument("not a ws:// address: " + url);
  std::string rest = url.substr(scheme.size());
  Url u;
  const auto slash = rest.find('/');
  u.path = slash == std::string::npos ? "/" : rest.substr(slash);
  rest = rest.substr(0, slash);
  const auto colon = rest.rfind(':');
  u.host = colon == std::string::npos ? rest : rest.substr(0, colon);
  u.port = colon == std::string::npos ? "9090" : rest.substr(colon + 1);
  if (u.host.empty() || u.port.empty() || u.port.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument("not ws://host:port: " + url);
  return u;
}

}  // namespace

struct RosbridgeClient::Impl {
  struct Conn {
    explicit Conn(net::io_context& io) : ws(io) {}
    websocket::stream<beast::tcp_stream> ws;
    beast::flat_buffer buffer;
    std::deque<std::string> queue;
    bool open = false, writing = false;
  };

  Impl(Url u, RosbridgeOptions o) : url(std::move(u)), options(o), resolver(io), timer(io) {}

  Url url;
  RosbridgeOptions options;
  net::io_context io;
  tcp::resolver resolver;
  net::steady_timer timer;
  std::thread thread;
  std::shared_ptr<Conn> conn;  // the I/O thread's alone
  double backoff = 0;
  bool stopping = false;
  std::uint64_t next_id = 0;

  mutable std::mutex mutex;  // guards everything below, shared with the caller's thread
  mutable std::condition_variable changed;
  std::map<std::string, TopicMessage> latest;
  std::vector<std::pair<std::string, std::string>> advertised, subscribed;  // topic, type
  bool connected = false;
  std::uint64_t connections = 0, seq = 0;
  Clock::time_point since{};
  std::vector<std::string> log;

  void note(std::string line) {
    std::lock_guard lock(mutex);
    if (log.size() < 1000) log.push_back(std::move(line));
  }

  void connect() {
    if (stopping) return;
    auto c = std::make_shared<Conn>(io);
    conn = c;
    resolver.async_resolve(url.host, url.port, [this, c](beast::error_code ec, tcp::resolver::results_type results) {
      if (ec) return fail(c, "resolve", ec);
      beast::get_lowest_layer(c->ws).expires_after(millis(options.connect_timeout_s));
      beast::get_lowest_layer(c->ws).async_connect(results, [this, c](beast::error_code ec2, const tcp::endpoint&) {
        if (ec2) return fail(c, "connect", ec2);
        beast::get_lowest_layer(c->ws).expires_never();
        // A link that goes quiet is found by Beast's pings, not left hanging.
        websocket::stream_base::timeout t{millis(options.connect_timeout_s), millis(2.0), true};
        c->ws.set_option(t);
        c->ws.text(true);
        c->ws.async_handshake(url.host + ":" + url.port, url.path, [this, c](beast::error_code ec3) {
          if (ec3) return fail(c, "handshake", ec3);
          opened(c);
        });
      });
    });
  }

  void opened(const std::shared_ptr<Conn>& c) {
    if (c != conn) return;
    c->open = true;
    backoff = 0;
    std::vector<std::pair<std::string, std::string>> adv, sub;
    {
      std::lock_guard lock(mutex);
      connected = true;
      ++connections;
      since = Clock::now();
      adv = advertised;
      sub = subscribed;
    }
    changed.notify_all();
    for (const auto& [topic, type] : adv) send(json{{"op", "advertise"}, {"topic", topic}, {"type", type}}.dump());
    for (const auto& [topic, type] : sub)
      send(json{{"op", "subscribe"}, {"topic", topic}, {"type", type}, {"queue_length", 1}}.dump());
    read(c);
  }

  void read(const std::shared_ptr<Conn>& c) {
    c->ws.async_read(c->buffer, [this, c](beast::error_code ec, std::size_t) {
      if (ec) return fail(c, "read", ec);
      std::string text = beast::buffers_to_string(c->buffer.data());
      c->buffer.consume(c->buffer.size());
      received(text);
      read(c);
    });
  }

  void received(const std::string& text) {
    json m = json::parse(text, nullptr, false);
    auto shown = [&] { return text.size() > 200 ? text.substr(0, 200) + "..." : text; };
    if (m.is_discarded() || !m.is_object()) return note("rosbridge: ignored a message that is not a JSON object: " + shown());
    if (!m.contains("op") || !m["op"].is_string()) return note("rosbridge: ignored a message without \"op\": " + shown());
    const std::string op = m["op"].get<std::string>();
    if (op == "publish") {
      if (!m.contains("topic") || !m["topic"].is_string() || !m.contains("msg") || !m["msg"].is_object())
        return note("rosbridge: ignored a publish without \"topic\" or \"msg\": " + shown());
      {
        std::lock_guard lock(mutex);
        latest[m["topic"].get<std::string>()] = TopicMessage{std::move(m["msg"]), Clock::now(), ++seq};
      }
      changed.notify_all();
    } else if (op == "status") {
      note("rosbridge: status: " + (m.contains("msg") ? m["msg"].dump() : text));
    } else if (op == "service_response") {
      if (m.contains("result") && m["result"].is_boolean() && !m["result"].get<bool>())
        note("rosbridge: service call " + (m.contains("service") ? m["service"].dump() : std::string("?")) + " failed: " +
             (m.contains("values") ? m["values"].dump() : std::string()));
    } else {
      note("rosbridge: ignored an unexpected op '" + op + "'");
    }
  }

  void send(std::string text) {
    auto c = conn;
    if (!c || !c->open) return;
    if (c->queue.size() > 1000) return note("rosbridge: the link is too slow; a message was dropped");
    c->queue.push_back(std::move(text));
    if (!c->writing) write(c);
  }

  void write(const std::shared_ptr<Conn>& c) {
    c->writing = true;
    c->ws.async_write(net::buffer(c->queue.front()), [this, c](beast::error_code ec, std::size_t) {
      if (ec) return fail(c, "write", ec);
      c->queue.pop_front();
      c->writing = false;
      if (!c->queue.empty()) write(c);
    });
  }

  void fail(const std::shared_ptr<Conn>& c, const char* what, beast::error_code ec) {
    if (c != conn) return;  // an earlier link's late handler
    conn.reset();
    beast::error_code ignored;
    beast::get_lowest_layer(c->ws).socket().close(ignored);
    bool was = false;
    {
      std::lock_guard lock(mutex);
      was = connected;
      connected = false;
    }
    changed.notify_all();
    if (stopping) return;
    if (was || backoff == 0)
      note(std::string("rosbridge: ") + (was ? "lost the link" : "cannot connect") + " to " + url.host + ":" + url.port +
           " (" + what + ": " + ec.message() + "); reconnecting");
    backoff = backoff == 0 ? options.backoff_min_s : std::min(backoff * 2, options.backoff_max_s);
    timer.expires_after(millis(backoff));
    timer.async_wait([this](beast::error_code e) {
      if (!e) connect();
    });
  }

  // The end: what was sent is written first (a shutdown's safe values are the last messages, and a
  // socket closed under a write loses them), then the WebSocket closing handshake (bounded by the
  // stream's handshake timeout), then the loop stops. Past `deadline` the socket is just closed.
  void finish(Clock::time_point deadline) {
    stopping = true;
    auto c = conn;
    if (c && c->open && (c->writing || !c->queue.empty()) && Clock::now() < deadline) {
      timer.expires_after(std::chrono::milliseconds(5));  // also cancels a reconnection's wait
      timer.async_wait([this, deadline](beast::error_code) { finish(deadline); });
      return;
    }
    if (c && c->open && !c->writing) {
      conn.reset();  // the pending read's failure is now an earlier link's
      c->ws.async_close(websocket::close_code::normal, [this, c](beast::error_code) {
        beast::error_code ignored;
        beast::get_lowest_layer(c->ws).socket().close(ignored);
        io.stop();
      });
      return;
    }
    close();
    io.stop();
  }

  void close() {
    stopping = true;
    timer.cancel();
    if (auto c = conn) {
      conn.reset();
      beast::error_code ignored;
      beast::get_lowest_layer(c->ws).socket().shutdown(tcp::socket::shutdown_both, ignored);
      beast::get_lowest_layer(c->ws).socket().close(ignored);
    }
  }
};

RosbridgeClient::RosbridgeClient(const std::string& url, RosbridgeOptions options)
    : impl_(std::make_shared<Impl>(parse_url(url), options)), url_(url) {
  Impl* p = impl_.get();
  net::post(p->io, [p] { p->connect(); });
  p->thread = std::thread([p] {
    auto guard = net::make_work_guard(p->io);
    p->io.run();
  });
}

RosbridgeClient::~RosbridgeClient() {
  Impl* p = impl_.get();
  // Posted after every publish and call already asked for, so finish() sees them queued; the loop
  // stops when it is done (the work guard keeps run() from returning by itself), and what is left
  // pending dies with the io_context.
  const Clock::time_point deadline = Clock::now() + std::chrono::seconds(1);
  net::post(p->io, [p, deadline] { p->finish(deadline); });
  p->thread.join();
}

void RosbridgeClient::advertise(const std::string& topic, const std::string& type) {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->advertised.emplace_back(topic, type);
  }
  Impl* p = impl_.get();
  net::post(p->io, [p, topic, type] { p->send(json{{"op", "advertise"}, {"topic", topic}, {"type", type}}.dump()); });
}

void RosbridgeClient::subscribe(const std::string& topic, const std::string& type) {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->subscribed.emplace_back(topic, type);
  }
  Impl* p = impl_.get();
  net::post(p->io, [p, topic, type] {
    p->send(json{{"op", "subscribe"}, {"topic", topic}, {"type", type}, {"queue_length", 1}}.dump());
  });
}

void RosbridgeClient::unsubscribe(const std::string& topic) {
  {
    std::lock_guard lock(impl_->mutex);
    auto& s = impl_->subscribed;
    s.erase(std::remove_if(s.begin(), s.end(), [&](const auto& e) { return e.first == topic; }), s.end());
  }
  Impl* p = impl_.get();
  net::post(p->io, [p, topic] { p->send(json{{"op", "unsubscribe"}, {"topic", topic}}.dump()); });
}

bool RosbridgeClient::publish(const std::string& topic, const json& msg) {
  if (!connected()) return false;
  Impl* p = impl_.get();
  std::string text = json{{"op", "publish"}, {"topic", topic}, {"msg", msg}}.dump();
  net::post(p->io, [p, text = std::move(text)]() mutable { p->send(std::move(text)); });
  return true;
}

bool RosbridgeClient::call_service(const std::string& service, const json& args, const std::string& type) {
  if (!connected()) return false;
  Impl* p = impl_.get();
  json m{{"op", "call_service"}, {"service", service}, {"args", args}};
  if (!type.empty()) m["type"] = type;
  net::post(p->io, [p, m]() mutable {
    m["id"] = "mnemo:" + std::to_string(++p->next_id);
    p->send(m.dump());
  });
  return true;
}

std::optional<TopicMessage> RosbridgeClient::latest(const std::string& topic) const {
  std::lock_guard lock(impl_->mutex);
  auto it = impl_->latest.find(topic);
  if (it == impl_->latest.end()) return std::nullopt;
  return it->second;
}

bool RosbridgeClient::connected() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->connected;
}

std::uint64_t RosbridgeClient::connections() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->connections;
}

Clock::time_point RosbridgeClient::connected_since() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->since;
}

bool RosbridgeClient::wait_connected(double seconds) const {
  std::unique_lock lock(impl_->mutex);
  return impl_->changed.wait_for(lock, millis(seconds), [&] { return impl_->connected; });
}

std::vector<std::string> RosbridgeClient::take_log() {
  std::lock_guard lock(impl_->mutex);
  return std::exchange(impl_->log, {});
}

}  // namespace mnemo::robot
