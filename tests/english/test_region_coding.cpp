// `use_region_bit_encoding: False` end to end (ltlmop/region_encoding.hpp, RegionCoding::OnePerRegion):
// one system proposition per piece, named as the region, instead of the bits; the verdict of every
// corpus task and every example is the same with both codings (they name the same positions, so a
// differing verdict is a bug in one of them); a controller synthesized without bits decodes, state by
// state, to exactly one place with the executor's model (exec/execution_model.hpp) and the analysis'
// (analysis/problem.hpp), and `mnemo simulate` of the restaurant with the option flipped in its .spec
// visits the same kinds of places (a dining room may be another) and reaches every goal of the
// story, as it does on bits.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/problem.hpp"
#include "english/compile.hpp"
#include "exec/task_model.hpp"
#include "synth/synthesis.hpp"
#include "support/child.hpp"
#include "support/temp_folder.hpp"
#include "task_files.hpp"

namespace mnemo::english {
namespace {

namespace fs = std::filesystem;

bool realizable(const CompiledTask& t) { return synthesize(t.spec, {InitSemantics::Robotics, false}).realizable; }

CompileOptions coded(bool bits) {
  CompileOptions o;
  o.region_bits = bits;
  return o;
}

std::vector<std::string> tasks() {
  std::vector<std::string> out;
  for (const char* root : {MNEMO_SOURCE_DIR "/examples", MNEMO_SHARED_DIR "/corpus/ltlmop"}) {
    std::error_code ec;
    if (!fs::is_directory(root, ec)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root))
      if (e.is_regular_file() && e.path().extension() == ".spec") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RegionCoding, OnePropositionPerPieceNamedAsTheRegion) {
  CompiledTask bits = compile_task(testing::restaurant_dir() + "/restaurant.spec", coded(true));
  CompiledTask props = compile_task(testing::restaurant_dir() + "/restaurant.spec", coded(false));
  EXPECT_TRUE(bits.region_props.empty());
  ASSERT_EQ(props.region_props, props.regions);  // the restaurant's regions are identifiers, one piece each
  EXPECT_FALSE(props.spec.find("bit0"));
  for (const auto& r : props.region_props) {
    auto v = props.spec.find(r);
    ASSERT_TRUE(v) << r;
    EXPECT_EQ(props.spec.variables[static_cast<std::size_t>(*v)].owner, Owner::Sys);
  }
  EXPECT_EQ(props.spec.outputs().size(), bits.spec.outputs().size() - 3 + props.regions.size());  // 3 bits for 8 rooms
}

// Corpus maps are decomposed into pieces with labels such as "others 2": those are named p<k+1>.
TEST(RegionCoding, PiecesThatAreNoIdentifierAreNamedAsLtlmopNamesThem) {
  CompiledTask t = compile_task(MNEMO_SOURCE_DIR "/examples/locatives/locatives.spec", coded(false));
  ASSERT_EQ(t.region_props.size(), t.regions.size());
  bool some_renamed = false;
  for (std::size_t k = 0; k < t.regions.size(); ++k) {
    if (t.region_props[k] == t.regions[k]) continue;
    EXPECT_EQ(t.region_props[k], decompose::Decomposition::ltlmop_piece_name(static_cast<int>(k))) << t.regions[k];
    some_renamed = true;
  }
  EXPECT_TRUE(some_renamed) << "the locatives example has pieces such as 'near pond'";
  std::set<std::string> distinct(t.region_props.begin(), t.region_props.end());
  EXPECT_EQ(distinct.size(), t.region_props.size());
}

TEST(RegionCoding, SameVerdictWithBothCodingsOnEveryTask) {
  int compared = 0;
  for (const auto& path : tasks()) {
    SCOPED_TRACE(path);
    CompiledTask bits = compile_task(path, coded(true));
    CompiledTask props = compile_task(path, coded(false));
    ASSERT_EQ(props.region_props.size(), props.regions.size());
    EXPECT_EQ(realizable(bits), realizable(props));
    ++compared;
  }
  EXPECT_GE(compared, 8) << "the examples alone have 9 tasks";
  if (!fs::is_directory(MNEMO_SHARED_DIR "/corpus/ltlmop")) GTEST_SKIP() << "no LTLMoP corpus in " MNEMO_SHARED_DIR;
}

// Every state of the controller is in exactly one place, read alike by the executor and the analysis,
// and every transition keeps to the map's adjacency.
TEST(RegionCoding, ControllerStatesDecodeToOnePlace) {
  CompiledTask task = compile_task(testing::restaurant_dir() + "/restaurant.spec", coded(false));
  SynthesisResult r = synthesize(task.spec, {InitSemantics::Robotics, true});
  ASSERT_TRUE(r.realizable);
  ASSERT_TRUE(r.controller);
  const Controller& c = *r.controller;
  ResolvedModel model(task_execution_model(task), c);
  analysis::Problem problem = analysis::problem_from_task(task);
  const ltlmop::RegionMap& pieces = task.decomposition.pieces;
  std::set<std::pair<int, int>> adjacent;
  for (const auto& a : pieces.adjacency) adjacent.insert({a.first, a.second}), adjacent.insert({a.second, a.first});
  std::set<int> visited;
  for (const auto& s : c.states) {
    const int here = model.region(s.valuation);
    ASSERT_GE(here, 0);
    visited.insert(here);
    EXPECT_EQ(problem.region_of(s.valuation), pieces.regions[static_cast<std::size_t>(here)].name);
    for (int next : s.successors) {
      const int there = model.region(c.states[static_cast<std::size_t>(next)].valuation);
      EXPECT_TRUE(there == here || adjacent.count({here, there})) << here << " -> " << there;
    }
  }
  EXPECT_EQ(visited.size(), task.regions.size()) << "the restaurant's controller goes everywhere";
  // And the executor's start in a region sets exactly that region's proposition.
  for (int code = 0; code < static_cast<int>(task.regions.size()); ++code) {
    auto values = model.region_code(task.decomposition.piece_region[static_cast<std::size_t>(code)]);
    ASSERT_TRUE(values);
    int on = 0;
    for (const auto& [column, value] : *values) on += value;
    EXPECT_EQ(on, 1);
  }
}

// The restaurant's .spec with `use_region_bit_encoding:` set to `value` (and `convexify: True` when
// asked), beside a copy of its map.
std::string restaurant_copy(const fs::path& dir, const std::string& value, bool convex = false) {
  fs::create_directories(dir);
  for (const char* f : {"restaurant.regions", "story.json"})
    fs::copy_file(testing::restaurant_dir() + "/" + f, dir / f, fs::copy_options::overwrite_existing);
  std::ifstream in(testing::restaurant_dir() + "/restaurant.spec");
  std::ostringstream text;
  text << in.rdbuf();
  std::string spec = text.str();
  const std::string option = "use_region_bit_encoding: True";
  auto at = spec.find(option);
  if (at == std::string::npos) throw std::runtime_error("restaurant.spec no longer says " + option);
  spec.replace(at, option.size(), "use_region_bit_encoding: " + value);
  // The restaurant's rooms are convex; its free space (`others`, once decomposed) is not.
  if (convex) spec.replace(spec.find("decompose: False"), 16, "decompose: True\nconvexify: True");
  std::ofstream(dir / "restaurant.spec") << spec;
  return (dir / "restaurant.spec").string();
}

nlohmann::json simulate_summary(const fs::path& dir, const std::string& value, bool convex = false) {
  const std::string spec = restaurant_copy(dir, value, convex);
  auto run = test_support::Child::start({MNEMO_BINARY, "simulate", spec, "--scenario", (dir / "story.json").string(), "--out",
                                         (dir / "out").string(), "--seed", "1"},
                                        (dir / "log").string(), (dir / "err").string());
  EXPECT_EQ(run.wait(300), 0) << run.err();
  std::ifstream summary(dir / "out" / "summary.json");
  if (!summary) return nlohmann::json::object();
  return nlohmann::json::parse(summary);
}

TEST(RegionCoding, TheRestaurantSimulatesAlikeWithoutBits) {
  const test_support::TempDir dir("mnemo-region-coding");
  const nlohmann::json on_bits = simulate_summary(dir / "bits", "True");
  const nlohmann::json one_each = simulate_summary(dir / "props", "False");
  for (const auto* s : {&on_bits, &one_each}) {
    ASSERT_TRUE(s->contains("arrivals") && s->contains("goals"));
    EXPECT_TRUE(s->at("violations").empty());
  }
  // Kinds of places: the two controllers may serve different dining rooms (the task's group).
  auto places = [](const nlohmann::json& s) {
    std::set<std::string> out;
    for (const auto& a : s.at("arrivals")) {
      std::string name = a.at("region").get<std::string>();
      out.insert(name.rfind("room", 0) == 0 ? "dining_rooms" : name);
    }
    return out;
  };
  EXPECT_EQ(places(one_each), places(on_bits));
  EXPECT_EQ(places(one_each).size(), 5u) << "the story sends the robot to the desk, the dock, the kitchen, a room";
  ASSERT_EQ(one_each.at("goals").size(), on_bits.at("goals").size());
  for (const auto& g : one_each.at("goals")) {
    bool after_start = false;
    for (const auto& t : g.at("reached")) after_start = after_start || t.get<double>() > 0;
    EXPECT_TRUE(after_start) << g.at("text");
  }
}

// The locatives example (examples/locatives) with `convexify: True` and the bit coding `value`,
// copied into dir.
std::string convex_locatives(const fs::path& dir, const std::string& value) {
  const fs::path from = fs::path(MNEMO_SOURCE_DIR) / "examples" / "locatives";
  fs::create_directories(dir);
  for (const char* f : {"locatives.regions", "scenario.json"}) fs::copy_file(from / f, dir / f, fs::copy_options::overwrite_existing);
  std::ifstream in(from / "locatives.spec");
  std::ostringstream text;
  text << in.rdbuf();
  std::string spec = text.str();
  const std::string option = "use_region_bit_encoding: True";
  auto at = spec.find(option);
  if (at == std::string::npos) throw std::runtime_error("locatives.spec no longer says " + option);
  spec.replace(at, option.size(), "use_region_bit_encoding: " + value + "\nconvexify: True");
  std::ofstream(dir / "locatives.spec") << spec;
  return (dir / "locatives.spec").string();
}

// convexify: True end to end: the restaurant's rooms are convex already (nothing changes); the
// locatives example's pieces are cut into convex ones, each labelled by its piece (a name means all
// its parts), the task stays realizable and `mnemo simulate` moves the robot through the convex
// pieces to every goal of its scenario, on bits and without.
TEST(RegionCoding, ConvexifiedTasksRunToTheirGoals) {
  const test_support::TempDir dir("mnemo-convex");
  CompiledTask restaurant = compile_task(restaurant_copy(dir / "restaurant", "True", true));
  EXPECT_EQ(restaurant.regions, compile_task(testing::restaurant_dir() + "/restaurant.spec").regions);
  CompiledTask plain = compile_task(MNEMO_SOURCE_DIR "/examples/locatives/locatives.spec");
  CompiledTask convex = compile_task(convex_locatives(dir / "compile", "True"));
  EXPECT_TRUE(convex.warnings.empty());
  EXPECT_GT(convex.regions.size(), plain.regions.size()) << "the locatives' pieces are not all convex";
  ASSERT_EQ(convex.decomposition.names.size(), plain.decomposition.names.size());
  for (const auto& piece : convex.decomposition.pieces.regions) EXPECT_TRUE(piece.holes.empty()) << piece.name;
  EXPECT_EQ(realizable(convex), realizable(plain));
  for (const char* value : {"True", "False"}) {
    SCOPED_TRACE(value);
    const fs::path run = dir / value;
    const std::string spec = convex_locatives(run, value);
    auto sim = test_support::Child::start({MNEMO_BINARY, "simulate", spec, "--scenario", (run / "scenario.json").string(),
                                           "--out", (run / "out").string(), "--seed", "1"},
                                          (run / "log").string(), (run / "err").string());
    ASSERT_EQ(sim.wait(300), 0) << sim.err();
    std::ifstream in(run / "out" / "summary.json");
    const nlohmann::json s = nlohmann::json::parse(in);
    EXPECT_TRUE(s.at("violations").empty());
    ASSERT_FALSE(s.at("goals").empty());
    for (const auto& g : s.at("goals")) {
      bool after_start = false;
      for (const auto& t : g.at("reached")) after_start = after_start || t.get<double>() > 0;
      EXPECT_TRUE(after_start) << g.at("text");
    }
  }
}

}  // namespace
}  // namespace mnemo::english
