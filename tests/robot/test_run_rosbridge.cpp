// `mnemo run` on the restaurant (examples/restaurant/restaurant.spec) over rosbridge, against the
// stand-in robot (issue #17): both motion kinds, the memory story (an order pulse during a motion
// sends the robot to the kitchen with the stays, and is forgotten without), a dropped link, a
// silent sensor, malformed and wrongly typed messages, a broken assumption, SIGTERM, and ROBOT.json
// errors before anything moves. The clock runs faster than real time (--time-scale), the stand-in's
// physics at the same scale; every wait has a deadline.
#include <gtest/gtest.h>

#include <signal.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/child.hpp"
#include "support/temp_folder.hpp"
#include "restaurant_frame.hpp"
#include "stand_in.hpp"

namespace mnemo::test {
namespace {

using test_support::Child;

using nlohmann::json;
namespace fs = std::filesystem;

const std::string kSpec = std::string(MNEMO_SOURCE_DIR) + "/examples/restaurant/restaurant.spec";
constexpr double kScale = 5;

// The order-pulse story, told by where the robot is: a customer a second after the robot first
// reaches the check-in desk, an order half a second after it first enters room2 (while it moves on).
struct Story {
  double desk = -1, room2 = -1;
  double order_length = 1.0;  // robot seconds: 0.2 wall seconds at kScale, long enough for a loaded machine
  void operator()(StandInWorld& w) {
    if (desk < 0 && in_desk(w)) desk = w.time;
    if (room2 < 0 && in_room2(w)) room2 = w.time;
    w.set("/truck", {{"data", false}});
    w.set("/customer", {{"data", desk >= 0 && w.time >= desk + 1 && w.time < desk + 2}});
    w.set("/order", {{"data", room2 >= 0 && in_room2(w) && w.time >= room2 + 0.5 && w.time < room2 + 0.5 + order_length}});
  }
};

struct Trace {
  std::vector<json> rows;
  // The length of the path through the rows' poses (map units).
  double path() const {
    double d = 0;
    for (std::size_t k = 1; k < rows.size(); ++k)
      d += std::hypot(rows[k]["x"].get<double>() - rows[k - 1]["x"].get<double>(),
                      rows[k]["y"].get<double>() - rows[k - 1]["y"].get<double>());
    return d;
  }
  double first(const std::string& prop, double from = 0) const {
    for (const auto& r : rows)
      if (r["t"].get<double>() >= from && r["props"][prop].get<bool>()) return r["t"];
    return -1;
  }
  double arrival(const std::string& place, double from) const {
    for (const auto& r : rows)
      if (r["t"].get<double>() >= from)
        for (const auto& p : r["in"])
          if (p == place) return r["t"];
    return -1;
  }
};

class RunOverRosbridge : public ::testing::Test {
 protected:
  void TearDown() override {
    if (HasFailure()) temp.keep();
  }

  void start_robot(double start_x = 525, double start_y = 340) {
    StandInOptions o;
    o.time_scale = kScale;
    o.x = start_x * 0.01;
    o.y = 4 - start_y * 0.01;
    o.speed = 0.5;
    server = std::make_unique<StandInRobot>(o);
  }

  std::string robot_json(const std::string& motion, const std::string& extra = "") {
    const std::string path = (dir / "ROBOT.json").string();
    std::ofstream(path) << R"({"transport": "rosbridge", "url": ")" << server->url() << R"(",
  "sensors": {"truck": {"topic": "/truck"}, "customer": {"topic": "/customer"}, "order": {"topic": "/order"}},
  "actions": {"wear_tux": {"topic": "/wear_tux", "safe": false}},
  "pose": {"topic": "/amcl_pose", "type": "geometry_msgs/PoseWithCovarianceStamped"},
  "motion": )" << motion << R"(,
  "calibration": {"matrix": [[0.01, 0, 0], [0, -0.01, 4]]},
  "timeout_s": 0.5)" << extra << "}\n";
    return path;
  }

  Child run(const std::string& robot, std::vector<std::string> extra) {
    std::vector<std::string> args = {MNEMO_BINARY, "run", kSpec, "--robot", robot, "--out", (dir / "out").string(),
                                     "--time-scale", std::to_string(kScale)};
    args.insert(args.end(), extra.begin(), extra.end());
    return Child::start(args, dir.string());
  }

  json summary() const {
    std::ifstream in(dir / "out" / "summary.json");
    return json::parse(in);
  }

  Trace trace() const {
    Trace t;
    std::ifstream in(dir / "out" / "trace.jsonl");
    for (std::string line; std::getline(in, line);) t.rows.push_back(json::parse(line));
    return t;
  }

  test_support::TempDir temp{"mnemo-run"};
  const fs::path& dir = temp.dir();
  std::unique_ptr<StandInRobot> server;
};

const std::string kGoal = R"({"goal_topic": "/goal_pose", "tolerance": 0.05})";
const std::string kCmdVel = R"({"cmd_vel": "/cmd_vel", "max_linear": 0.5, "max_angular": 3.0})";

void expect_order_remembered(const Trace& t) {
  const double order = t.first("order");
  ASSERT_GT(order, 0) << "the order pulse never reached the run";
  const double memory = t.first("m_order_kitchen");
  EXPECT_GE(memory, order);
  EXPECT_LE(memory, order + 0.5) << "the order is remembered while it is sensed";
  EXPECT_GT(t.arrival("kitchen", order), order) << "and the robot goes to the kitchen";
}

TEST_F(RunOverRosbridge, GoalMotionKeepsTheOrderWithTheStays) {
  start_robot();
  server->script(Story{});
  Child c = run(robot_json(kGoal), {"--duration", "30"});
  ASSERT_EQ(c.wait(60), 0) << c.err();
  expect_order_remembered(trace());
  EXPECT_FALSE(server->published("/goal_pose").empty());
  EXPECT_GE(server->cancels(), 1) << "the run's end withdraws the goal";
  ASSERT_FALSE(server->published("/wear_tux").empty());
  EXPECT_EQ(server->published("/wear_tux").back().message, (json{{"data", false}})) << "the safe value at the end";
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "map.svg"));
  // The distance travelled is the path through the poses the run saw (it was 0 off the simulator),
  // and it is what the robot's own odometer says, in map units (1 m = 100), give or take the
  // corners between two poses and what the robot moved after the run's last tick.
  const double distance = summary()["distance"].get<double>();
  const double path = trace().path();
  EXPECT_GE(distance, path - 1e-6);
  EXPECT_LE(distance, path + 1.0);
  const double odometer = server->world().travelled / 0.01;
  EXPECT_GT(odometer, 300) << "the robot went from the entrance to the desk, room2 and the kitchen";
  EXPECT_NEAR(distance, odometer, 0.05 * odometer) << "odometer " << odometer;
  RecordProperty("distance", std::to_string(distance));
  RecordProperty("odometer", std::to_string(odometer));
}

TEST_F(RunOverRosbridge, CmdVelMotionKeepsTheOrderWithTheStays) {
  start_robot();
  server->script(Story{});
  Child c = run(robot_json(kCmdVel), {"--duration", "45"});
  ASSERT_EQ(c.wait(60), 0) << c.err();
  expect_order_remembered(trace());
  EXPECT_GE(server->zero_twists(), 1);
  EXPECT_FALSE(server->published("/cmd_vel").empty());
}

TEST_F(RunOverRosbridge, WithoutTheStaysTheOrderIsForgotten) {
  start_robot();
  server->script(Story{});
  Child c = run(robot_json(kGoal), {"--duration", "30", "--no-stay-there"});
  ASSERT_EQ(c.wait(60), 0) << c.err();
  Trace t = trace();
  ASSERT_GT(t.first("order"), 0) << "the order pulse reached the run";
  EXPECT_LT(t.first("m_order_kitchen"), 0) << "without the stays the memory never rises";
}

TEST_F(RunOverRosbridge, ADroppedLinkStopsTheRobotAndTheRunResumesWithItsMemory) {
  start_robot();
  Story story;
  bool dropped = false;
  StandInRobot* s = nullptr;
  server->script([&](StandInWorld& w) { story(w); });
  s = server.get();
  Child c = run(robot_json(kGoal), {"--duration", "45"});
  // Once the customer has been seen (its memory set), drop the link for a while.
  ASSERT_TRUE(eventually([&] { return story.desk >= 0 && s->world().time > story.desk + 2.5; }, 30));
  const int cancels_before = s->cancels();
  s->drop_connections(1.0);
  dropped = true;
  ASSERT_EQ(c.wait(60), 0) << c.err();
  EXPECT_TRUE(dropped);
  EXPECT_GE(s->connections(), 2);
  EXPECT_NE(c.err().find("holding: lost the link"), std::string::npos) << c.err();
  EXPECT_NE(c.err().find("resumed"), std::string::npos) << c.err();
  EXPECT_GT(s->cancels(), cancels_before) << "the goal is withdrawn once the link is back";
  Trace t = trace();
  // The customer's memory was set before the drop and is still set on the first tick after it.
  const double customer_memory = t.first("m_customer_order");
  ASSERT_GT(customer_memory, 0);
  for (std::size_t i = 1; i < t.rows.size(); ++i) {
    const double gap = t.rows[i]["t"].get<double>() - t.rows[i - 1]["t"].get<double>();
    if (gap > 0.2 && t.rows[i - 1]["props"]["m_customer_order"].get<bool>()) {
      EXPECT_TRUE(t.rows[i]["props"]["m_customer_order"].get<bool>() ||
                  t.rows[i]["props"]["m_order_kitchen"].get<bool>())
          << "memory lost across the gap at t=" << t.rows[i]["t"];
    }
  }
  expect_order_remembered(t);
}

TEST_F(RunOverRosbridge, ASilentSensorAndBadMessagesHoldOrAreIgnored) {
  start_robot();
  server->script(Story{});
  StandInRobot* s = server.get();
  Child c = run(robot_json(kCmdVel), {"--duration", "20"});
  ASSERT_TRUE(eventually([&] { return s->published("/cmd_vel").size() > 5; }, 30));
  // The stand-in goes quiet on the sensors and the pose, and what it sends last is wrong: the run
  // reads the latest message of a topic, so the wrong one is not overwritten before it is read.
  for (const char* topic : {"/customer", "/order", "/amcl_pose"}) s->silence(topic, true);
  s->send_raw("{this is not json");
  s->send_raw(R"({"op": "publish", "topic": "/order", "msg": {"data": "yes"}})");
  s->send_raw(R"({"op": "publish", "topic": "/amcl_pose", "msg": {"pose": 3}})");
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  for (const char* topic : {"/customer", "/order", "/amcl_pose"}) s->silence(topic, false);
  ASSERT_EQ(c.wait(60), 0) << c.err();
  const std::string err = c.err();
  EXPECT_NE(err.find("holding: no pose on /amcl_pose"), std::string::npos) << err;
  EXPECT_NE(err.find("not a JSON object"), std::string::npos) << err;
  EXPECT_NE(err.find("ignored a message on /order (sensor 'order'): field 'data' is string"), std::string::npos) << err;
  EXPECT_NE(err.find("ignored a pose on /amcl_pose"), std::string::npos) << err;
  EXPECT_NE(err.find("resumed"), std::string::npos) << err;
}

TEST_F(RunOverRosbridge, ABrokenAssumptionStopsTheRunNamingTheSentence) {
  start_robot();
  // The truck sends the robot through the kitchen to the loading dock; an order in the kitchen breaks
  // "If you were in kitchen then do not order."
  server->script([desk = false](StandInWorld& w) mutable {
    desk = desk || in_desk(w);
    w.set("/truck", {{"data", !desk}});
    w.set("/customer", {{"data", false}});
    w.set("/order", {{"data", in_kitchen(w)}});
  });
  Child c = run(robot_json(kGoal), {"--duration", "30"});
  ASSERT_EQ(c.wait(60), 1) << c.err();
  const std::string err = c.err();
  EXPECT_NE(err.find("restaurant.spec:"), std::string::npos) << err;
  EXPECT_NE(err.find("If you were in kitchen then do not order"), std::string::npos) << err;
  EXPECT_NE(err.find("order"), std::string::npos) << err;
  EXPECT_GE(server->cancels(), 1);
}

TEST_F(RunOverRosbridge, SigtermStopsTheRobot) {
  start_robot();
  server->script(Story{});
  StandInRobot* s = server.get();
  Child c = run(robot_json(kCmdVel), {});
  ASSERT_TRUE(eventually([&] { return s->published("/cmd_vel").size() > 10; }, 30)) << Child::slurp(c.err_file);
  const int zeros = s->zero_twists();
  kill(c.pid, SIGTERM);
  ASSERT_EQ(c.wait(30), 0) << c.err();
  EXPECT_GT(s->zero_twists(), zeros) << "a zero Twist after the signal";
  EXPECT_EQ(s->published("/wear_tux").back().message, (json{{"data", false}}));
  Trace t = trace();  // readable to its last line
  EXPECT_GT(t.rows.size(), 10u);
}

TEST_F(RunOverRosbridge, RobotFileErrorsAreLocatedBeforeAnythingMoves) {
  start_robot();
  std::string path = robot_json(kGoal);
  std::string text = Child::slurp(path);
  text.replace(text.find("\"customer\": {"), 10, "\"costumer\"");
  std::ofstream(path) << text;
  Child c = run(path, {"--duration", "5"});
  ASSERT_EQ(c.wait(60), 2) << c.err();
  EXPECT_NE(c.err().find("ROBOT.json:2:45: error: unknown sensor 'costumer'"), std::string::npos) << c.err();
  EXPECT_NE(c.err().find("did you mean 'customer'?"), std::string::npos);
  EXPECT_EQ(server->connections(), 0) << "nothing was sent to the robot";
}

}  // namespace
}  // namespace mnemo::test

namespace mnemo::test {
namespace {

// The sim transport is the simulator on the wall clock: tick for tick the run `mnemo simulate`
// makes of the same scenario (the story of examples/restaurant), so the two traces are equal.
TEST(RunOverSim, TheSameRunAsSimulate) {
  const test_support::TempDir temp("mnemo-run-sim");
  const fs::path& dir = temp.dir();
  const std::string examples = std::string(MNEMO_SOURCE_DIR) + "/examples/";
  Child sim = Child::start({MNEMO_BINARY, "simulate", kSpec, "--scenario", examples + "restaurant/story.json", "--out",
                            (dir / "simulate").string()},
                           dir.string());
  ASSERT_EQ(sim.wait(120), 0) << sim.err();
  Child run = Child::start({MNEMO_BINARY, "run", kSpec, "--robot", examples + "robots/restaurant_sim.json", "--out",
                            (dir / "run").string(), "--time-scale", "100"},
                           dir.string());
  ASSERT_EQ(run.wait(120), 0) << run.err();
  const std::string a = Child::slurp((dir / "simulate" / "trace.jsonl").string());
  const std::string b = Child::slurp((dir / "run" / "trace.jsonl").string());
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "the traces differ";
  // And so are the distances travelled, read off the same poses (the sim robot's odometer once
  // gave simulate's, and run had none).
  auto distance = [&](const char* out) {
    std::ifstream in(dir / out / "summary.json");
    return json::parse(in)["distance"].get<double>();
  };
  EXPECT_GT(distance("simulate"), 1000);
  EXPECT_DOUBLE_EQ(distance("simulate"), distance("run"));
}

}  // namespace
}  // namespace mnemo::test
