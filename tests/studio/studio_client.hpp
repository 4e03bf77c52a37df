// The studio's tests: a studio over a fresh copy of the examples in a temporary folder, served on
// 127.0.0.1 at a port the system chooses, and a small Beast client for HTTP and the live WebSocket.
// Every socket has send and receive timeouts, so no test can hang on a silent server.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "http_exchange.hpp"
#include "studio/child_process.hpp"
#include "studio/server.hpp"
#include "studio/studio.hpp"
#include "support/shell.hpp"
#include "support/temp_folder.hpp"

namespace mnemo::testing {

namespace fs = std::filesystem;
namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using nlohmann::json;

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void spit(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// A fresh temporary folder holding a copy of the repository's examples/.
class TempFolder {
 public:
  TempFolder() {
    fs::create_directories(temp_ / "tasks");
    fs::copy(fs::path(MNEMO_SOURCE_DIR) / "examples", temp_ / "tasks", fs::copy_options::recursive);
  }
  fs::path tasks() const { return temp_ / "tasks"; }
  fs::path outside() const { return temp_.dir(); }

 private:
  test_support::TempDir temp_{"mnemo-studio-test"};
};

inline void set_timeouts(tcp::socket& socket, int seconds) {
  timeval tv{seconds, 0};
  setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  setsockopt(socket.native_handle(), SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
}

// The secret of the in-process studios (mnemo studio makes a new one at each start).
inline const std::string kTestToken = "0123456789abcdef0123456789abcdef0123456789abcdef";

inline std::string host_of(unsigned short port) { return "127.0.0.1:" + std::to_string(port); }

struct Reply {
  int status = 0;
  std::string body;
  std::string content_type;
  json j() const { return json::parse(body); }
};

// An in-process studio with its server on a thread.
class StudioFixture : public ::testing::Test {
 public:
  void SetUp() override {
    studio::set_child_binary(MNEMO_BINARY);  // this program is not mnemo
    studio::StudioOptions options;
    options.folder = folder_.tasks();
    options.web_dir = folder_.outside() / "no-web";
    options.limits.seconds = 120;
    studio_ = std::make_unique<studio::Studio>(options);
    server_options_.token = kTestToken;
    server_ = std::make_unique<studio::Server>(*studio_, server_options_);
    thread_ = std::thread([this] { server_->run(); });
  }
  void TearDown() override {
    server_->stop();
    thread_.join();
    server_.reset();
    studio_.reset();
  }

  unsigned short port() const { return server_->port(); }

  tcp::socket connect() {
    net::io_context& io = io_;
    tcp::socket socket(io);
    socket.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port()));
    set_timeouts(socket, 30);
    return socket;
  }

  Reply call(const std::string& method, const std::string& target, const std::string& body = "") {
    tcp::socket socket = connect();
    HttpReply r = http_exchange(socket, method, target,
                                {{"Host", host_of(port())}, {"Authorization", "token " + kTestToken}, {"Content-Type", "application/json"}},
                                body);
    return {r.status, r.body, r.content_type};
  }
  Reply call(const std::string& method, const std::string& target, const json& body) { return call(method, target, body.dump()); }

  std::string spec_text(const std::string& path = "restaurant/restaurant.spec") { return slurp(folder_.tasks() / path); }

  // Polls a job until it has ended (at most `seconds`).
  json wait_job(const std::string& id, double seconds = 120) {
    auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    json j;
    while (std::chrono::steady_clock::now() < end) {
      j = call("GET", "/api/jobs/" + id).j();
      if (j["state"] != "running") return j;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return j;
  }

  // GET /api/runs/ID until the run is no longer "synthesizing" (at most `seconds`): its description.
  json wait_run(const std::string& id, double seconds = 120) {
    json j = call("GET", "/api/runs/" + id).j();
    auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (j["state"] == "synthesizing" && std::chrono::steady_clock::now() < end) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      j = call("GET", "/api/runs/" + id).j();
    }
    return j;
  }
  // POST /api/runs, which answers at once with the run "synthesizing", then wait_run: the run
  // "running" or "failed". A refused request's answer is returned as it is ({"error"}, no "run").
  json start_and_wait(const json& body) {
    Reply r = call("POST", "/api/runs", body);
    if (r.status != 200) return r.j();
    json j = r.j();
    EXPECT_TRUE(j["state"] == "synthesizing" || j["state"] == "running") << j;
    return wait_run(j["run"]);
  }
  json restaurant_run(json more = json::object()) {
    json body{{"path", "restaurant/restaurant.spec"}, {"text", spec_text()}};
    body.update(more);
    return start_and_wait(body);
  }

  TempFolder folder_;
  studio::ServerOptions server_options_;  // a fixture's constructor may change them
  net::io_context io_;
  std::unique_ptr<studio::Studio> studio_;
  std::unique_ptr<studio::Server> server_;
  std::thread thread_;
};

// The live run's WebSocket, read with a deadline.
class LiveClient {
 public:
  LiveClient(unsigned short port, const std::string& run, const std::string& token = kTestToken) : ws_(io_) {
    tcp::socket& socket = ws_.next_layer();
    socket.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
    set_timeouts(socket, 10);
    ws_.set_option(beast::websocket::stream_base::decorator([token](beast::websocket::request_type& r) {
      r.set(http::field::authorization, "token " + token);
    }));
    ws_.handshake(host_of(port), "/api/runs/" + run + "/live");
  }
  ~LiveClient() {
    beast::error_code ignored;
    ws_.next_layer().close(ignored);
  }
  // The next message, within `seconds`: an asynchronous read run for that long, since a blocking
  // one waits for ever once the socket's receive timeout has passed (Asio polls again after EAGAIN).
  json next(double seconds = 10) {
    beast::flat_buffer buffer;
    beast::error_code ec;
    bool done = false;
    ws_.async_read(buffer, [&](beast::error_code e, std::size_t) { ec = e, done = true; });
    io_.restart();
    io_.run_for(std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::duration<double>(seconds)));
    if (!done) {
      beast::error_code ignored;
      ws_.next_layer().cancel(ignored);
      io_.restart();
      io_.run_for(std::chrono::seconds(1));
      throw std::runtime_error("no message from the live run within " + std::to_string(seconds) + " s");
    }
    if (ec) throw beast::system_error(ec);
    return json::parse(beast::buffers_to_string(buffer.data()));
  }
  void send(const json& message) { send_text(message.dump()); }
  void send_text(const std::string& text) {
    ws_.text(true);
    ws_.write(net::buffer(text));
  }
  // Reads messages until `until` holds for one (returned) or `seconds` pass (nullopt).
  template <class F>
  std::optional<json> read_until(F until, double seconds) {
    auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (auto now = std::chrono::steady_clock::now(); now < end; now = std::chrono::steady_clock::now()) {
      json m;
      try {
        m = next(std::min(10.0, std::chrono::duration<double>(end - now).count() + 0.01));
      } catch (const std::runtime_error&) {  // silent until the deadline
        if (std::chrono::steady_clock::now() >= end) return std::nullopt;
        throw;
      }
      if (until(m)) return m;
    }
    return std::nullopt;
  }

 private:
  net::io_context io_;
  beast::websocket::stream<tcp::socket> ws_;
};

using test_support::shell;  // a shell command's output and error together

// What a studio must not leak, counted in this process (the in-process studio's): its threads and
// its child processes (pids whose parent is this process).
inline int thread_count() {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator("/proc/self/task")) ++n;
  return n;
}
inline std::vector<int> child_pids() {
  std::vector<int> out;
  const std::string me = std::to_string(::getpid());
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.empty() || !std::all_of(name.begin(), name.end(), ::isdigit)) continue;
    std::string stat = slurp(e.path() / "stat");
    std::size_t close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 2));
    std::string state, ppid;
    rest >> state >> ppid;
    if (ppid == me) out.push_back(std::stoi(name));
  }
  return out;
}

}  // namespace mnemo::testing
