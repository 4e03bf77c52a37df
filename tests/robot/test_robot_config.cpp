// ROBOT.json (issue #17): errors located at file:line:column with the closest name, before anything
// moves; the calibration fitted by least squares recovers the transform it was sampled from.
#include <gtest/gtest.h>

#include <random>

#include "robot/robot_config.hpp"

namespace mnemo::robot {
namespace {

ExecutionModel restaurant_model() {
  ExecutionModel m;
  m.sensors = {"truck", "customer", "order"};
  m.actions = {"wear_tux"};
  return m;
}

const char* kGood = R"({
  "transport": "rosbridge",
  "url": "ws://127.0.0.1:9090",
  "sensors": {"truck": {"topic": "/truck"}, "customer": {"topic": "/customer"},
              "order": {"topic": "/range", "type": "sensor_msgs/Range", "field": "range", "op": "<", "value": 0.5}},
  "actions": {"wear_tux": {"topic": "/wear_tux", "safe": true}},
  "motion": {"cmd_vel": "/cmd_vel", "max_linear": 0.3},
  "calibration": {"matrix": [[0.01, 0, 0], [0, -0.01, 4]]}
})";

// The error's place and message, as the user sees it.
std::string error_of(const std::string& text, const ExecutionModel& model = restaurant_model()) {
  try {
    RobotConfig c = parse_robot_config(text, "ROBOT.json");
    check_robot_config(c, model);
  } catch (const InputError& e) {
    const auto& d = e.diagnostic();
    std::string notes;
    for (const auto& n : d.notes) notes += " | " + n;
    return std::to_string(d.where.line) + ":" + std::to_string(d.where.column) + ": " + d.message + notes;
  }
  return "no error";
}

TEST(RobotConfig, ReadsEveryPart) {
  RobotConfig c = parse_robot_config(kGood, "ROBOT.json");
  check_robot_config(c, restaurant_model());
  EXPECT_EQ(c.transport, Transport::Rosbridge);
  ASSERT_NE(c.sensor("order"), nullptr);
  EXPECT_EQ(c.sensor("order")->field, "range");
  EXPECT_EQ(c.sensor("order")->op, "<");
  EXPECT_EQ(c.sensor("truck")->type, "std_msgs/Bool");
  EXPECT_TRUE(c.action("wear_tux")->safe);
  EXPECT_EQ(c.motion.kind, Motion::Kind::CmdVel);
  EXPECT_DOUBLE_EQ(c.motion.max_linear, 0.3);
  Pose p = c.calibration.apply({100, 100});
  EXPECT_DOUBLE_EQ(p.x, 1);
  EXPECT_DOUBLE_EQ(p.y, 3);
}

// The ros1 transport (issue #30): the rosbridge keys of the mapping, its own keys for the master and
// move_base, checked and located as the other transports' are.
TEST(RobotConfig, Ros1ReadsItsKeysAndDefaultsToMoveBase) {
  RobotConfig c = parse_robot_config(R"({"transport": "ros1", "master_uri": "http://127.0.0.1:11411",
    "sensors": {"truck": {"topic": "/truck"}, "customer": {"topic": "/customer"},
                "order": {"topic": "/range", "type": "sensor_msgs/Range", "field": "range", "op": "<", "value": 0.5}},
    "actions": {"wear_tux": {"service": "/wear_tux", "safe": true}}})", "ROBOT.json");
  check_robot_config(c, restaurant_model());
  EXPECT_EQ(c.transport, Transport::Ros1);
  EXPECT_EQ(c.master_uri, "http://127.0.0.1:11411");
  EXPECT_EQ(c.motion.kind, Motion::Kind::Action);
  EXPECT_EQ(c.motion.topic, "/move_base");
  EXPECT_EQ(c.action("wear_tux")->service, "/wear_tux");
  RobotConfig g = parse_robot_config(R"({"transport": "ros1", "motion": {"goal_topic": "/move_base_simple/goal", "cancel_topic": ""}})", "R.json");
  EXPECT_EQ(g.motion.kind, Motion::Kind::Goal);
  EXPECT_EQ(g.motion.cancel_topic, "");
}

TEST(RobotConfig, Ros1MistakesAreLocated) {
  auto err = [](const std::string& text) { return error_of(text); };
  EXPECT_EQ(err(R"({"transport": "ros1", "master_url": "http://x:1"})").substr(0, 5), "1:23:");
  EXPECT_NE(err(R"({"transport": "ros1", "master_url": "http://x:1"})").find("master_uri"), std::string::npos);
  EXPECT_NE(err(R"({"transport": "ros1", "master_uri": "ws://127.0.0.1:9090"})").find("is not a ROS master's address"), std::string::npos);
  EXPECT_NE(err(R"({"transport": "ros1", "url": "ws://127.0.0.1:9090"})").find("\"url\" is not used by the ros1 transport"), std::string::npos);
  EXPECT_NE(err(R"({"transport": "rosbridge", "master_uri": "http://a:1", "motion": {"cmd_vel": "/c"}})").find("not used by the rosbridge"),
            std::string::npos);
  EXPECT_NE(err(R"({"transport": "ros1", "actions": {"wear_tux": {"topic": "/t", "type": "std_msgs/Int32"}}})").find("std_msgs/Bool"),
            std::string::npos);
  EXPECT_NE(err(R"({"transport": "ros1", "motion": {"action": "/move_base", "cancel_topic": "/c"}})").find("does not go with \"action\""),
            std::string::npos);
  EXPECT_NE(err(R"({"transport": "rosbridge", "motion": {"action": "/move_base"}})").find("action"), std::string::npos);
  EXPECT_NE(err(R"({"transport": "ros1", "node_name": "my node"})").find("is not a ROS node name"), std::string::npos);
  // Every sensor and action of the task mapped, as over rosbridge.
  EXPECT_NE(err(R"({"transport": "ros1"})").find("the task's sensor 'truck' has no topic here"), std::string::npos);
}

TEST(RobotConfig, UnknownKeyIsLocatedWithTheClosestName) {
  std::string text = kGood;
  text.replace(text.find("\"frame_id\"") == std::string::npos ? text.find("\"url\"") : 0, 5, "\"urll\"");
  EXPECT_EQ(error_of(text).substr(0, 28), "3:3: unknown key 'urll' | di");
  EXPECT_NE(error_of(text).find("did you mean 'url'?"), std::string::npos);
}

TEST(RobotConfig, WrongTypesAreLocatedAtTheValue) {
  EXPECT_EQ(error_of(R"({"transport": "rosbridge", "motion": {"cmd_vel": 3}})"), "1:50: expected a non-empty string");
  EXPECT_EQ(error_of("{\"transport\": \"sim\",\n \"scenario\": \"s.json\", \"rate\": \"fast\"}"), "2:32: expected a number");
  EXPECT_NE(error_of(R"({"transport": "rosbrige"})").find("did you mean 'rosbridge'?"), std::string::npos);
  EXPECT_NE(error_of("{\"transport\": \"sim\", \"scenario\": 1,}").find("1:36:"), std::string::npos);  // malformed JSON
}

TEST(RobotConfig, UnknownPropositionNamesTheClosest) {
  std::string text = kGood;
  text.replace(text.find("\"customer\""), 10, "\"costumer\"");
  const std::string e = error_of(text);
  EXPECT_EQ(e.substr(0, 31), "4:45: unknown sensor 'costumer'");
  EXPECT_NE(e.find("did you mean 'customer'?"), std::string::npos);
  std::string action_as_sensor = kGood;
  action_as_sensor.replace(action_as_sensor.find("\"wear_tux\": {\"topic\""), 10, "\"truck\"   ");
  EXPECT_NE(error_of(action_as_sensor).find("unknown action 'truck'"), std::string::npos);
  EXPECT_NE(error_of(action_as_sensor).find("'truck' is a sensor of the task"), std::string::npos);
}

TEST(RobotConfig, EverySensorAndActionOfTheTaskIsMapped) {
  std::string text = kGood;
  text.replace(text.find("\"truck\": {\"topic\": \"/truck\"}, "), 30, "");
  EXPECT_NE(error_of(text).find("the task's sensor 'truck' has no topic here"), std::string::npos);
}

TEST(RobotConfig, KeysOfAnotherTransportAreRefused) {
  EXPECT_NE(error_of(R"({"transport": "sim", "scenario": "s.json", "url": "ws://x:1"})")
                .find("\"url\" is not used by the sim transport"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"transport": "jsonl"})").find("needs an \"address\" or a \"command\""), std::string::npos);
  EXPECT_NE(error_of(R"({"transport": "rosbridge", "motion": {"goal_topic": "/g", "max_linear": 1}})")
                .find("\"max_linear\" does not go with \"goal_topic\""),
            std::string::npos);
}

TEST(RobotConfig, AJsonlRobotsActionsSayOnlyTheirSafeValue) {
  RobotConfig c = parse_robot_config(R"({"transport": "jsonl", "command": ["robot"], "actions": {"wear_tux": {"safe": true}}})",
                                     "ROBOT.json");
  check_robot_config(c, restaurant_model());
  ASSERT_NE(c.action("wear_tux"), nullptr);
  EXPECT_TRUE(c.action("wear_tux")->safe);
  EXPECT_NE(error_of(R"({"transport": "jsonl", "command": ["robot"], "actions": {"wear_tux": {"topic": "/t"}}})")
                .find("unknown key 'topic'"),
            std::string::npos);
}

TEST(RobotConfig, CalibrationPointsOnOneLineAreRefused) {
  const std::string text = R"({"transport": "jsonl", "address": "127.0.0.1:7000", "calibration": {"points": [
    {"map": [0, 0], "robot": [0, 0]}, {"map": [1, 1], "robot": [2, 2]}, {"map": [2, 2], "robot": [4, 4]}]}})";
  EXPECT_NE(error_of(text).find("the map points are all on one line"), std::string::npos);
  EXPECT_NE(error_of(R"({"transport": "jsonl", "address": "h:1", "calibration": {"matrix": [[1, 2, 0], [2, 4, 0]]}})")
                .find("singular"),
            std::string::npos);
}

// Random affine maps sampled at random points, with and without noise: the fit recovers the map
// (exactly without noise, within the noise's reach with it), and inverse() undoes apply().
TEST(Calibration, FitRecoversRandomAffineMaps) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> coef(-2, 2), pt(0, 800), noise(-1e-3, 1e-3);
  for (int trial = 0; trial < 200; ++trial) {
    Affine2 t{coef(rng), coef(rng), coef(rng) * 100, coef(rng), coef(rng), coef(rng) * 100};
    if (std::abs(t.determinant()) < 0.05) continue;
    const bool noisy = trial % 2 == 1;
    std::vector<std::pair<Pose, Pose>> pairs;
    const int n = 3 + trial % 5;
    for (int i = 0; i < n; ++i) {
      Pose m{pt(rng), pt(rng)};
      Pose r = t.apply(m);
      if (noisy) r.x += noise(rng), r.y += noise(rng);
      pairs.emplace_back(m, r);
    }
    auto fit = fit_affine(pairs);
    ASSERT_TRUE(fit) << trial;
    for (int i = 0; i < 5; ++i) {
      Pose m{pt(rng), pt(rng)};
      Pose a = t.apply(m), b = fit->apply(m);
      // Three noisy points can be nearly collinear: noise of 1e-3 then moves far points further.
      const double tol = noisy ? 1.0 : 1e-6;
      EXPECT_NEAR(a.x, b.x, tol) << trial;
      EXPECT_NEAR(a.y, b.y, tol) << trial;
      Pose back = t.inverse()->apply(a);
      EXPECT_NEAR(back.x, m.x, 1e-6);
      EXPECT_NEAR(back.y, m.y, 1e-6);
    }
  }
}

}  // namespace
}  // namespace mnemo::robot
