// The ros1 transport (issue #30) against the real thing: Debian's rosmaster on a free port of
// 127.0.0.1 and examples/robots/point_robot_ros1.py, a rospy node with a real actionlib
// SimpleActionServer for move_base. mnemo runs the restaurant on it as a node of that graph.
// Skipped, saying so, where mnemo was built without roscpp or rospy and rosmaster are absent.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <boost/asio/ip/tcp.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "support/child.hpp"
#include "support/temp_folder.hpp"

namespace mnemo::test {
namespace {

using nlohmann::json;
using test_support::Child;
using test_support::TempDir;
namespace fs = std::filesystem;

const std::string kSpec = std::string(MNEMO_SOURCE_DIR) + "/examples/restaurant/restaurant.spec";
const std::string kRobot = std::string(MNEMO_SOURCE_DIR) + "/examples/robots/point_robot_ros1.py";

int free_port() {
  boost::asio::io_context io;
  boost::asio::ip::tcp::acceptor a(io, {boost::asio::ip::make_address("127.0.0.1"), 0});
  return a.local_endpoint().port();
}

bool port_answers(int port) {
  boost::asio::io_context io;
  boost::asio::ip::tcp::socket s(io);
  boost::system::error_code ec;
  s.connect({boost::asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)}, ec);
  return !ec;
}

std::vector<json> read_events(const fs::path& file) {
  std::vector<json> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (auto j = json::parse(line, nullptr, false); !j.is_discarded()) out.push_back(j);
  return out;
}

// A ROS graph of its own: a master on a free port and the point robot, both ended (by pid) with the test.
class Ros1Graph : public ::testing::Test {
 protected:
  void SetUp() override {
#ifndef MNEMO_ROS1
    GTEST_SKIP() << "mnemo was built without ROS 1 (scripts/install-deps.sh test installs libroscpp-dev and the rest)";
#endif
    for (const char* p : {"/usr/bin/rosmaster", "/usr/bin/python3"})
      if (!fs::exists(p)) GTEST_SKIP() << p << " is absent (scripts/install-deps.sh test installs python3-rosmaster)";
    port_ = free_port();
    master_uri_ = "http://127.0.0.1:" + std::to_string(port_);
    // Every child (rosmaster, the robot, mnemo) inherits this: the graph stays on 127.0.0.1, its logs
    // in the test's folder.
    setenv("ROS_MASTER_URI", master_uri_.c_str(), 1);
    setenv("ROS_HOSTNAME", "127.0.0.1", 1);
    setenv("ROS_HOME", dir_.dir().c_str(), 1);
    start_master();
  }
  void TearDown() override {
    for (Child* c : {&robot_, &master_})
      if (c->pid > 0) {
        c->signal(SIGTERM);
        if (c->wait(5) == 999) ADD_FAILURE() << "a child did not end on SIGTERM";
      }
  }
  void start_master() {
    master_ = Child::start({"/usr/bin/python3", "/usr/bin/rosmaster", "--core", "-p", std::to_string(port_)},
                           dir_.path("master.out"), dir_.path("master.err"));
    for (int i = 0; i < 200 && !port_answers(port_); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ASSERT_TRUE(port_answers(port_)) << Child::slurp(dir_.path("master.err"));
  }
  // The robot starts in the entrance (525, 339) in map units, which are its frame here.
  void start_robot(const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"/usr/bin/python3", kRobot, "525", "339", "150", "--action", "wear_tux",
                                     "--events", dir_.path("events.jsonl")};
    args.insert(args.end(), extra.begin(), extra.end());
    robot_ = Child::start(args, dir_.path("robot.out"), dir_.path("robot.err"));
  }
  std::string robot_json() const {
    json motion = {{"action", "/move_base"}};
    if (simple_goals_) motion = {{"goal_topic", "/move_base_simple/goal"}, {"tolerance", 1}};
    return json{{"transport", "ros1"},
                {"master_uri", master_uri_},
                {"sensors",
                 {{"truck", {{"topic", "/truck"}}}, {"customer", {{"topic", "/customer"}}}, {"order", {{"topic", "/order"}, {"timeout_s", 0}}}}},
                {"actions", {{"wear_tux", {{"topic", "/wear_tux"}, {"safe", false}}}}},
                {"motion", motion}}
        .dump();
  }
  Child run(double duration, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {MNEMO_BINARY, "run", kSpec, "--robot", dir_.write("ROBOT.json", robot_json()), "--out",
                                     dir_.path("run"), "--duration", std::to_string(duration)};
    args.insert(args.end(), extra.begin(), extra.end());
    return Child::start(args, dir_.path("run.out"), dir_.path("run.err"));
  }
  // A ROS tool's standard output (rosbag, rostopic), or the failure with what it said.
  std::string tool(const std::vector<std::string>& args) {
    Child c = Child::start(args, dir_.path("tool.out"), dir_.path("tool.err"));
    const int code = c.wait(60);
    EXPECT_EQ(code, 0) << args[1] << ": " << c.err();
    return c.out();
  }
  json summary() const { return json::parse(Child::slurp(dir_.path("run/summary.json"))); }
  std::vector<json> events() const { return read_events(dir_ / "events.jsonl"); }

  TempDir dir_{"mnemo-ros1"};
  int port_ = 0;
  std::string master_uri_;
  Child master_, robot_;
  bool simple_goals_ = false;
};

double set_time(const json& summary, const std::string& memory) {
  for (const json& m : summary["memory"])
    if (m["name"] == memory && !m["set"].empty()) return m["set"][0].get<double>();
  return -1;
}

// The restaurant on a move_base robot: an order pulse of 0.2 s during the first motion (entrance to
// the check-in desk) is remembered, and the robot later goes to the kitchen as the memory demands.
// The end of the run cancels the goal under way (the action server sees it preempted, with no new
// goal) and publishes every action's safe value.
TEST_F(Ros1Graph, TheRestaurantRunsOnMoveBaseRemembersAPulseAndShutsDownSafely) {
  start_robot({"--window", "truck", "1", "1.5", "--window", "customer", "8", "9", "--pulse", "order", "1", "0.3", "0.2"});
  Child mnemo = run(20, {"--bag", dir_.path("run.bag")});
  ASSERT_EQ(mnemo.wait(90), 0) << mnemo.err();
  const json s = summary();
  ASSERT_GE(s["arrivals"].size(), 3u) << s["arrivals"];
  EXPECT_EQ(s["arrivals"][1]["region"], "check_in_desk") << s["arrivals"];
  const double first_arrival = s["arrivals"][1]["t"].get<double>();
  const double ordered = set_time(s, "m_order_kitchen");
  ASSERT_GE(ordered, 0) << "the order was not remembered: " << s["memory"];
  EXPECT_LT(ordered, first_arrival) << "the pulse came during the first motion";
  bool kitchen = false;
  for (const json& a : s["arrivals"]) kitchen = kitchen || (a["region"] == "kitchen" && a["t"].get<double>() > ordered);
  EXPECT_TRUE(kitchen) << "the memory of the order sends the robot to the kitchen: " << s["arrivals"];

  const std::vector<json> ev = events();
  int goals = 0, succeeded = 0;
  for (const json& e : ev) {
    goals += e["event"] == "goal";
    succeeded += e["event"] == "succeeded";
  }
  EXPECT_GE(goals, 3);
  EXPECT_GE(succeeded, 2) << "the action server reports its goals done";
  // The last goal was cancelled, not replaced, and wear_tux (true after the loading dock) ends false.
  int last_goal = -1, last_cancel = -1, last_tux = -1, tux_true = -1;
  for (std::size_t i = 0; i < ev.size(); ++i) {
    if (ev[i]["event"] == "goal") last_goal = static_cast<int>(i);
    if (ev[i]["event"] == "preempted" && ev[i]["new_goal"] == false) last_cancel = static_cast<int>(i);
    if (ev[i]["event"] == "action" && ev[i]["name"] == "wear_tux") {
      last_tux = static_cast<int>(i);
      if (ev[i]["value"] == true) tux_true = static_cast<int>(i);
    }
  }
  ASSERT_GE(last_goal, 0);
  EXPECT_GT(last_cancel, last_goal) << "the shutdown cancels the goal under way";
  ASSERT_GE(last_tux, 0);
  EXPECT_GE(tux_true, 0) << "wear_tux was set after the loading dock";
  EXPECT_EQ(ev[last_tux]["value"], false) << "wear_tux ends at its safe value";
  EXPECT_NE(mnemo.err().find("the robot is stopped and every action is at its safe value"), std::string::npos);

  // --bag: a real rosbag, read by ROS's own tools.
  if (!fs::exists("/usr/bin/rosbag")) GTEST_SKIP() << "/usr/bin/rosbag is absent (python3-rosbag): the bag is not read back";
  EXPECT_FALSE(fs::exists(dir_ / "run.bag.part"));
  const std::string info = tool({"/usr/bin/python3", "/usr/bin/rosbag", "info", dir_.path("run.bag")});
  for (const char* t : {"/mnemo/pose", "/mnemo/region", "/mnemo/target", "/mnemo/prop/m_order_kitchen", "/mnemo/prop/wear_tux",
                        "geometry_msgs/PoseStamped", "std_msgs/String", "std_msgs/Bool"})
    EXPECT_NE(info.find(t), std::string::npos) << t << "\n" << info;
  // The regions in the bag are the arrivals of the summary, in order.
  const std::string regions = tool({"/usr/bin/python3", "/usr/bin/rostopic", "echo", "-b", dir_.path("run.bag"), "-p", "/mnemo/region"});
  std::vector<std::string> in_bag;
  std::istringstream lines(regions);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty() && line[0] != '%') in_bag.push_back(line.substr(line.rfind(',') + 1));
  ASSERT_EQ(in_bag.size(), s["arrivals"].size()) << regions;
  for (std::size_t i = 0; i < in_bag.size(); ++i) EXPECT_EQ(in_bag[i], s["arrivals"][i]["region"].get<std::string>()) << i;
}

// move_base's other door: PoseStamped goals on /move_base_simple/goal, withdrawn at the end by an
// empty actionlib_msgs/GoalID on /move_base/cancel, which the robot hears while still moving.
TEST_F(Ros1Graph, GoalsOnMoveBaseSimpleGoalAreCancelledOnItsCancelTopic) {
  simple_goals_ = true;
  start_robot({"--window", "truck", "0.5", "1", "--window", "customer", "2", "3", "--sensor", "order"});
  Child mnemo = run(6);
  ASSERT_EQ(mnemo.wait(90), 0) << mnemo.err();
  const json s = summary();
  ASSERT_GE(s["arrivals"].size(), 3u) << s["arrivals"];
  EXPECT_EQ(s["arrivals"][1]["region"], "check_in_desk");
  int last_goal = -1, last_cancel = -1, goals = 0;
  const std::vector<json> ev = events();
  for (std::size_t i = 0; i < ev.size(); ++i) {
    if (ev[i]["event"] == "simple_goal") last_goal = static_cast<int>(i), ++goals;
    if (ev[i]["event"] == "cancel") last_cancel = static_cast<int>(i);
  }
  EXPECT_GE(goals, 3);
  EXPECT_GT(last_cancel, last_goal) << "the end of the run withdraws the goal";
}

// The master killed during the run and started again on its port: the run holds while it is gone
// and resumes once it answers, mnemo registered with the new master (which the robot, a rospy node,
// is not: their connections carried on without it).
TEST_F(Ros1Graph, AKilledAndRestartedMasterHoldsTheRunWhichResumes) {
  start_robot({"--window", "truck", "0.5", "1", "--window", "customer", "2", "3", "--sensor", "order"});
  Child mnemo = run(16);
  // Wait for the robot to be under way, then take the master away for two seconds.
  auto goals = [&] {
    int n = 0;
    for (const json& e : events()) n += e["event"] == "goal";
    return n;
  };
  for (int i = 0; i < 400 && goals() < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_GE(goals(), 2) << mnemo.err();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  master_.signal(SIGKILL);
  master_.wait(5);
  const auto killed = std::chrono::system_clock::now();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  start_master();
  ASSERT_EQ(mnemo.wait(90), 0) << mnemo.err();
  const std::string err = mnemo.err();
  EXPECT_NE(err.find("holding: lost the link to the ROS master at " + master_uri_), std::string::npos) << err;
  const auto held = err.find("holding: lost the link");
  EXPECT_NE(err.find("answers again", held), std::string::npos) << err;
  EXPECT_NE(err.find("resumed", held), std::string::npos) << err;
  // Goals were sent after the master came back: the run went on.
  const double killed_at = std::chrono::duration<double>(killed.time_since_epoch()).count();
  int later_goals = 0;
  for (const json& e : events()) later_goals += e["event"] == "goal" && e["t"].get<double>() > killed_at + 2;
  EXPECT_GE(later_goals, 1) << err;
}

}  // namespace
}  // namespace mnemo::test
