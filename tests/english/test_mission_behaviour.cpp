// Issue #21, "behaviour": tasks made of mission patterns, compiled, synthesized and run on the
// simulated robot over a map of our own (examples/missions/wards.regions: a hall with four rooms
// around it, each reached only through the hall, so that every entry into a room is chosen). The
// entries into the rooms, read from the trace, show the order, the counts and the wait; the same
// reaction task without the stay-there conditions shows where a sensor's pulse is lost.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "english/compile.hpp"
#include "exec/task_model.hpp"
#include "ltlmop/region_map.hpp"
#include "ltlmop/spec_file.hpp"
#include "sim/simulate.hpp"
#include "synth/synthesis.hpp"

namespace mnemo::english {
namespace {

const std::string kFolder = std::string(MNEMO_SOURCE_DIR) + "/examples/missions/";

// A task over the wards map, sensors go and call, action beep, with these sentences.
std::string task_text(const std::vector<std::string>& sentences) {
  std::string text =
      "Sensors:\ngo, 1\ncall, 1\n\nActions:\nbeep, 1\n\nCompileOptions:\nparser: memory\ndecompose: False\n\n"
      "RegionFile:\nwards.regions\n\nSpec:\n";
  for (const auto& s : sentences) text += s + "\n";
  return text;
}

CompiledTask compile_mission(const std::vector<std::string>& sentences, bool stay_there) {
  ltlmop::SpecFile file = ltlmop::parse_spec_file(task_text(sentences), kFolder + "mission.spec");
  CompileOptions options;
  options.stay_there = stay_there;
  return compile_spec(file, ltlmop::read_region_map(file.region_path()), options);
}

struct Mission {
  CompiledTask task;
  ltlmop::RegionMap map;
  Controller controller;

  Mission(const std::vector<std::string>& sentences, bool stay_there = true)
      : task(compile_mission(sentences, stay_there)), map(task.decomposition.pieces) {
    SynthesisResult s = synthesize(task.spec, {InitSemantics::Robotics, true});
    if (!s.realizable || !s.controller) throw std::runtime_error("the mission should be realizable");
    controller = std::move(*s.controller);
  }

  sim::SimulationResult run(const std::string& scenario, std::uint64_t seed = 1) const {
    sim::SimulationOptions options;
    options.spec = &task.spec;
    options.seed = seed;
    return sim::simulate(controller, task_execution_model(task), map, sim::parse_scenario(scenario, "scenario.json"),
                         options);
  }

  // The rooms the robot entered, in order, with the times (the start's room is not an entry).
  std::vector<std::pair<double, std::string>> entries(const sim::SimulationResult& r) const {
    std::vector<std::pair<double, std::string>> out;
    int last = -1;
    for (const sim::TraceRow& row : r.trace) {
      if (row.region < 0 || row.region == last) continue;
      if (last >= 0) out.emplace_back(row.time, map.regions[static_cast<std::size_t>(row.region)].name);
      last = row.region;
    }
    return out;
  }
  std::vector<std::string> rooms_entered(const sim::SimulationResult& r, const std::vector<std::string>& among) const {
    std::vector<std::string> out;
    for (const auto& e : entries(r))
      if (std::find(among.begin(), among.end(), e.second) != among.end()) out.push_back(e.second);
    return out;
  }
};

int column(const sim::SimulationResult& r, const std::string& name) {
  for (std::size_t i = 0; i < r.columns.size(); ++i)
    if (r.columns[i] == name) return static_cast<int>(i);
  throw std::runtime_error("no column " + name);
}

std::string scenario(double duration, const std::string& start, const std::string& events = "") {
  return R"({"duration": )" + std::to_string(duration) + R"(, "speed": 40, "start": {"region": ")" + start +
         R"("}, "events": [)" + events + "]}";
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

// Every pattern of the catalogue as a task on this map (the tasks bench/mission_patterns.cpp
// measures), realizable with the stays and without them.
TEST(MissionBehaviour, EveryPatternIsRealizableOnTheWardsMap) {
  const std::vector<std::vector<std::string>> tasks = {
      {"Visit office, then lab, then ward."},
      {"Visit office, lab and ward in this order."},
      {"Visit office, lab and ward in strict order."},
      {"Patrol office, lab and ward."},
      {"Patrol office, lab and ward in sequence."},
      {"Patrol office, lab and ward in this order."},
      {"Patrol office, lab, ward and kitchen in strict order."},
      {"Patrol office, lab, ward and kitchen fairly."},
      {"Patrol lab and ward.", "Visit kitchen at most 3 times."},
      {"Visit kitchen at least 3 times."},
      {"Visit kitchen exactly 3 times."},
      {"Patrol lab and ward.", "Once you have visited office, never go to kitchen."},
      {"Patrol lab and ward.", "Never go to ward before you have visited kitchen."},
      {"Stay in hall until you have sensed go.", "Infinitely often go.", "Patrol lab and ward."},
      {"Patrol lab and ward.", "Whenever you are sensing call, do beep."},
      {"Patrol lab and ward.", "After each time you have sensed call, do beep eventually."},
      {"Patrol lab and ward.", "After each time you have sensed call, do beep next."},
      {"Patrol lab and ward.", "After each time you have sensed call, do beep within 3 steps."}};
  for (auto task : tasks) {
    SCOPED_TRACE(task.back());
    task.insert(task.begin(), "Robot starts in hall.");
    for (bool stay_there : {true, false})
      EXPECT_TRUE(synthesize(compile_mission(task, stay_there).spec, {InitSemantics::Robotics, false}).realizable)
          << (stay_there ? "with" : "without") << " the stays";
  }
  // and where it should not be: the ward is never entered before the kitchen, which is never entered
  EXPECT_FALSE(synthesize(compile_mission({"Robot starts in hall.", "Patrol lab and ward.",
                                           "Never go to ward before you have visited kitchen.", "Always not kitchen."},
                                          true)
                              .spec,
                          {InitSemantics::Robotics, false})
                   .realizable);
}

TEST(MissionBehaviour, ASequencedVisitEntersTheRoomsInItsOrder) {
  Mission m({"Robot starts in hall.", "Visit office, then lab, then ward."});
  sim::SimulationResult r = m.run(scenario(60, "hall"));
  EXPECT_TRUE(r.violations.empty());
  auto seen = m.rooms_entered(r, {"office", "lab", "ward"});
  auto office = std::find(seen.begin(), seen.end(), "office");
  auto lab = std::find(office, seen.end(), "lab");
  auto ward = std::find(lab, seen.end(), "ward");
  EXPECT_NE(ward, seen.end()) << "entries: " << joined(seen);
}

TEST(MissionBehaviour, AStrictOrderedPatrolGoesRoundInItsOrderAndNeverRepeatsARoom) {
  Mission m({"Robot starts in hall.", "Patrol ward, kitchen and lab in strict order."});
  sim::SimulationResult r = m.run(scenario(120, "hall"));
  EXPECT_TRUE(r.violations.empty());
  const std::vector<std::string> order = {"ward", "kitchen", "lab"};
  auto seen = m.rooms_entered(r, order);
  ASSERT_GE(seen.size(), 6u) << "two rounds at least in two minutes: " << joined(seen);
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], order[i % 3]) << "entry " << i << " of " << joined(seen);
}

TEST(MissionBehaviour, CountedVisitsEnterExactlyAndAtLeastAsOftenAsSaid) {
  Mission m({"Robot starts in hall.", "Patrol lab and ward.", "Visit kitchen exactly 2 times.",
             "Visit office at least 3 times."});
  sim::SimulationResult r = m.run(scenario(150, "hall"));
  EXPECT_TRUE(r.violations.empty());
  auto kitchen = m.rooms_entered(r, {"kitchen"}), office = m.rooms_entered(r, {"office"});
  EXPECT_EQ(kitchen.size(), 2u);
  EXPECT_GE(office.size(), 3u);
  EXPECT_GE(m.rooms_entered(r, {"lab"}).size(), 3u) << "and the patrol goes on";
}

TEST(MissionBehaviour, AWaitStaysUntilTheSensorsPulseThenThePatrolStarts) {
  // The patrol is asked after go (Table I type 1), so that no assumption on go is needed: with
  // "Infinitely often go" a controller may wait in a room for go before its next goal, and a short
  // pulse then ends before the move it allowed arrives.
  Mission m({"Robot starts in lab.", "Stay in lab until you have sensed go.",
             "After you have sensed go then visit kitchen repeatedly.", "After you have sensed go then visit ward repeatedly."});
  // go rises for a fifth of a second at 12 s, and never again
  sim::SimulationResult r = m.run(scenario(60, "lab", R"({"sensor": "go", "from": 12, "to": 12.2})"));
  EXPECT_TRUE(r.violations.empty());
  auto entries = m.entries(r);
  ASSERT_FALSE(entries.empty()) << "the robot never left the lab";
  EXPECT_GE(entries.front().first, 12) << "left the lab at " << entries.front().first << " s, before go";
  auto rooms = m.rooms_entered(r, {"kitchen", "ward"});
  EXPECT_GE(std::count(rooms.begin(), rooms.end(), "kitchen"), 2);
  EXPECT_GE(std::count(rooms.begin(), rooms.end(), "ward"), 2);
}

// Short pulses of call while the robot patrols kitchen and ward: how many are remembered (the
// reaction's memory true within 0.3 s of the pulse's rise, or the robot already in the office).
// With the stays a pulse is remembered in a motionless step at once; without them the executor
// chooses again during the motion, and a pulse that ends before the robot arrives is lost.
struct Pulses {
  int pulses = 0, remembered = 0;
};
Pulses remembered_calls(const Mission& m, std::uint64_t seed) {
  sim::SimulationResult r =
      m.run(scenario(200, "hall", R"({"sensor": "call", "random": {"mean_gap": 9, "length": 0.1}})"), seed);
  EXPECT_TRUE(r.violations.empty());
  const auto call = static_cast<std::size_t>(column(r, "call"));
  std::size_t memory = r.columns.size();
  for (std::size_t c = 0; c < r.columns.size(); ++c)
    if (r.columns[c].rfind("m_call", 0) == 0) memory = c;
  if (memory == r.columns.size()) throw std::runtime_error("no memory of call");
  Pulses p;
  for (std::size_t k = 1; k < r.trace.size(); ++k) {
    if (!r.trace[k].values[call] || r.trace[k - 1].values[call]) continue;
    ++p.pulses;
    bool kept = r.trace[k].region >= 0 && m.map.regions[static_cast<std::size_t>(r.trace[k].region)].name == "office";
    for (std::size_t j = k; j < r.trace.size() && r.trace[j].time <= r.trace[k].time + 0.3 && !kept; ++j)
      kept = r.trace[j].values[memory];
    p.remembered += kept ? 1 : 0;
  }
  return p;
}

TEST(MissionBehaviour, ADelayedReactionKeepsEveryPulseWithTheStaysAndLosesSomeWithout) {
  const std::vector<std::string> task = {"Robot starts in hall.", "Patrol kitchen and ward.",
                                         "After each time you have sensed call, go to office eventually.",
                                         "If you were in office then do not call."};
  Mission kept(task, true), forgetful(task, false);
  Pulses with{}, without{};
#ifdef __SANITIZE_ADDRESS__
  const std::uint64_t seeds = 1;  // ASan+UBSan: some 30 times slower
#else
  const std::uint64_t seeds = 3;
#endif
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    Pulses a = remembered_calls(kept, seed), b = remembered_calls(forgetful, seed);
    with.pulses += a.pulses, with.remembered += a.remembered;
    without.pulses += b.pulses, without.remembered += b.remembered;
  }
  ASSERT_GT(with.pulses, 15 * static_cast<int>(seeds));
  EXPECT_EQ(with.remembered, with.pulses) << "with the stays every call is remembered";
  EXPECT_LT(without.remembered, without.pulses) << "without them a call during a motion is lost";
  std::printf("calls remembered: %d of %d with the stays, %d of %d without\n", with.remembered, with.pulses,
              without.remembered, without.pulses);
}

}  // namespace
}  // namespace mnemo::english
