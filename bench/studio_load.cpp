// The studio under load (#28): N live runs of the restaurant at speed x50 (the heaviest pacing, 50
// ticks a period), each watched by M WebSocket clients, on one `mnemo studio`. For each N x M: the
// updates a client gets a second (20 when on time), the share that came late (more than 1.5
// periods, 75 ms, after the one before), the worst gap, the pace of the runs' time against the wall
// clock (1: on time; a run that falls behind does not rush to catch up), and the studio's CPU.
// Measured, not asserted; the clients run in this process, on the same machine.
//
//   mnemo-studio-load MNEMO_BINARY EXAMPLES_FOLDER [SECONDS_EACH] [RUNS,RUNS,...] [CLIENTS,CLIENTS,...]
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "http_exchange.hpp"  // tests/studio/
#include "studio_process.hpp"

namespace beast = boost::beast;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kSpeed = 50;
constexpr double kPeriod = 0.05;

std::vector<int> numbers(const std::string& list) {
  std::vector<int> out;
  std::istringstream in(list);
  for (std::string n; std::getline(in, n, ',');) out.push_back(std::stoi(n));
  return out;
}

// One page's WebSocket: every step's arrival and run time.
struct Watcher {
  explicit Watcher(net::io_context& io) : ws(io) {}
  beast::websocket::stream<tcp::socket> ws;
  beast::flat_buffer buffer;
  std::vector<double> arrivals, times;  // wall seconds since the window began; run time t
  Clock::time_point begin;
  bool recording = false;

  void read() {
    ws.async_read(buffer, [this](beast::error_code ec, std::size_t) {
      if (ec) return;
      json m = json::parse(beast::buffers_to_string(buffer.data()), nullptr, false);
      buffer.consume(buffer.size());
      if (recording && m.is_object() && m["type"] == "step") {
        arrivals.push_back(std::chrono::duration<double>(Clock::now() - begin).count());
        times.push_back(m["t"].get<double>());
      }
      read();
    });
  }
};

class Client {
 public:
  explicit Client(const mnemo::bench::StudioProcess& studio) : studio_(studio) {}
  json call(const std::string& method, const std::string& target, const std::string& body = "") {
    net::io_context io;
    tcp::socket socket(io);
    socket.connect({net::ip::make_address("127.0.0.1"), studio_.port()});
    auto r = mnemo::testing::http_exchange(socket, method, target,
                                           {{"Host", studio_.host()}, {"Authorization", "token " + studio_.token()}}, body);
    return json::parse(r.body);
  }
  // A run at x50, once it runs.
  std::string start_run(const std::string& text) {
    json run = call("POST", "/api/runs", json{{"path", "restaurant/restaurant.spec"}, {"text", text}, {"speed", kSpeed}}.dump());
    const std::string id = run.at("run");
    while (run["state"] == "synthesizing") {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      run = call("GET", "/api/runs/" + id);
    }
    if (run["state"] != "running") throw std::runtime_error("the run did not start: " + run.dump());
    return id;
  }

 private:
  const mnemo::bench::StudioProcess& studio_;
};

json measure(const mnemo::bench::StudioProcess& studio, const std::string& text, int runs, int clients, double seconds) {
  Client client(studio);
  std::vector<std::string> ids;
  for (int i = 0; i < runs; ++i) ids.push_back(client.start_run(text));
  net::io_context io;
  std::vector<std::unique_ptr<Watcher>> watchers;
  for (const std::string& id : ids)
    for (int k = 0; k < clients; ++k) {
      auto w = std::make_unique<Watcher>(io);
      w->ws.next_layer().connect({net::ip::make_address("127.0.0.1"), studio.port()});
      w->ws.handshake(studio.host(), "/api/runs/" + id + "/live?token=" + studio.token());
      w->read();
      watchers.push_back(std::move(w));
    }
  io.run_for(std::chrono::milliseconds(500));  // the first status and step of each
  const auto begin = Clock::now();
  for (auto& w : watchers) w->begin = begin, w->recording = true;
  const double cpu_before = studio.cpu_seconds();
  io.run_for(std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::duration<double>(seconds)));
  const double wall = std::chrono::duration<double>(Clock::now() - begin).count(), cpu = studio.cpu_seconds() - cpu_before;

  long updates = 0, late = 0;
  double worst = 0, slowest_pace = 1e9;
  for (const auto& w : watchers) {
    updates += static_cast<long>(w->arrivals.size());
    for (std::size_t i = 1; i < w->arrivals.size(); ++i) {
      const double gap = w->arrivals[i] - w->arrivals[i - 1];
      worst = std::max(worst, gap);
      if (gap > 1.5 * kPeriod) ++late;
    }
    if (w->arrivals.size() > 1) {
      const double pace = (w->times.back() - w->times.front()) / (kSpeed * (w->arrivals.back() - w->arrivals.front()));
      slowest_pace = std::min(slowest_pace, pace);
    }
  }
  for (auto& w : watchers) {
    beast::error_code ignored;
    w->ws.next_layer().close(ignored);
  }
  for (const std::string& id : ids) client.call("DELETE", "/api/runs/" + id);
  const double clients_total = static_cast<double>(watchers.size());
  return {{"figure", "studio_load"}, {"runs", runs}, {"clients_per_run", clients}, {"seconds", wall},
          {"updates_per_client_second", updates / clients_total / wall},
          {"late_share", updates > 0 ? static_cast<double>(late) / static_cast<double>(updates) : 1.0},
          {"worst_gap_ms", worst * 1000}, {"slowest_run_pace", slowest_pace},
          {"server_cpu_share_of_one_core", cpu / wall}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: mnemo-studio-load MNEMO_BINARY EXAMPLES_FOLDER [SECONDS_EACH] [RUNS,...] [CLIENTS,...]\n";
    return 2;
  }
  const double seconds = argc > 3 ? std::stod(argv[3]) : 5;
  const std::vector<int> runs = numbers(argc > 4 ? argv[4] : "1,4,8,16"), clients = numbers(argc > 5 ? argv[5] : "1,4");
  std::ifstream in(std::string(argv[2]) + "/restaurant/restaurant.spec");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    const mnemo::bench::StudioProcess studio(argv[1], argv[2]);
    for (int m : clients)
      for (int n : runs) std::cout << measure(studio, text, n, m, seconds).dump() << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "mnemo-studio-load: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
