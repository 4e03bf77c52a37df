// The studio's figures (issue #16), measured, not asserted: the compile endpoint's latency for the
// restaurant, in process (Studio::handle, what the server spends) and over 127.0.0.1 (what a page
// waits for), and a live run at speed x1 watched for S seconds over its WebSocket: the updates a
// second it sends and the share of one core the `mnemo studio` process uses meanwhile (utime +
// stime from /proc/PID/stat).
//
//   mnemo-studio-bench MNEMO_BINARY EXAMPLES_FOLDER [SECONDS]
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "http_exchange.hpp"  // tests/studio/
#include "studio_process.hpp"
#include "studio/studio.hpp"

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

void report(const char* name, std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  std::cout << json{{"figure", name}, {"runs", ms.size()}, {"median_ms", ms[ms.size() / 2]},
                    {"p95_ms", ms[ms.size() * 95 / 100]}, {"max_ms", ms.back()}}.dump() << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: mnemo-studio-bench MNEMO_BINARY EXAMPLES_FOLDER [SECONDS]\n";
    return 2;
  }
  const std::string binary = argv[1], folder = argv[2];
  const double seconds = argc > 3 ? std::stod(argv[3]) : 10;
  const std::string text = slurp(folder + "/restaurant/restaurant.spec");
  const json compile = {{"path", "restaurant/restaurant.spec"}, {"text", text}};

  {  // In process: what the server spends on one compile request.
    mnemo::studio::StudioOptions options;
    options.folder = folder;
    mnemo::studio::Studio studio(options);
    std::vector<double> ms;
    for (int i = 0; i < 100; ++i) {
      auto t = Clock::now();
      mnemo::studio::HttpAnswer a = studio.handle({"POST", "/api/compile", compile.dump()});
      ms.push_back(ms_since(t));
      if (a.status != 200) return 1;
    }
    report("compile_restaurant_in_process", ms);
  }

  net::io_context io;
  int status_code = 0;
  try {
    const mnemo::bench::StudioProcess studio(binary, folder);
    const unsigned short port = studio.port();
    const std::string& token = studio.token();
    const std::string host = studio.host();
    tcp::socket socket(io);
    socket.connect({net::ip::make_address("127.0.0.1"), port});
    auto call = [&](const std::string& target, const std::string& body) {
      return mnemo::testing::http_exchange(socket, "POST", target, {{"Host", host}, {"Authorization", "token " + token}}, body).body;
    };
    std::vector<double> ms;
    for (int i = 0; i < 100; ++i) {
      auto t = Clock::now();
      call("/api/compile", compile.dump());
      ms.push_back(ms_since(t));
    }
    report("compile_restaurant_over_loopback", ms);

    json run = json::parse(call("/api/runs", json{{"path", "restaurant/restaurant.spec"}, {"text", text}, {"speed", 1}}.dump()));
    beast::websocket::stream<tcp::socket> ws(io);
    ws.next_layer().connect({net::ip::make_address("127.0.0.1"), port});
    ws.handshake(host, "/api/runs/" + run["run"].get<std::string>() + "/live?token=" + token);
    for (json m; m["state"] != "running";) {  // POST answers while the run synthesizes
      beast::flat_buffer buffer;
      ws.read(buffer);
      m = json::parse(beast::buffers_to_string(buffer.data()));
      if (m["state"] == "failed") throw std::runtime_error("the run failed: " + m.dump());
    }
    const double cpu_before = studio.cpu_seconds();
    const auto begin = Clock::now();
    long steps = 0;
    while (ms_since(begin) < seconds * 1000) {
      beast::flat_buffer buffer;
      ws.read(buffer);
      if (json::parse(beast::buffers_to_string(buffer.data()))["type"] == "step") ++steps;
    }
    const double wall = ms_since(begin) / 1000, cpu = studio.cpu_seconds() - cpu_before;
    std::cout << json{{"figure", "live_run_x1"}, {"seconds", wall}, {"updates", steps}, {"updates_per_second", steps / wall},
                      {"server_cpu_seconds", cpu}, {"server_cpu_share_of_one_core", cpu / wall}}.dump() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "mnemo-studio-bench: " << e.what() << "\n";
    status_code = 1;
  }
  return status_code;
}
