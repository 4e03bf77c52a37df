// The jsonl transport (issue #17): examples/robots/point_robot.py as a child process gives the run
// `mnemo simulate` gives for the same scenario: the same arrivals in the same order and the same
// memory propositions set, each within a second (the point robot stops on each waypoint, where the
// simulator carries the rest of a step over, so times drift a little). Over TCP, a robot in the
// test process that answers badly, then drops the link: the run holds, logs, and still ends well.
#include <gtest/gtest.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read_until.hpp>
#include <boost/asio/streambuf.hpp>
#include <boost/asio/write.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "support/child.hpp"
#include "support/temp_folder.hpp"

namespace mnemo::test {
namespace {

using test_support::Child;

using nlohmann::json;
namespace fs = std::filesystem;

const std::string kSpec = std::string(MNEMO_SOURCE_DIR) + "/examples/restaurant/restaurant.spec";

// A folder of its own (tests/support/temp_folder.hpp) under the name the tests use.
struct TempDir {
  test_support::TempDir temp;
  const fs::path& path = temp.dir();
  explicit TempDir(const std::string& name) : temp(name) {}
};

json read_json(const fs::path& p) { return json::parse(Child::slurp(p.string())); }

TEST(RunOverJsonl, APythonPointRobotRunsAsTheSimulator) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "/usr/bin/python3 is absent (scripts/install-deps.sh installs it)";
  TempDir dir("mnemo-jsonl");
  // 50 s: the truck, the loading dock and the customer's memory, up to the kitchen. Not longer:
  // standing in the loading dock the controller meets a goal every tick and so cycles through its
  // goals, and a robot whose ticks lag the simulator's by one (a real-time run) is pursuing
  // another goal when the customer comes, so it may serve the dining rooms in another order.
  std::ofstream(dir.path / "scenario.json") << R"({"duration": 50, "start": {"region": "entrance"}, "events": [
    {"sensor": "truck", "from": 1.0, "to": 1.5}, {"sensor": "customer", "from": 40, "to": 41}]})";
  Child sim = Child::start({MNEMO_BINARY, "simulate", kSpec, "--scenario", (dir.path / "scenario.json").string(), "--out",
                            (dir.path / "sim").string()},
                           dir.path.string());
  ASSERT_EQ(sim.wait(120), 0) << sim.err();
  std::ifstream trace(dir.path / "sim" / "trace.jsonl");
  std::string first;
  std::getline(trace, first);
  const json start = json::parse(first);
  // The simulator's speed: the map's diagonal over 30 s.
  const double speed = std::hypot(600.0, 400.0) / 30;
  std::ofstream(dir.path / "ROBOT.json") << json{
      {"transport", "jsonl"},
      {"command", {"/usr/bin/python3", std::string(MNEMO_SOURCE_DIR) + "/examples/robots/point_robot.py",
                   std::to_string(start["x"].get<double>()), std::to_string(start["y"].get<double>()),
                   std::to_string(speed), "truck", "1.0", "1.5", "customer", "40", "41"}},
      {"timeout_s", 5}}.dump();
  Child run = Child::start({MNEMO_BINARY, "run", kSpec, "--robot", (dir.path / "ROBOT.json").string(), "--out",
                            (dir.path / "run").string(), "--duration", "50", "--time-scale", "20"},
                           dir.path.string());
  ASSERT_EQ(run.wait(120), 0) << run.err();
  const json a = read_json(dir.path / "sim" / "summary.json"), b = read_json(dir.path / "run" / "summary.json");
  ASSERT_EQ(a["arrivals"].size(), b["arrivals"].size()) << a["arrivals"] << "\n" << b["arrivals"];
  for (std::size_t i = 0; i < a["arrivals"].size(); ++i) {
    EXPECT_EQ(a["arrivals"][i]["region"], b["arrivals"][i]["region"]) << i;
    EXPECT_NEAR(a["arrivals"][i]["t"].get<double>(), b["arrivals"][i]["t"].get<double>(), 1.0) << i;
  }
  ASSERT_EQ(a["memory"].size(), b["memory"].size());
  for (std::size_t i = 0; i < a["memory"].size(); ++i) {
    EXPECT_EQ(a["memory"][i]["name"], b["memory"][i]["name"]);
    ASSERT_EQ(a["memory"][i]["set"].size(), b["memory"][i]["set"].size()) << a["memory"][i]["name"];
    for (std::size_t k = 0; k < a["memory"][i]["set"].size(); ++k)
      EXPECT_NEAR(a["memory"][i]["set"][k].get<double>(), b["memory"][i]["set"][k].get<double>(), 1.0);
  }
}

// A TCP robot standing still in the entrance that answers its first reads with garbage, then drops
// the link once and takes the next connection.
TEST(RunOverJsonl, ATcpRobotThatMisbehavesHoldsTheRunWhichEndsWell) {
  namespace net = boost::asio;
  using tcp = net::ip::tcp;
  TempDir dir("mnemo-jsonl-tcp");
  net::io_context io;
  tcp::acceptor acceptor(io, tcp::endpoint(net::ip::make_address("127.0.0.1"), 0));
  const int port = acceptor.local_endpoint().port();
  std::atomic<bool> done{false};
  std::atomic<int> last_tux{-1};  // the last value set for wear_tux
  std::thread robot([&] {
    int requests = 0;
    for (int connection = 0; connection < 2 && !done; ++connection) {
      tcp::socket s(io);
      boost::system::error_code ec;
      acceptor.accept(s, ec);
      if (ec) return;
      net::streambuf buf;
      while (!done) {
        net::read_until(s, buf, '\n', ec);
        if (ec || done) break;
        std::istream is(&buf);
        std::string line;
        std::getline(is, line);
        json req = json::parse(line);
        ++requests;
        std::string answer = "{}";
        if (req["op"] == "set" && req["action"] == "wear_tux") last_tux = req["value"].get<bool>() ? 1 : 0;
        if (req["op"] == "pose") answer = R"({"x": 525, "y": 339})";
        if (req["op"] == "read") answer = requests < 40 ? "not json" : R"({"value": false})";
        if (connection == 0 && requests == 200) break;  // drop the link
        net::write(s, net::buffer(answer + "\n"), ec);
      }
    }
  });
  std::ofstream(dir.path / "ROBOT.json") << json{{"transport", "jsonl"}, {"address", "127.0.0.1:" + std::to_string(port)},
                                                 {"timeout_s", 1},
                                                 {"actions", {{"wear_tux", {{"safe", true}}}}}}.dump();
  Child run = Child::start({MNEMO_BINARY, "run", kSpec, "--robot", (dir.path / "ROBOT.json").string(), "--out",
                            (dir.path / "run").string(), "--duration", "20", "--time-scale", "4"},
                           dir.path.string());
  const int code = run.wait(120);
  done = true;
  {  // a robot thread still waiting in accept() is woken by one more connection, then sees `done`
    tcp::socket poke(io);
    boost::system::error_code ignored;
    poke.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)), ignored);
    robot.join();
  }
  ASSERT_EQ(code, 0) << run.err();
  EXPECT_NE(run.err().find("the robot's answer is not a JSON object: not json"), std::string::npos) << run.err();
  EXPECT_NE(run.err().find("holding: the link to the robot is down"), std::string::npos) << run.err();
  EXPECT_NE(run.err().find("resumed"), std::string::npos) << run.err();
  EXPECT_EQ(last_tux, 1) << "the run ends with every action at its safe value";
}

}  // namespace
}  // namespace mnemo::test
