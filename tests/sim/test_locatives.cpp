// The demonstration issue #6 asks for: a robot told `always not between A and B` never enters that
// area in simulation, checked geometrically against the area computed here from the ORIGINAL map
// (the convex hull of A and B, minus A and B), independently of the decomposition the controller
// runs on; and, so that the check can fail, the same task without that sentence does drive through
// it (its shortest way from north to south is the gap). Also: tasks over the free space of corpus
// maps (`others`) reach their goals.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "english/compile.hpp"
#include "exec/task_model.hpp"
#include "io/text_file.hpp"
#include "ltlmop/region_map.hpp"
#include "sim/geometry.hpp"
#include "sim/places.hpp"
#include "sim/simulate.hpp"
#include "synth/synthesis.hpp"

namespace mnemo {
namespace {

namespace bg = boost::geometry;
const std::string kExample = std::string(MNEMO_SOURCE_DIR) + "/examples/locatives/";

struct Task {
  english::CompiledTask task;
  Controller controller;
  std::vector<sim::Place> places;

  explicit Task(const std::string& spec) {
    task = english::compile_task(spec);
    SynthesisResult s = synthesize(task.spec, {InitSemantics::Robotics, true});
    if (!s.realizable || !s.controller) throw std::runtime_error(spec + " should be realizable");
    controller = std::move(*s.controller);
    places = sim::places_of(task.decomposition);
  }

  sim::SimulationResult simulate(const std::string& scenario, std::uint64_t seed) const {
    sim::SimulationOptions options;
    options.spec = &task.spec;
    options.seed = seed;
    options.places = &places;
    return sim::simulate(controller, task_execution_model(task), task.decomposition.pieces,
                         sim::parse_scenario(scenario, "scenario.json"), options);
  }
};

// The original map's areas, as a user reads the task: between A and B, and the pond.
struct Areas {
  sim::BPolygon a, b, hull, pond;
  explicit Areas(const std::string& regions) {
    const auto map = ltlmop::read_region_map(regions);
    auto polygon = [&](const std::string& name) {
      sim::BPolygon p;
      for (const auto& q : map.regions.at(static_cast<std::size_t>(map.find(name))).outline) bg::append(p.outer(), sim::BPoint(q.x, q.y));
      bg::correct(p);
      return p;
    };
    a = polygon("A"), b = polygon("B"), pond = polygon("pond");
    bg::model::multi_point<sim::BPoint> corners;
    for (const auto* p : {&a, &b})
      for (const auto& q : p->outer()) bg::append(corners, q);
    bg::convex_hull(corners, hull);
  }
  bool strictly_between(const sim::BPoint& p) const {
    return bg::within(p, hull) && !bg::covered_by(p, a) && !bg::covered_by(p, b);
  }
};

// Every position along the driven path: each tick's, and points between consecutive ticks.
template <typename F>
void for_each_position(const sim::SimulationResult& r, F f) {
  for (std::size_t k = 0; k < r.trace.size(); ++k) {
    const Pose now = r.trace[k].pose, before = k == 0 ? now : r.trace[k - 1].pose;
    for (int i = 1; i <= 8; ++i)
      f(sim::BPoint(before.x + (now.x - before.x) * i / 8, before.y + (now.y - before.y) * i / 8), r.trace[k].time);
  }
}

const char* const kScenario = R"({"duration": 300, "speed": 40, "start": {"region": "north"}, "events": [
    {"sensor": "visitor", "random": {"mean_gap": 10, "length": 0.5}},
    {"sensor": "visitor", "while_in": "others", "from": 100, "to": 120}]})";

TEST(Locatives, TheRobotNeverEntersTheAreaBetweenAAndB) {
  Task run(kExample + "locatives.spec");
  Areas areas(kExample + "locatives.regions");
  ASSERT_GT(run.task.decomposition.piece_count(), 5) << "between, the ring around the pond and others are pieces";
  std::size_t samples = 0, near_pond = 0, north_south = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto r = run.simulate(kScenario, seed);
    EXPECT_TRUE(r.violations.empty());
    EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
    ASSERT_EQ(r.num_goals, 2u);
    EXPECT_GE(r.goals.size(), 10u) << "north and south are visited again and again (the robot goes around)";
    north_south += r.goals.size();
    bool inside = false;
    for_each_position(r, [&](const sim::BPoint& p, double t) {
      ++samples;
      if (areas.strictly_between(p) && !inside) {
        ADD_FAILURE() << "at t=" << t << " the robot is between A and B, at (" << p.x() << ", " << p.y() << ")";
        inside = true;
      }
      near_pond += bg::distance(p, areas.pond) < 30;
    });
  }
  EXPECT_EQ(near_pond, 0u) << "never within 30 of the pond";
  std::cout << "[ locatives ] " << samples << " positions sampled over 8 x 300 s, none between A and B; " << north_south
            << " goals reached\n";
}

TEST(Locatives, WithoutTheSentenceTheRobotTakesTheGap) {
  // The same task, the `Always not between A and B.` sentence left out, next to a copy of the map.
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "mnemo-locatives-control";
  std::filesystem::create_directories(dir);
  std::string spec = read_text_file(kExample + "locatives.spec");
  const std::string sentence = "Always not between A and B.\n";
  ASSERT_NE(spec.find(sentence), std::string::npos);
  spec.erase(spec.find(sentence), sentence.size());
  write_text_file((dir / "locatives.spec").string(), spec);
  write_text_file((dir / "locatives.regions").string(), read_text_file(kExample + "locatives.regions"));

  Task run((dir / "locatives.spec").string());
  Areas areas(kExample + "locatives.regions");
  const auto r = run.simulate(kScenario, 1);
  EXPECT_TRUE(r.violations.empty());
  std::size_t between = 0;
  for_each_position(r, [&](const sim::BPoint& p, double) { between += areas.strictly_between(p); });
  EXPECT_GT(between, 0u) << "the gap is the short way between the goals: the unconstrained robot drives through it";
  std::cout << "[ locatives ] without the sentence " << between << " sampled positions between A and B\n";
}

// Corpus tasks whose regions meet only through the free space: a short run over the pieces (with
// `others`) reaches every goal.
TEST(Locatives, TasksOverTheFreeSpaceOfCorpusMapsReachTheirGoals) {
  const std::filesystem::path corpus = std::filesystem::path(MNEMO_SHARED_DIR) / "corpus" / "ltlmop";
  const auto meals = corpus / "DeliverMeals" / "meals.spec", waiter = corpus / "robotWaiter" / "robotWaiter.spec";
  if (!std::filesystem::exists(meals) || !std::filesystem::exists(waiter)) GTEST_SKIP() << "no LTLMoP corpus under MNEMO_SHARED_DIR";
  {
    Task run(meals.string());
    ASSERT_GE(sim::find_place(run.places, "others"), 0);
    const auto r = run.simulate(R"({"duration": 120, "start": {"region": "kitchen"}})", 0);
    EXPECT_TRUE(r.violations.empty());
    ASSERT_EQ(r.num_goals, 1u);
    EXPECT_FALSE(r.goals.empty()) << "DeliverMeals delivers to r1 and r2";
    const auto& others = run.places[static_cast<std::size_t>(sim::find_place(run.places, "others"))];
    bool crossed = false;
    for (const auto& row : r.trace) crossed |= others.contains(row.region);
    EXPECT_TRUE(crossed) << "the rooms meet only through the free space";
  }
  {
    Task run(waiter.string());
    const auto r = run.simulate(R"({"duration": 120, "start": {"region": "kitchen"}, "events": [
        {"sensor": "food_ready", "random": {"mean_gap": 5, "length": 1}},
        {"sensor": "cam_order", "random": {"mean_gap": 20, "length": 0.5}},
        {"sensor": "jim_order", "random": {"mean_gap": 20, "length": 0.5}}]})",
                                3);
    EXPECT_TRUE(r.violations.empty());
    std::vector<int> reached(r.num_goals, 0);
    for (const auto& g : r.goals) ++reached[static_cast<std::size_t>(g.goal)];
    for (std::size_t g = 0; g < reached.size(); ++g) EXPECT_GT(reached[g], 0) << "robotWaiter's goal " << g;
  }
}

}  // namespace
}  // namespace mnemo
