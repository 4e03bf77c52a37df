// The scenario file: what each kind of event does to a sensor, located errors, and runs that are
// the same for the same seed.
#include <gtest/gtest.h>

#include <random>

#include "fixtures.hpp"
#include "sim/geometry.hpp"
#include "sim/located_json.hpp"
#include "sim/scenario.hpp"
#include "sim/simulate.hpp"

namespace mnemo::sim {
namespace {

ExecutionModel sensors_model() {
  ExecutionModel m;
  m.sensors = {"truck", "customer", "order"};
  m.actions = {"wear_tux"};
  return m;
}

InputError error_of(const std::string& text, bool check = false) {
  try {
    Scenario sc = parse_scenario(text, "bad.json");
    if (check) {
      auto map = test::two_rooms();
      MapGeometry geo(map);
      check_scenario(sc, sensors_model(), geo);
    }
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << text;
  return InputError(SourceLocation{}, "none");
}

TEST(Scenario, EventsAtTimesWindowsAndRegions) {
  auto map = test::two_rooms();
  MapGeometry geo(map);
  Scenario sc = parse_scenario(R"({
    "sensors": {"order": true},
    "events": [
      {"sensor": "truck", "at": 3.0, "value": true},
      {"sensor": "truck", "at": 3.4, "value": false},
      {"sensor": "customer", "while_in": "r2"},
      {"sensor": "order", "at": 1.0, "value": false},
      {"sensor": "order", "on_entry": "r2", "delay": 0.5, "length": 0.25, "count": 1}
    ]})",
                               "s.json");
  check_scenario(sc, sensors_model(), geo);
  ScenarioSensors s(sc, 0, 60);
  s.advance(0, 0);
  EXPECT_FALSE(s.value("truck"));
  EXPECT_TRUE(s.value("order"));  // its initial value
  EXPECT_FALSE(s.value("customer"));
  s.advance(3.0, 0);
  EXPECT_TRUE(s.value("truck"));
  EXPECT_FALSE(s.value("order"));
  s.advance(3.35, 0);
  EXPECT_TRUE(s.value("truck"));
  s.advance(3.4, 0);
  EXPECT_FALSE(s.value("truck"));
  s.advance(5.0, 1);  // enters r2
  EXPECT_TRUE(s.value("customer"));
  EXPECT_FALSE(s.value("order"));
  s.advance(5.5, 1);
  EXPECT_TRUE(s.value("order"));
  s.advance(5.75, 1);
  EXPECT_FALSE(s.value("order"));
  s.advance(6, 0);
  s.advance(7, 1);  // a second entry: count 1 gives no second pulse
  s.advance(7.6, 1);
  EXPECT_FALSE(s.value("order"));
  s.advance(8, 0);
  EXPECT_FALSE(s.value("customer"));
}

TEST(Scenario, RandomPulsesAreDeterminedByTheSeed) {
  Scenario sc = parse_scenario(R"({"events": [{"sensor": "order", "random": {"mean_gap": 5, "length": 0.3}}]})", "r.json");
  auto pulses = [&](std::uint64_t seed) {
    ScenarioSensors s(sc, seed, 200);
    std::vector<int> on;
    for (int k = 0; k < 200 * 20; ++k) {
      s.advance(k / 20.0, 0);
      on.push_back(s.value("order"));
    }
    return on;
  };
  auto a = pulses(7), b = pulses(7), c = pulses(8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  int rises = 0;
  for (std::size_t k = 1; k < a.size(); ++k) rises += a[k] && !a[k - 1];
  EXPECT_GT(rises, 20);  // about 200 / 5.3
  EXPECT_LT(rises, 70);
}

TEST(Scenario, WholeRunsAreTheSameForTheSameSeed) {
  // The robot patrols r1 <-> r2 and a random order makes it remember; the traces must agree.
  using test::StateSpec;
  auto c = test::order_controller({{false, false, false, {1, 2}},
                                   {false, false, true, {0, 3}},
                                   {true, true, false, {1, 2}},
                                   {true, true, true, {0, 3}}});
  Scenario sc = parse_scenario(R"({"duration": 60, "speed": 30,
      "events": [{"sensor": "order", "random": {"mean_gap": 4, "length": 0.2}}]})",
                               "r.json");
  SimulationOptions o;
  auto run = [&](std::uint64_t seed) {
    o.seed = seed;
    auto r = simulate(c, test::order_model(), test::two_rooms(), sc, o);
    std::vector<std::tuple<double, double, int>> key;
    for (const auto& row : r.trace) key.emplace_back(row.pose.x, row.pose.y, row.state);
    return key;
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
}

TEST(Scenario, ErrorsPointAtTheLineAndColumn) {
  auto e = error_of("{\n  \"duration\": 10,\n  \"speeed\": 3\n}");
  EXPECT_EQ(e.diagnostic().where.line, 3);
  EXPECT_EQ(e.diagnostic().where.column, 3);
  EXPECT_NE(render(e.diagnostic()).find("did you mean 'speed'"), std::string::npos);

  e = error_of("{\"duration\": \"long\"}");
  EXPECT_EQ(e.diagnostic().where.column, 14);
  EXPECT_EQ(e.diagnostic().where.length, 6);
  EXPECT_NE(e.diagnostic().message.find("number"), std::string::npos);

  e = error_of("{\n\"events\": [\n  {\"sensor\": \"truck\", \"at\": 3.0,}\n]}");
  EXPECT_EQ(e.diagnostic().where.line, 3);
  EXPECT_EQ(e.diagnostic().where.column, 33);

  e = error_of("{\"events\": [{\"sensor\": \"truck\", \"from\": 4, \"to\": 3}]}");
  EXPECT_NE(e.diagnostic().message.find("ends before"), std::string::npos);

  e = error_of("{\"events\": [{\"sensor\": \"truck\"}]}");
  EXPECT_NE(e.diagnostic().message.find("unknown kind"), std::string::npos);

  e = error_of("{\n \"events\": [{\"sensor\": \"trunk\", \"at\": 1}]}", true);
  EXPECT_EQ(e.diagnostic().where.line, 2);
  EXPECT_NE(render(e.diagnostic()).find("did you mean 'truck'"), std::string::npos);

  e = error_of("{\"events\": [{\"sensor\": \"truck\", \"while_in\": \"r3\"}]}", true);
  EXPECT_NE(e.diagnostic().message.find("unknown region 'r3'"), std::string::npos);
  EXPECT_EQ(e.diagnostic().where.column, 45);

  e = error_of("{\"start\": {\"x\": 500, \"y\": 5}}", true);
  EXPECT_NE(e.diagnostic().message.find("(500, 5) is outside every region"), std::string::npos);
  EXPECT_EQ(e.diagnostic().where.column, 11);

  // On the wall between r1 and r2: which region, and a point that would do.
  e = error_of("{\"start\": {\"x\": 100, \"y\": 50}}", true);
  EXPECT_NE(e.diagnostic().message.find("(100, 50) is on the border of region 'r"), std::string::npos)
      << e.diagnostic().message;
  ASSERT_EQ(e.diagnostic().notes.size(), 2u);
  EXPECT_NE(e.diagnostic().notes[1].find("a point inside it: ("), std::string::npos);

  e = error_of("{\"seed\": -1}");
  EXPECT_NE(e.diagnostic().message.find("whole number"), std::string::npos);
}

TEST(Scenario, StartInAnObstacleNamesIt) {
  auto map = test::l_map();
  MapGeometry geo(map);
  Scenario sc = parse_scenario(R"({"start": {"x": 200, "y": 150}})", "s.json");
  try {
    check_scenario(sc, sensors_model(), geo);
    ADD_FAILURE() << "a start inside the pillar was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.diagnostic().message.find("(200, 150) is in the obstacle 'pillar'"), std::string::npos)
        << e.diagnostic().message;
  }
  sc = parse_scenario(R"({"start": {"x": 150, "y": 150}})", "s.json");  // inside B, beside the pillar
  EXPECT_NO_THROW(check_scenario(sc, sensors_model(), geo));
}

TEST(Scenario, MalformedTextNeverCrashes) {
  const std::string good = R"({"duration": 5, "start": {"region": "r1"}, "events": [{"sensor": "truck", "at": 1.5, "value": true}, {"sensor": "order", "random": {"mean_gap": 2, "length": 0.1}}]})";
  std::mt19937_64 rng(1);
  int errors = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string t = good;
    int edits = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < edits; ++k) {
      std::size_t at = rng() % t.size();
      switch (rng() % 3) {
        case 0: t.erase(at, 1); break;
        case 1: t.insert(at, 1, "{}[],:\"0e-\\x"[rng() % 13]); break;
        default: t[at] = static_cast<char>(rng() % 128);
      }
    }
    try {
      parse_scenario(t, "m.json");
    } catch (const InputError& e) {
      ++errors;
      // Located inside the damaged text: the file, a line of it and a column on that line (one past
      // its end for "ends too early"), and a message.
      const Diagnostic& d = e.diagnostic();
      SCOPED_TRACE(t);
      EXPECT_EQ(d.where.file, "m.json");
      EXPECT_FALSE(d.message.empty());
      std::vector<std::string> lines{""};
      for (char c : t) {
        if (c == '\n') lines.emplace_back();
        else lines.back().push_back(c);
      }
      ASSERT_GE(d.where.line, 1) << d.message;
      ASSERT_LE(d.where.line, static_cast<int>(lines.size())) << d.message;
      EXPECT_GE(d.where.column, 1) << d.message;
      EXPECT_LE(d.where.column, static_cast<int>(lines[static_cast<std::size_t>(d.where.line - 1)].size()) + 1)
          << d.message;
    }
  }
  EXPECT_GT(errors, 1000);
  EXPECT_THROW(parse_scenario(std::string(100000, '['), "deep.json"), InputError);
}

TEST(Scenario, AnUnknownKeyWithASlashOrTildeIsLocatedAtItsLine) {
  try {
    parse_scenario("{\"duration\": 5,\n  \"a/b~c\": 1}", "k.json");
    FAIL() << "accepted an unknown key";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic().message, "unknown key 'a/b~c'");
    EXPECT_EQ(e.diagnostic().where.line, 2);
    EXPECT_EQ(e.diagnostic().where.column, 3);
  }
}

TEST(LocatedJson, ReadsWhatNlohmannReads) {
  const std::string text = R"({"a": [1, -2.5e3, true, null, "x\u00e9\n\ud83d\ude00"], "b": {"c": 0.1}, "d": 9007199254740993})";
  LocatedJson doc(text, "j.json");
  EXPECT_EQ(doc.value(), nlohmann::json::parse(text));
  EXPECT_EQ(doc.key_at("/b/c").column, 63);
  EXPECT_EQ(doc.at("/b/c").column, 68);
}

}  // namespace
}  // namespace mnemo::sim
