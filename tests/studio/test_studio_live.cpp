// A live run over the WebSocket: the page's order pulse sets the memory proposition and the robot
// reaches the kitchen; pause, single step, speed, bad messages, downloads, restart, deletion; the
// symbolic controller (in its own process) runs the same run as the explicit one.
#include "studio_client.hpp"

namespace mnemo::testing {
namespace {

using Live = StudioFixture;

bool in(const json& step, const std::string& place) {
  return std::find(step["in"].begin(), step["in"].end(), place) != step["in"].end();
}

bool has_event(const json& step, const std::string& kind, const std::string& name, bool value) {
  for (const json& e : step["events"])
    if (e["kind"] == kind && e["name"] == name && e["value"] == value) return true;
  return false;
}

TEST_F(Live, AnOrderPulseIsRememberedAndTheRobotReachesTheKitchen) {
  json run = restaurant_run({{"speed", 10}});
  ASSERT_EQ(run["state"], "running") << run;
  std::string id = run["run"];
  EXPECT_EQ(run["sensors"], json({"truck", "customer", "order"}));
  EXPECT_NE(std::find(run["memory"].begin(), run["memory"].end(), "m_order_kitchen"), run["memory"].end());
  LiveClient live(port(), id);
  json status = live.next();
  EXPECT_EQ(status["type"], "status");
  EXPECT_EQ(status["speed"], 10);
  // The robot goes to the check-in desk first; order there (no order is sensed in the kitchen).
  auto desk = live.read_until([](const json& m) { return m["type"] == "step" && in(m, "check_in_desk"); }, 60);
  ASSERT_TRUE(desk) << "the robot never reached check_in_desk";
  EXPECT_FALSE(in(*desk, "kitchen"));
  live.send({{"type", "pulse"}, {"sensor", "order"}, {"seconds", 0.2}});
  auto set = live.read_until([](const json& m) { return m["type"] == "step" && has_event(m, "memory", "m_order_kitchen", true); }, 30);
  ASSERT_TRUE(set) << "the order was not remembered";
  EXPECT_TRUE((*set)["props"]["m_order_kitchen"].get<bool>() || (*set)["props"]["order"].get<bool>());
  auto kitchen = live.read_until([](const json& m) { return m["type"] == "step" && in(m, "kitchen"); }, 60);
  ASSERT_TRUE(kitchen) << "the robot never reached the kitchen";
  EXPECT_GT((*kitchen)["t"].get<double>(), (*set)["t"].get<double>());

  // Downloads of the run so far.
  Reply trace = call("GET", "/api/runs/" + id + "/trace.jsonl");
  ASSERT_EQ(trace.status, 200);
  std::istringstream lines(trace.body);
  std::string first;
  std::getline(lines, first);
  EXPECT_EQ(json::parse(first)["t"], 0.05);
  EXPECT_NE(trace.body.find("\"kitchen\""), std::string::npos);
  json summary = call("GET", "/api/runs/" + id + "/summary.json").j();
  EXPECT_TRUE(summary.is_object());
  EXPECT_NE(call("GET", "/api/runs/" + id + "/map.svg").body.find("<svg"), std::string::npos);
  EXPECT_NE(call("GET", "/api/runs/" + id + "/timeline.svg").body.find("m_order_kitchen"), std::string::npos);
  EXPECT_EQ(call("GET", "/api/runs/" + id + "/other.txt").status, 404);

  EXPECT_EQ(call("DELETE", "/api/runs/" + id).status, 200);
  auto end = live.read_until([](const json& m) { return m["type"] == "end"; }, 10);
  ASSERT_TRUE(end);
  EXPECT_EQ(call("GET", "/api/runs/" + id + "/trace.jsonl").status, 404);
}

TEST_F(Live, PauseStepSpeedAndBadMessages) {
  json run = restaurant_run();
  LiveClient live(port(), run["run"]);
  live.send({{"type", "pause"}});
  auto paused = live.read_until([](const json& m) { return m["type"] == "status" && m["paused"] == true; }, 10);
  ASSERT_TRUE(paused);
  live.send({{"type", "step"}});
  auto one = live.read_until([](const json& m) { return m["type"] == "step"; }, 10);
  ASSERT_TRUE(one);
  live.send({{"type", "step"}});
  auto two = live.read_until([](const json& m) { return m["type"] == "step"; }, 10);
  ASSERT_TRUE(two);
  EXPECT_NEAR((*two)["t"].get<double>() - (*one)["t"].get<double>(), 0.05, 1e-9);  // one tick of 1/20 s
  live.send({{"type", "speed"}, {"value", 50}});
  auto fast = live.read_until([](const json& m) { return m["type"] == "status" && m["speed"] == 50; }, 10);
  ASSERT_TRUE(fast);
  live.send({{"type", "resume"}});
  auto later = live.read_until([&](const json& m) { return m["type"] == "step" && m["t"].get<double>() > (*two)["t"].get<double>() + 2; }, 10);
  ASSERT_TRUE(later);  // x50: 2.5 s of run time per 50 ms

  live.send({{"type", "pulse"}, {"sensor", "odrer"}});
  auto error = live.read_until([](const json& m) { return m["type"] == "error"; }, 10);
  ASSERT_TRUE(error);
  EXPECT_NE((*error)["message"].get<std::string>().find("did you mean 'order'?"), std::string::npos);
  for (std::string bad : {"not json", "[]", R"({"type": "fly"})", R"({"type": "speed", "value": 0})", R"({"type": "set", "sensor": "order"})", R"({"raw": 1})"}) {
    live.send_text(bad);
    auto e = live.read_until([](const json& m) { return m["type"] == "error"; }, 10);
    EXPECT_TRUE(e) << bad;
  }
  live.send({{"type", "speed"}, {"value", 1}});
  live.send({{"type", "restart"}});
  auto restarted = live.read_until([](const json& m) { return m["type"] == "step" && m["t"].get<double>() < 1; }, 10);
  EXPECT_TRUE(restarted);
}

TEST_F(Live, StayThereOffRecompilesAndRestarts) {
  json run = restaurant_run({{"speed", 50}});
  LiveClient live(port(), run["run"]);
  auto late = live.read_until([](const json& m) { return m["type"] == "step" && m["t"].get<double>() > 3; }, 20);
  ASSERT_TRUE(late);
  live.send({{"type", "stay_there"}, {"value", false}});
  auto restarted = live.read_until([](const json& m) { return m["type"] == "step" && m["t"].get<double>() < 3; }, 60);
  EXPECT_TRUE(restarted);
}

TEST_F(Live, AScenarioPlaysTheSensorsAndBadRunsAreRefused) {
  json run = restaurant_run({{"speed", 50}, {"scenario", "restaurant/story.json"}});
  ASSERT_EQ(run["state"], "running") << run;
  LiveClient live(port(), run["run"]);
  auto customer = live.read_until([](const json& m) { return m["type"] == "step" && m["props"]["customer"] == true; }, 30);
  EXPECT_TRUE(customer) << "the scenario's customer was never sensed";
  // The run ends first: a synthesis child forked while the run's thread allocates at x50 hung once
  // under AddressSanitizer (its allocator's locks are not fork-safe), and the refusals below fork.
  EXPECT_EQ(call("DELETE", "/api/runs/" + run["run"].get<std::string>()).status, 200);
  EXPECT_EQ(call("POST", "/api/runs", json{{"path", "restaurant/restaurant.spec"}, {"text", spec_text()}, {"scenario", "../x.json"}}).status, 403);
  // What only the synthesis finds makes the run "failed", with the status and error the request
  // would have had.
  json bad_start = restaurant_run({{"start", "kichen"}});
  EXPECT_EQ(bad_start["state"], "failed") << bad_start;
  EXPECT_EQ(bad_start["status"], 400);
  std::string text = spec_text() + "\nAlways not kitchen.\n";
  json unrealizable = start_and_wait(json{{"path", "restaurant/restaurant.spec"}, {"text", text}});
  EXPECT_EQ(unrealizable["state"], "failed");
  EXPECT_EQ(unrealizable["status"], 400);
  EXPECT_NE(unrealizable["error"]["message"].get<std::string>().find("unrealizable"), std::string::npos) << unrealizable;
  // A task that does not compile is refused at once, located.
  Reply broken = call("POST", "/api/runs", json{{"path", "restaurant/restaurant.spec"}, {"text", spec_text() + "\nGo to kichen.\n"}});
  EXPECT_EQ(broken.status, 400);
  EXPECT_GT(broken.j()["error"]["diagnostics"][0]["line"].get<int>(), 0) << broken.body;
}

// The same scenario under the explicit controller and under the symbolic one (asked for, as a task
// too large for an explicit controller gets it): the two runs are the same, tick for tick, since a
// symbolic controller's moves are canonical (automaton/strategy.hpp). Only the state numbers differ.
TEST_F(Live, TheSymbolicControllerRunsTheSameRunAsTheExplicitOne) {
  auto start = [&](bool symbolic) {
    json run = restaurant_run({{"speed", 50}, {"scenario", "restaurant/story.json"}, {"symbolic", symbolic}});
    EXPECT_EQ(run["state"], "running") << run;
    return run;
  };
  json explicit_run = start(false), symbolic_run = start(true);
  ASSERT_TRUE(explicit_run.contains("run") && symbolic_run.contains("run"));
  EXPECT_EQ(explicit_run["controller"], "explicit");
  EXPECT_EQ(symbolic_run["controller"], "symbolic");
  EXPECT_EQ(explicit_run["columns"], symbolic_run["columns"]);
  std::vector<std::string> traces;
  for (const json& run : {explicit_run, symbolic_run}) {
    LiveClient live(port(), run["run"]);
    // 40 s of the story: the truck, its memory and the customer come in it.
    auto later = live.read_until([](const json& m) { return m["type"] == "step" && m["t"].get<double>() > 40; }, 60);
    ASSERT_TRUE(later) << "the run did not get to 40 s";
    live.send({{"type", "pause"}});
    ASSERT_TRUE(live.read_until([](const json& m) { return m["type"] == "status" && m["paused"] == true; }, 10));
    Reply trace = call("GET", "/api/runs/" + run["run"].get<std::string>() + "/trace.jsonl");
    ASSERT_EQ(trace.status, 200);
    traces.push_back(trace.body);
  }
  auto rows = [](const std::string& text) {
    std::vector<json> out;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
      json row = json::parse(line);
      row.erase("state");
      row.erase("chosen");  // a state number too
      out.push_back(row);
    }
    return out;
  };
  std::vector<json> a = rows(traces[0]), b = rows(traces[1]);
  ASSERT_GT(std::min(a.size(), b.size()), 800u);  // 40 s at 20 ticks a second
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) ASSERT_EQ(a[k], b[k]) << "tick " << k;
  EXPECT_EQ(call("POST", "/api/runs", json{{"path", "restaurant/restaurant.spec"}, {"text", spec_text()}, {"symbolic", 1}}).status, 400);
}

// The strategy (docs/strategies.md) is the request's, for synthesis and runs alike; with
// `fastslow: True` the completions are sensed by the run, so the page gets no button for them.
TEST_F(Live, TheStrategyIsTheRequestsAndFastSlowCompletionsAreNotThePages) {
  const json task{{"path", "restaurant/restaurant.spec"}, {"text", spec_text()}};
  json standard = task;
  standard["strategy"] = "standard";
  Reply job = call("POST", "/api/synthesize", standard);
  ASSERT_EQ(job.status, 200) << job.body;
  json done = wait_job(job.j()["job"]);
  EXPECT_EQ(done["result"]["strategy"], "standard") << done;
  json wrong = task;
  wrong["strategy"] = "lazy";
  EXPECT_EQ(call("POST", "/api/synthesize", wrong).status, 400);
  EXPECT_EQ(call("POST", "/api/runs", wrong).status, 400);
  json run = start_and_wait(standard);
  EXPECT_EQ(run["strategy"], "standard") << run;
  EXPECT_EQ(restaurant_run()["strategy"], "eager");

  std::string text = spec_text();
  const std::string options = "CompileOptions:\n";
  ASSERT_NE(text.find(options), std::string::npos);
  text.insert(text.find(options) + options.size(), "fastslow: True\n");
  json fast = start_and_wait(json{{"path", "restaurant/restaurant.spec"}, {"text", text}});
  ASSERT_EQ(fast["state"], "running") << fast;
  EXPECT_EQ(fast["sensors"], json({"truck", "customer", "order"}));
  const json& columns = fast["columns"];
  EXPECT_NE(std::find(columns.begin(), columns.end(), "wear_tux_ac"), columns.end()) << columns;
  LiveClient live(port(), fast["run"]);
  live.send({{"type", "pulse"}, {"sensor", "wear_tux_ac"}});
  auto error = live.read_until([](const json& m) { return m["type"] == "error"; }, 10);
  ASSERT_TRUE(error);
  EXPECT_NE((*error)["message"].get<std::string>().find("sensed by the run itself"), std::string::npos) << *error;
}

}  // namespace
}  // namespace mnemo::testing
