// A live run of the studio on a robot: POST /api/runs with "robot" naming a ROBOT.json of the task
// folder that points at the stand-in rosbridge robot (tests/robot/stand_in.hpp: a real rosbridge
// v2 server on 127.0.0.1, a port the OS chooses). The restaurant, on the wall clock; everything is
// read from the WebSocket (and the stand-in's own record of what it was sent): the robot moves
// region to region as the controller says, the sensors are the stand-in's topics (a scripted order
// sets the order's memory), the page cannot play them, a pause stops the robot, DELETE leaves
// every action at its safe value, a dropped link holds the run and it goes on, a restart starts
// again from where the robot is (or ends the run, saying why), a broken assumption and the studio
// stopping end the run with the robot shut down, a symbolic controller drives the robot too, bad
// ROBOT.json files are located 400s, a robot that never answers ends the run saying so. Every
// wait has a deadline.
#include <atomic>
#include <cmath>

#include "restaurant_frame.hpp"
#include "stand_in.hpp"
#include "studio_client.hpp"

namespace mnemo::testing {
namespace {

using test::StandInOptions;
using test::StandInRobot;
using test::StandInWorld;
using test::in_desk;
using test::in_kitchen;
using test::in_room2;

bool in(const json& step, const std::string& place) {
  return std::find(step["in"].begin(), step["in"].end(), place) != step["in"].end();
}

bool has_event(const json& m, const std::string& kind, const std::string& name, bool value) {
  for (const json& e : m.value("events", json::array()))
    if (e["kind"] == kind && e["name"] == name && e["value"] == value) return true;
  return false;
}

// The stand-in's sensors: no truck; a customer for half a second of robot time, a quarter of a
// second after the robot first reaches the check-in desk (it then visits the dining rooms until an
// order); once `order_armed`, an order for half a second on the next entry into room2, never in the
// kitchen (the task assumes none is sensed there).
struct Story {
  std::shared_ptr<std::atomic<bool>> order_armed = std::make_shared<std::atomic<bool>>(false);
  double desk = -1, room2 = -1;
  void operator()(StandInWorld& w) {
    if (desk < 0 && in_desk(w)) desk = w.time;
    if (room2 < 0 && order_armed->load() && in_room2(w)) room2 = w.time;
    w.set("/truck", {{"data", false}});
    w.set("/customer", {{"data", desk >= 0 && w.time >= desk + 0.25 && w.time < desk + 0.75}});
    w.set("/order", {{"data", room2 >= 0 && w.time >= room2 + 0.1 && w.time < room2 + 0.6 && !in_kitchen(w)}});
  }
};

class StudioRobot : public StudioFixture {
 protected:
  void start_robot(std::function<void(StandInWorld&)> script = {}) {
    StandInOptions o;
    o.x = 525 * 0.01;  // the entrance
    o.y = 4 - 340 * 0.01;
    o.speed = 1.0;  // metres a second: a region in a second or two, so the test takes seconds
    stand_in = std::make_unique<StandInRobot>(o);
    if (script)
      stand_in->script(script);
    else
      stand_in->script(story);
  }
  // Writes tasks/robots/<name> and returns its path in the task folder.
  std::string robot_file(const std::string& name, const std::string& text) {
    spit(folder_.tasks() / "robots" / name, text);
    return "robots/" + name;
  }
  std::string stand_in_file() {
    return robot_file("stand_in.json", R"({"transport": "rosbridge", "url": ")" + stand_in->url() + R"(",
  "sensors": {"truck": {"topic": "/truck"}, "customer": {"topic": "/customer"}, "order": {"topic": "/order"}},
  "actions": {"wear_tux": {"topic": "/wear_tux", "safe": true}},
  "pose": {"topic": "/amcl_pose"},
  "motion": {"goal_topic": "/goal_pose", "tolerance": 0.05},
  "calibration": {"matrix": [[0.01, 0, 0], [0, -0.01, 4]]},
  "timeout_s": 0.5}
)");
  }
  // Confirmed, as the page does once the user said yes (unless `extra` says otherwise).
  Reply start_run(const std::string& robot, json extra = json::object()) {
    json body{{"path", "restaurant/restaurant.spec"}, {"text", spec_text()}, {"robot", robot}, {"confirm_robot", robot}};
    body.update(extra);
    return call("POST", "/api/runs", body);
  }

  Story story;
  std::unique_ptr<StandInRobot> stand_in;
};

TEST_F(StudioRobot, ARobotMovesOnlyOnARequestThatConfirmsIt) {
  start_robot();
  const std::string file = stand_in_file();
  for (const json& confirm : {json(nullptr), json("robots/other.json"), json(true)}) {
    Reply r = start_run(file, {{"confirm_robot", confirm}});
    ASSERT_EQ(r.status, 428) << r.body;
    json asked = r.j()["error"]["confirm"];
    EXPECT_EQ(asked["file"], file);
    EXPECT_EQ(asked["name"], "stand_in");
    EXPECT_EQ(asked["transport"], "rosbridge");
    EXPECT_EQ(asked["address"], stand_in->url());
    EXPECT_NE(r.j()["error"]["message"].get<std::string>().find("confirm_robot"), std::string::npos);
  }
  EXPECT_EQ(call("GET", "/api/runs/r1").status, 404);  // no run, nothing sent to the robot
  Reply ok = start_run(file);
  ASSERT_EQ(ok.status, 200) << ok.body;
  EXPECT_EQ(call("DELETE", "/api/runs/" + ok.j()["run"].get<std::string>()).status, 200);
}

TEST_F(StudioRobot, TheRobotRunsTheTaskPausesAndEndsSafe) {
  start_robot();
  Reply r = start_run(stand_in_file());
  ASSERT_EQ(r.status, 200) << r.body;
  json run = r.j();
  EXPECT_EQ(run["robot"], "robots/stand_in.json");
  const std::string id = run["run"];
  LiveClient live(port(), id);
  json status = live.next();
  EXPECT_EQ(status["type"], "status");
  EXPECT_EQ(status["robot"], "robots/stand_in.json");

  // The robot reaches the check-in desk; the stand-in's customer (scripted there) sends it round
  // the dining rooms.
  auto desk = live.read_until([](const json& m) { return m["type"] == "step" && in(m, "check_in_desk"); }, 20);
  ASSERT_TRUE(desk) << "the robot never reached check_in_desk";
  auto customer = live.read_until([](const json& m) { return m["type"] == "step" && m["props"]["customer"] == true; }, 10);
  ASSERT_TRUE(customer) << "the stand-in's customer never reached the run";

  // Pause while the robot is on its way: it stops (the Nav2 goal cancelled) and stays put; resume
  // and it goes on.
  auto moving = live.read_until([](const json& m) { return m["type"] == "step" && !m["target"].is_null() && m["target"] != m["region"]; }, 20);
  ASSERT_TRUE(moving) << "the robot never moved on";
  const int cancels = stand_in->cancels();
  live.send({{"type", "pause"}});
  ASSERT_TRUE(live.read_until([](const json& m) { return m["type"] == "status" && m["paused"] == true; }, 10));
  EXPECT_TRUE(test::eventually([&] { return stand_in->cancels() > cancels; }, 5)) << "pause did not cancel the goal";
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const StandInWorld a = stand_in->world();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const StandInWorld b = stand_in->world();
  EXPECT_NEAR(a.x, b.x, 1e-9) << "a paused robot stands still";
  EXPECT_NEAR(a.y, b.y, 1e-9);
  live.send({{"type", "resume"}});
  ASSERT_TRUE(live.read_until([](const json& m) { return m["type"] == "status" && m["paused"] == false; }, 10));
  EXPECT_TRUE(test::eventually([&] { const StandInWorld c = stand_in->world(); return c.x != b.x || c.y != b.y; }, 10))
      << "the robot did not go on after resume";

  // The page cannot play a robot's sensors, nor change its speed, nor step it.
  for (const json& bad : {json{{"type", "pulse"}, {"sensor", "order"}}, json{{"type", "set"}, {"sensor", "order"}, {"value", true}},
                          json{{"type", "speed"}, {"value", 10}}, json{{"type", "step"}}}) {
    live.send(bad);
    auto e = live.read_until([](const json& m) { return m["type"] == "error"; }, 10);
    ASSERT_TRUE(e) << bad;
    const std::string message = (*e)["message"];
    EXPECT_TRUE(message.find("the robot's") != std::string::npos || message.find("real time") != std::string::npos) << message;
  }

  // The stand-in's order (in room2) is remembered and takes the robot to the kitchen.
  story.order_armed->store(true);
  auto sensed = live.read_until([](const json& m) { return m["type"] == "step" && m["props"]["order"] == true; }, 20);
  ASSERT_TRUE(sensed) << "the stand-in's order never reached the run";
  std::optional<json> set = has_event(*sensed, "memory", "m_order_kitchen", true) ? sensed : std::nullopt;
  if (!set) set = live.read_until([](const json& m) { return m["type"] == "step" && has_event(m, "memory", "m_order_kitchen", true); }, 10);
  ASSERT_TRUE(set) << "the order was not remembered";
  auto kitchen = live.read_until([](const json& m) { return m["type"] == "step" && in(m, "kitchen"); }, 20);
  ASSERT_TRUE(kitchen) << "the remembered order never took the robot to the kitchen";
  EXPECT_GT((*kitchen)["t"].get<double>(), (*set)["t"].get<double>());

  // Region to region as the controller says: each new region in the trace is the one it headed for.
  Reply trace = call("GET", "/api/runs/" + id + "/trace.jsonl");
  ASSERT_EQ(trace.status, 200);
  std::istringstream lines(trace.body);
  json previous;
  int moves = 0;
  for (std::string line; std::getline(lines, line);) {
    json row = json::parse(line);
    if (!previous.is_null() && row["region"] != previous["region"] && !row["region"].is_null() && !previous["region"].is_null()) {
      EXPECT_EQ(row["region"], previous["target"]) << "at t=" << row["t"];
      ++moves;
    }
    previous = row;
  }
  EXPECT_GE(moves, 3);

  // The summary's distance is the path through the poses the run saw (once: the trace, fetched
  // first, holds a little less of the run than the summary does).
  double path = 0;
  std::istringstream again(trace.body);
  json before;
  for (std::string line; std::getline(again, line);) {
    json row = json::parse(line);
    if (!before.is_null())
      path += std::hypot(row["x"].get<double>() - before["x"].get<double>(), row["y"].get<double>() - before["y"].get<double>());
    before = row;
  }
  Reply summary = call("GET", "/api/runs/" + id + "/summary.json");
  ASSERT_EQ(summary.status, 200);
  const double distance = summary.j()["distance"].get<double>();
  EXPECT_GE(distance, path - 1e-6);
  EXPECT_LT(distance, path * 1.1 + 5) << "the distance is counted more than once";

  // DELETE: the run ends with the robot stopped and wear_tux at its safe value (true in this file).
  const auto tux = stand_in->published("/wear_tux");
  ASSERT_FALSE(tux.empty());
  EXPECT_EQ(tux.front().message, (json{{"data", false}})) << "the controller's own value first";
  const int cancels_before_delete = stand_in->cancels();
  EXPECT_EQ(call("DELETE", "/api/runs/" + id).status, 200);
  auto end = live.read_until([](const json& m) { return m["type"] == "end"; }, 10);
  ASSERT_TRUE(end);
  EXPECT_EQ((*end)["reason"], "the run was deleted");
  EXPECT_TRUE(test::eventually([&] { return stand_in->published("/wear_tux").back().message == json{{"data", true}}; }, 5));
  EXPECT_GT(stand_in->cancels(), cancels_before_delete);
}

TEST_F(StudioRobot, ADroppedLinkHoldsTheRunThenItGoesOnOnTheSymbolicController) {
  start_robot();
  Reply r = start_run(stand_in_file(), {{"symbolic", true}});
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(wait_run(r.j()["run"])["controller"], "symbolic");
  LiveClient live(port(), r.j()["run"]);
  ASSERT_TRUE(live.read_until([](const json& m) { return m["type"] == "step" && in(m, "check_in_desk"); }, 20));
  stand_in->drop_connections(1.0);
  auto hold = live.read_until([](const json& m) { return m["type"] == "events" && has_event(m, "hold", "", true); }, 10);
  ASSERT_TRUE(hold) << "no hold event";
  EXPECT_NE((*hold)["events"][0]["text"].get<std::string>().find("lost the link"), std::string::npos) << *hold;
  auto holding = live.read_until([](const json& m) { return m["type"] == "status" && m.contains("holding"); }, 10);
  ASSERT_TRUE(holding);
  auto back = live.read_until([](const json& m) { return m["type"] == "status" && !m.contains("holding") && !m.contains("waiting"); }, 15);
  ASSERT_TRUE(back) << "the run never came out of its hold";
  const double t = (*hold)["t"];
  auto later = live.read_until([&](const json& m) { return m["type"] == "step" && m["t"].get<double>() > t + 0.5; }, 10);
  EXPECT_TRUE(later) << "the run did not go on after the link came back";
  EXPECT_GE(stand_in->connections(), 2);
  // Restart starts again from where the robot is, over a new link: here (past the check-in desk)
  // the task, which starts in the entrance, has no state for it, and the run ends saying so.
  const int links = stand_in->connections();
  live.send({{"type", "restart"}});
  auto error = live.read_until([](const json& m) { return m["type"] == "error"; }, 15);
  ASSERT_TRUE(error) << "no answer to the restart";
  EXPECT_NE((*error)["rendered"].get<std::string>().find("the robot starts in region"), std::string::npos) << *error;
  auto end = live.read_until([](const json& m) { return m["type"] == "end"; }, 10);
  ASSERT_TRUE(end);
  EXPECT_NE((*end)["reason"].get<std::string>().find("no state of the controller matches the robot's start"), std::string::npos);
  EXPECT_GT(stand_in->connections(), links);
  EXPECT_EQ(stand_in->published("/wear_tux").back().message, (json{{"data", true}})) << "shut down: the safe value";
}

TEST_F(StudioRobot, ABrokenAssumptionEndsTheRunWithTheRobotShutDown) {
  // An order that never stops: the robot goes to the kitchen, where the task assumes no order.
  start_robot([](StandInWorld& w) {
    w.set("/truck", {{"data", false}});
    w.set("/customer", {{"data", false}});
    w.set("/order", {{"data", true}});
  });
  Reply r = start_run(stand_in_file());
  ASSERT_EQ(r.status, 200) << r.body;
  LiveClient live(port(), r.j()["run"]);
  auto end = live.read_until([](const json& m) { return m["type"] == "end"; }, 20);
  ASSERT_TRUE(end) << "the run did not stop";
  EXPECT_NE((*end)["reason"].get<std::string>().find("If you were in kitchen then do not order"), std::string::npos) << *end;
  EXPECT_TRUE(test::eventually([&] { return stand_in->published("/wear_tux").back().message == json{{"data", true}}; }, 5))
      << "every action at its safe value";
}

TEST_F(StudioRobot, TheStudioStoppingShutsTheRobotDown) {
  start_robot();
  Reply r = start_run(stand_in_file());
  ASSERT_EQ(r.status, 200) << r.body;
  {
    LiveClient live(port(), r.j()["run"]);
    ASSERT_TRUE(live.read_until([](const json& m) { return m["type"] == "step" && in(m, "check_in_desk"); }, 20));
  }
  const int cancels = stand_in->cancels();
  studio_->shutdown();  // what the server's stop does first (Ctrl-C, SIGTERM of `mnemo studio`)
  EXPECT_TRUE(test::eventually([&] { return stand_in->cancels() > cancels; }, 5)) << "the robot is stopped";
  EXPECT_TRUE(test::eventually([&] { return stand_in->published("/wear_tux").back().message == json{{"data", true}}; }, 5))
      << "every action at its safe value";
}

TEST_F(StudioRobot, BadRobotFilesAreLocated400s) {
  // Malformed and unknown keys: located in the file, before anything is synthesized.
  Reply typo = start_run(robot_file("typo.json", "{\"transport\": \"rosbridge\",\n  \"sensrs\": {}}\n"));
  ASSERT_EQ(typo.status, 400) << typo.body;
  json d = typo.j()["error"]["diagnostics"][0];
  EXPECT_EQ(d["file"], "robots/typo.json");
  EXPECT_EQ(d["line"], 2);
  EXPECT_GT(d["column"].get<int>(), 0);
  Reply broken = start_run(robot_file("broken.json", "{\"transport\": \"rosbridge\",\n"));
  ASSERT_EQ(broken.status, 400) << broken.body;
  EXPECT_EQ(broken.j()["error"]["diagnostics"][0]["file"], "robots/broken.json");
  // A sensor the task does not have: at its key, with the closest name.
  Reply odrer = start_run(robot_file("odrer.json", R"({"transport": "rosbridge", "url": "ws://127.0.0.1:9",
  "sensors": {"truck": {"topic": "/t"}, "customer": {"topic": "/c"}, "odrer": {"topic": "/o"}},
  "actions": {"wear_tux": {"topic": "/w"}}, "motion": {"goal_topic": "/g"}})"));
  ASSERT_EQ(odrer.status, 400) << odrer.body;
  json o = odrer.j()["error"]["diagnostics"][0];
  EXPECT_EQ(o["line"], 2);
  EXPECT_NE(o["rendered"].get<std::string>().find("order"), std::string::npos) << o;
  // A path out of the folder, a missing file, a robot with a start or a speed.
  EXPECT_EQ(start_run("../x.json").status, 403);
  EXPECT_EQ(start_run("robots/none.json").status, 404);
  EXPECT_EQ(start_run("robots/typo.json", {{"speed", 5}}).status, 400);
  EXPECT_EQ(start_run(robot_file("sim.json", R"({"transport": "sim", "scenario": "../restaurant/story.json"})"),
                      {{"start", "kitchen"}}).status, 400);
}

TEST_F(StudioRobot, ARobotThatNeverAnswersEndsTheRunSayingWhy) {
  // A port nobody listens on (the stand-in's, once it is gone).
  start_robot();
  const std::string file = stand_in_file();
  stand_in.reset();
  Reply r = start_run(file);
  ASSERT_EQ(r.status, 200) << r.body;
  LiveClient live(port(), r.j()["run"]);
  auto waiting = live.read_until([](const json& m) { return m["type"] == "status" && m.contains("waiting"); }, 10);
  ASSERT_TRUE(waiting);
  // Ends within the bound `mnemo run` uses (max(5 s, 5 timeout_s)).
  auto end = live.read_until([](const json& m) { return m["type"] == "end"; }, 15);
  ASSERT_TRUE(end);
  EXPECT_NE((*end)["reason"].get<std::string>().find("the robot is not ready"), std::string::npos) << *end;
}

}  // namespace
}  // namespace mnemo::testing
