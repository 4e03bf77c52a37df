#include "studio/server.hpp"

#include <boost/asio/dispatch.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <chrono>
#include <deque>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "studio/api_error.hpp"
#include "studio/request_guard.hpp"
#include "studio/studio.hpp"

namespace mnemo::studio {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

constexpr auto kBody = std::chrono::seconds(60);  // after the headers
constexpr std::size_t kMaxQueued = 512;  // messages waiting for a slow page; older steps are dropped past it

// One page's view of a live run: messages from the run are queued and written one at a time.
class LiveSession : public std::enable_shared_from_this<LiveSession> {
 public:
  LiveSession(tcp::socket&& socket, std::shared_ptr<LiveRun> run) : ws_(std::move(socket)), run_(std::move(run)) {}
  ~LiveSession() {
    if (subscriber_) run_->unsubscribe(subscriber_);
  }

  void start(http::request<http::string_body> request) {
    beast::get_lowest_layer(ws_).expires_never();
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.async_accept(request, beast::bind_front_handler(&LiveSession::on_accept, shared_from_this()));
  }

 private:
  void on_accept(beast::error_code ec) {
    if (ec) return;
    std::weak_ptr<LiveSession> weak = shared_from_this();
    auto executor = ws_.get_executor();
    subscriber_ = run_->subscribe([weak, executor](const std::string& message) {
      net::post(executor, [weak, message] {
        if (auto self = weak.lock()) self->send(message);
      });
    });
    read();
  }

  void read() { ws_.async_read(buffer_, beast::bind_front_handler(&LiveSession::on_read, shared_from_this())); }

  void on_read(beast::error_code ec, std::size_t) {
    if (ec) {
      if (subscriber_) run_->unsubscribe(subscriber_);
      subscriber_ = 0;
      return;
    }
    std::string text = beast::buffers_to_string(buffer_.data());
    buffer_.consume(buffer_.size());
    if (auto error = run_->command(text)) send(*error);
    read();
  }

  void send(const std::string& message) {
    if (queue_.size() >= kMaxQueued) queue_.erase(queue_.begin() + 1);  // the front is being written
    queue_.push_back(message);
    if (queue_.size() == 1) write();
  }

  void write() {
    ws_.text(true);
    ws_.async_write(net::buffer(queue_.front()), beast::bind_front_handler(&LiveSession::on_write, shared_from_this()));
  }

  void on_write(beast::error_code ec, std::size_t) {
    if (ec) return;
    queue_.pop_front();
    if (!queue_.empty()) write();
  }

  websocket::stream<beast::tcp_stream> ws_;
  std::shared_ptr<LiveRun> run_;
  beast::flat_buffer buffer_;
  std::deque<std::string> queue_;
  int subscriber_ = 0;
};

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& socket, Studio& studio, const RequestGuard& guard, const ServerOptions& options)
      : stream_(std::move(socket)), studio_(studio), guard_(guard), body_limit_(options.body_limit),
        header_timeout_(options.header_timeout) {}

  void start() { net::dispatch(stream_.get_executor(), beast::bind_front_handler(&HttpSession::read, shared_from_this())); }

 private:
  void read() {
    parser_.emplace();
    parser_->body_limit(body_limit_);
    stream_.expires_after(header_timeout_);
    http::async_read_header(stream_, buffer_, *parser_, beast::bind_front_handler(&HttpSession::on_header, shared_from_this()));
  }

  // Who asks is decided from the headers, before the body is read (request_guard.hpp).
  void on_header(beast::error_code ec, std::size_t bytes) {
    // A body declared over the limit fails here, with its headers read: who asks comes first.
    if (ec && ec != http::error::body_limit) return on_read(ec, bytes);
    const auto& h = parser_->get();
    auto header = [&](http::field f) { return std::string(h[f]); };
    GuardVerdict verdict = guard_.check({std::string(h.target()), header(http::field::host), header(http::field::origin),
                                         header(http::field::authorization), header(http::field::cookie)});
    if (!verdict.allowed()) return reply_denied(verdict);
    if (ec) return on_read(ec, bytes);
    set_cookie_ = std::move(verdict.set_cookie);
    stream_.expires_after(kBody);
    http::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&HttpSession::on_read, shared_from_this()));
  }

  void reply_denied(const GuardVerdict& verdict) {
    failed_ = true;
    if (parser_->get().target().starts_with("/api/"))
      return respond({verdict.status, "application/json", error_json(verdict.message).dump(), {}}, 11, false, false);
    std::string text = verdict.message;
    for (auto [from, to] : {std::pair{'&', "&amp;"}, std::pair{'<', "&lt;"}, std::pair{'>', "&gt;"}})
      for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + 1)) text.replace(at, 1, to);
    respond({verdict.status, "text/html; charset=utf-8",
             "<!doctype html><title>mnemo studio</title><h1>mnemo studio: refused</h1><p>" + text + "</p>\n", {}},
            11, false, false);
  }

  void on_read(beast::error_code ec, std::size_t) {
    if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == net::error::operation_aborted) return close();
    if (ec == http::error::body_limit)
      return reply_error(413, "the request body is over the limit of " + std::to_string(body_limit_ >> 20) + " MiB", 11);
    if (ec && ec.category() == http::make_error_code(http::error::end_of_stream).category()) return reply_error(400, "malformed HTTP request: " + ec.message(), 11);
    if (ec) return close();
    http::request<http::string_body> request = parser_->release();
    if (websocket::is_upgrade(request)) return upgrade(std::move(request));
    HttpAnswer answer = studio_.handle({std::string(request.method_string()), std::string(request.target()), request.body()});
    respond(std::move(answer), request.version(), request.keep_alive(), request.method() == http::verb::head);
  }

  void upgrade(http::request<http::string_body> request) {
    std::string target(request.target());
    target = target.substr(0, target.find('?'));  // ?token=
    std::string id;
    const std::string prefix = "/api/runs/", suffix = "/live";
    if (target.starts_with(prefix) && target.ends_with(suffix) && target.size() > prefix.size() + suffix.size())
      id = target.substr(prefix.size(), target.size() - prefix.size() - suffix.size());
    if (id.empty()) {
      return respond({404, "application/json", error_json("no WebSocket at " + target + " (expected /api/runs/ID/live)").dump(), {}},
                     request.version(), false, false);
    }
    std::shared_ptr<LiveRun> run;
    try {
      run = studio_.runs().find(id);
    } catch (const ApiError& e) {
      return respond({e.status(), "application/json", error_json(e.what()).dump(), {}}, request.version(), false, false);
    }
    std::make_shared<LiveSession>(stream_.release_socket(), std::move(run))->start(std::move(request));
  }

  void respond(HttpAnswer answer, unsigned version, bool keep_alive, bool head) {
    auto response = std::make_shared<http::response<http::string_body>>(static_cast<http::status>(answer.status), version);
    response->set(http::field::server, "mnemo studio");
    response->set(http::field::content_type, answer.content_type);
    response->set(http::field::cache_control, "no-store");
    if (!answer.filename.empty())
      response->set(http::field::content_disposition, "attachment; filename=\"" + answer.filename + "\"");
    if (!set_cookie_.empty()) response->set(http::field::set_cookie, std::exchange(set_cookie_, {}));
    response->keep_alive(keep_alive);
    response->body() = std::move(answer.body);
    response->prepare_payload();
    if (head) response->body().clear();
    response_ = response;
    http::async_write(stream_, *response_, beast::bind_front_handler(&HttpSession::on_write, shared_from_this(), !keep_alive));
  }

  // An answer after which the connection cannot go on (the parser's state is lost).
  void reply_error(int status, const std::string& message, unsigned version) {
    failed_ = true;
    respond({status, "application/json", error_json(message).dump(), {}}, version, false, false);
  }

  void on_write(bool close_after, beast::error_code ec, std::size_t) {
    response_.reset();
    if (ec) return close();
    if (failed_) return drain();
    if (close_after) return close();
    read();
  }

  // After a 413 the client may still be sending its body: read and drop it for a while, so that
  // closing does not reset the connection before the client has read the answer.
  void drain() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    stream_.expires_after(std::chrono::seconds(5));
    scratch_.resize(1 << 16);
    stream_.async_read_some(net::buffer(scratch_), beast::bind_front_handler(&HttpSession::on_drain, shared_from_this()));
  }

  void on_drain(beast::error_code ec, std::size_t) {
    if (ec) return close();
    stream_.async_read_some(net::buffer(scratch_), beast::bind_front_handler(&HttpSession::on_drain, shared_from_this()));
  }

  void close() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_both, ignored);
    stream_.close();
  }

  beast::tcp_stream stream_;
  Studio& studio_;
  const RequestGuard& guard_;
  std::size_t body_limit_;
  std::chrono::milliseconds header_timeout_;
  std::string set_cookie_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::shared_ptr<http::response<http::string_body>> response_;
  std::vector<char> scratch_;
  bool failed_ = false;
};

}  // namespace

struct Server::Impl {
  Impl(Studio& s, const ServerOptions& o)
      : studio(s), options(o), io(std::max(1, o.threads)), acceptor(net::make_strand(io)), signals(io) {}

  void accept() {
    acceptor.async_accept(net::make_strand(io), [this](beast::error_code ec, tcp::socket socket) {
      if (ec == net::error::operation_aborted || !acceptor.is_open()) return;
      if (!ec) std::make_shared<HttpSession>(std::move(socket), studio, *guard, options)->start();
      accept();
    });
  }

  Studio& studio;
  ServerOptions options;
  net::io_context io;
  tcp::acceptor acceptor;
  net::signal_set signals;
  std::atomic<bool> stopping{false};
  std::optional<RequestGuard> guard;  // once the port is known
};

Server::Server(Studio& studio, const ServerOptions& options) : impl_(std::make_unique<Impl>(studio, options)) {
  tcp::endpoint endpoint(net::ip::make_address(options.host), options.port);
  tcp::acceptor& a = impl_->acceptor;
  a.open(endpoint.protocol());
  a.set_option(net::socket_base::reuse_address(true));
  a.bind(endpoint);
  a.listen(net::socket_base::max_listen_connections);
  impl_->guard.emplace(GuardOptions{options.token, options.host, port()});
  if (options.stop_on_signals) {
    impl_->signals.add(SIGINT);
    impl_->signals.add(SIGTERM);
    impl_->signals.async_wait([this](beast::error_code ec, int) {
      if (!ec) stop();
    });
  }
}

Server::~Server() { stop(); }

unsigned short Server::port() const { return impl_->acceptor.local_endpoint().port(); }

void Server::run() {
  impl_->accept();
  std::vector<std::thread> threads;
  for (int i = 1; i < impl_->options.threads; ++i) threads.emplace_back([this] { impl_->io.run(); });
  impl_->io.run();
  for (auto& t : threads) t.join();
}

void Server::stop() {
  if (impl_->stopping.exchange(true)) return;
  // Runs and jobs first: their threads post messages to the sessions of this io_context.
  impl_->studio.shutdown();
  net::post(impl_->acceptor.get_executor(), [this] {
    beast::error_code ignored;
    impl_->acceptor.close(ignored);
    impl_->signals.cancel(ignored);
    impl_->io.stop();
  });
}

}  // namespace mnemo::studio
