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
      {"Patrol lab and ward.", "After each time you have sensed call, do beep within 3 steps."},
      {"Visit office, lab, ward and kitchen fairly."},
      {"Patrol lab and ward.", "After each time you have sensed call, do beep next, and only then."}};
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

// The bound delay with a place for reaction: the robot is in the office in the step after each
// call and only then, so it must keep beside the office (in the hall, the rooms' one neighbour) to
// answer a call it cannot foresee: realizable alone, not beside a patrol of two other rooms.
TEST(MissionBehaviour, ABoundDelayToAPlaceKeepsTheRobotBesideIt) {
  const std::string delay = "After each time you have sensed call, go to office next, and only then.";
  for (bool stay_there : {true, false}) {
    EXPECT_TRUE(synthesize(compile_mission({"Robot starts in lab.", delay}, stay_there).spec, {InitSemantics::Robotics, false})
                    .realizable);
    EXPECT_FALSE(synthesize(compile_mission({"Robot starts in hall.", "Patrol lab and ward.", delay}, stay_there).spec,
                            {InitSemantics::Robotics, false})
                     .realizable);
  }
}

// A fair visit enters each room, and at no moment has it entered one room twice more than another:
// three entries into the office asked beside it bring the lab and the ward twice at least.
TEST(MissionBehaviour, AFairVisitEntersEveryRoomAndNoneTwiceMoreThanAnother) {
  const std::vector<std::string> rooms = {"office", "lab", "ward"};
  Mission m({"Robot starts in hall.", "Visit office, lab and ward fairly.", "Visit office at least 3 times.",
             "Patrol kitchen and hall."});
  sim::SimulationResult r = m.run(scenario(90, "hall"));
  EXPECT_TRUE(r.violations.empty());
  std::map<std::string, int> count;
  auto seen = m.rooms_entered(r, rooms);
  for (const auto& room : seen) {
    ++count[room];
    auto [lo, hi] = std::minmax({count["office"], count["lab"], count["ward"]});
    EXPECT_LE(hi - lo, 1) << "entries: " << joined(seen);
  }
  EXPECT_GE(count["office"], 3) << joined(seen);
  for (const auto& room : rooms) EXPECT_GE(count[room], 2) << room << ": " << joined(seen);
  std::printf("fair visit, entries: %s\n", joined(seen).c_str());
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

// Short pulses of call (0.1 s, some 9 s apart) while the robot patrols: a pulse is kept when,
// within 0.3 s of its rise, a column named by one of `kept_by` (the reaction's memories, the
// reaction itself) holds, or the robot is in `room`. With the stays a pulse is remembered in a
// motionless step at once; without them the executor chooses again during the motion, and a pulse
// that ends before the robot arrives is lost.
struct Pulses {
  int pulses = 0, kept = 0;
  int answered = 0;  // kept, and `answer` holds at the rise or after it, or the run ends with it kept
};
Pulses kept_calls(const Mission& m, std::uint64_t seed, const std::vector<std::string>& kept_by, const std::string& room,
                  const std::string& answer = "") {
  sim::SimulationResult r =
      m.run(scenario(200, "hall", R"({"sensor": "call", "random": {"mean_gap": 9, "length": 0.1}})"), seed);
  EXPECT_TRUE(r.violations.empty());
  const auto call = static_cast<std::size_t>(column(r, "call"));
  std::vector<std::size_t> by;
  for (std::size_t c = 0; c < r.columns.size(); ++c)
    for (const auto& prefix : kept_by)
      if (r.columns[c].rfind(prefix, 0) == 0) by.push_back(c);
  if (by.empty()) throw std::runtime_error("no column keeps a call");
  auto holds = [&](std::size_t j) {
    return std::any_of(by.begin(), by.end(), [&](std::size_t c) { return r.trace[j].values[c]; });
  };
  Pulses p;
  for (std::size_t k = 1; k < r.trace.size(); ++k) {
    if (!r.trace[k].values[call] || r.trace[k - 1].values[call]) continue;
    ++p.pulses;
    bool kept = !room.empty() && r.trace[k].region >= 0 &&
                m.map.regions[static_cast<std::size_t>(r.trace[k].region)].name == room;
    for (std::size_t j = k; j < r.trace.size() && r.trace[j].time <= r.trace[k].time + 0.3 && !kept; ++j) kept = holds(j);
    p.kept += kept ? 1 : 0;
    if (kept && !answer.empty()) {
      const auto a = static_cast<std::size_t>(column(r, answer));
      bool answered = false;
      for (std::size_t j = k; j < r.trace.size() && !answered; ++j) answered = r.trace[j].values[a];
      // a call in the run's last steps may still be waiting when it ends
      p.answered += answered || holds(r.trace.size() - 1) ? 1 : 0;
    }
  }
  return p;
}

#ifdef __SANITIZE_ADDRESS__
constexpr std::uint64_t kPulseSeeds = 1;  // ASan+UBSan: some 30 times slower
#else
constexpr std::uint64_t kPulseSeeds = 3;
#endif

// The same task with and without the stays, over kPulseSeeds runs of random pulses.
std::pair<Pulses, Pulses> ablation(const std::vector<std::string>& task, const std::vector<std::string>& kept_by,
                                   const std::string& room, const std::string& answer = "") {
  Mission kept(task, true), forgetful(task, false);
  Pulses with{}, without{};
  for (std::uint64_t seed = 1; seed <= kPulseSeeds; ++seed) {
    Pulses a = kept_calls(kept, seed, kept_by, room, answer), b = kept_calls(forgetful, seed, kept_by, room, answer);
    with.pulses += a.pulses, with.kept += a.kept, with.answered += a.answered;
    without.pulses += b.pulses, without.kept += b.kept, without.answered += b.answered;
  }
  return {with, without};
}

TEST(MissionBehaviour, ADelayedReactionKeepsEveryPulseWithTheStaysAndLosesSomeWithout) {
  const std::vector<std::string> task = {"Robot starts in hall.", "Patrol kitchen and ward.",
                                         "After each time you have sensed call, go to office eventually.",
                                         "If you were in office then do not call."};
  auto [with, without] = ablation(task, {"m_call"}, "office");
  ASSERT_GT(with.pulses, 15 * static_cast<int>(kPulseSeeds));
  EXPECT_EQ(with.kept, with.pulses) << "with the stays every call is remembered";
  EXPECT_LT(without.kept, without.pulses) << "without them a call during a motion is lost";
  std::printf("delayed reaction, calls remembered: %d of %d with the stays, %d of %d without\n", with.kept, with.pulses,
              without.kept, without.pulses);
}

// The bound reaction's counter starts in a motionless step whenever a call finds none waiting, also
// when the controller answers at once: a beep chosen with a move would only sound on arrival, after
// the pulse, and the executor's new choice without the call forgets it. Every kept call is answered
// (the monitor checks the bound on the committed steps; here: a beep comes).
TEST(MissionBehaviour, ABoundReactionAnswersEveryPulseWithTheStaysAndLosesSomeWithout) {
  const std::vector<std::string> task = {"Robot starts in hall.", "Patrol kitchen and ward.",
                                         "After each time you have sensed call, do beep within 2 steps."};
  auto [with, without] = ablation(task, {"m_call_beep_wait", "beep"}, "", "beep");
  std::printf("bound reaction, calls answered: %d of %d with the stays, %d of %d without\n", with.kept, with.pulses,
              without.kept, without.pulses);
  ASSERT_GT(with.pulses, 15 * static_cast<int>(kPulseSeeds));
  EXPECT_EQ(with.kept, with.pulses) << "with the stays every call is answered or waits for its answer";
  EXPECT_EQ(with.answered, with.kept) << "a call waiting for its answer gets it (or waits still where the run ends)";
  EXPECT_LT(without.kept, without.pulses) << "without them a call during a motion is lost";
}

}  // namespace
}  // namespace mnemo::english
