// A memory-keeping patrol on the non-convex map under random short pulses: with the stay-there
// step no pulse is ever forgotten, without it some are (the executor reproduces Problem 2). And
// the outputs of a run: trace, summary and both SVGs, written and well-formed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "draw/outputs.hpp"
#include "fixtures.hpp"
#include "io/text_file.hpp"
#include "sim/simulate.hpp"

namespace mnemo::sim {
namespace {

Scenario pulses(double length) {
  return parse_scenario(R"({"duration": 150, "speed": 30, "start": {"region": "hall"},
      "events": [{"sensor": "order", "random": {"mean_gap": 6, "length": )" +
                            std::to_string(length) + "}}]}",
                        "pulses.json");
}

struct Count {
  int pulses = 0, forgotten = 0, set_at_once = 0;
};

// A pulse that rises while nothing is remembered is forgotten unless the memory rises or the robot
// commits to A (the goal the order asks for) before the first commit after the pulse ends.
Count count_forgetting(const SimulationResult& r, const Controller& c) {
  Count n;
  const int order = 0, m = 1;
  auto in_a = [&](int state) {
    const auto& v = c.states[static_cast<std::size_t>(state)].valuation;
    return !v[2] && v[3];
  };
  for (std::size_t k = 1; k < r.trace.size(); ++k) {
    if (!r.trace[k].values[order] || r.trace[k - 1].values[order] || r.trace[k - 1].values[m]) continue;
    ++n.pulses;
    n.set_at_once += r.trace[k].values[m] || in_a(r.trace[k].state);
    std::size_t e = k;
    while (e < r.trace.size() && r.trace[e].values[order]) ++e;
    bool remembered = false;
    for (std::size_t j = k; j < r.trace.size(); ++j) {
      remembered |= r.trace[j].values[m] || in_a(r.trace[j].state);
      if (remembered || (j >= e && r.trace[j].state != r.trace[j - 1].state)) break;
    }
    n.forgotten += !remembered;
  }
  return n;
}

TEST(Forgetting, WithTheStayThereNoPulseIsForgottenWithoutItSomeAre) {
  Count with, without;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SimulationOptions o;
    o.seed = seed;
    auto cs = test::memory_patrol_controller(true), cn = test::memory_patrol_controller(false);
    auto rs = simulate(cs, test::memory_patrol_model(), test::l_map(), pulses(0.15), o);
    auto rn = simulate(cn, test::memory_patrol_model(), test::l_map(), pulses(0.15), o);
    Count a = count_forgetting(rs, cs), b = count_forgetting(rn, cn);
    with.pulses += a.pulses, with.forgotten += a.forgotten, with.set_at_once += a.set_at_once;
    without.pulses += b.pulses, without.forgotten += b.forgotten;
    EXPECT_TRUE(rs.warnings.empty() && rn.warnings.empty());
  }
  EXPECT_GT(with.pulses, 50);
  EXPECT_EQ(with.forgotten, 0);
  EXPECT_EQ(with.set_at_once, with.pulses) << "the stay-there step commits in the tick the order is read";
  EXPECT_GT(without.forgotten, without.pulses / 5) << without.forgotten << " of " << without.pulses;
  std::cout << "[ forgetting ] with stay-there " << with.forgotten << "/" << with.pulses << ", without "
            << without.forgotten << "/" << without.pulses << "\n";
}

// Tags balanced, attribute quotes closed, text free of raw '<' and stray '&'.
bool well_formed_xml(const std::string& s, std::string& why) {
  std::vector<std::string> open;
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i] == '&') {
      std::size_t semi = s.find(';', i);
      std::string ent = semi == std::string::npos ? "" : s.substr(i, semi - i + 1);
      if (ent != "&amp;" && ent != "&lt;" && ent != "&gt;" && ent != "&quot;" && ent != "&apos;") return why = "bad entity at " + std::to_string(i), false;
      i = semi + 1;
      continue;
    }
    if (s[i] != '<') {
      ++i;
      continue;
    }
    if (s.compare(i, 2, "<?") == 0) {
      i = s.find("?>", i);
      if (i == std::string::npos) return why = "open <?", false;
      i += 2;
      continue;
    }
    std::size_t j = i + 1;
    bool quote = false;
    while (j < s.size() && (quote || s[j] != '>')) {
      if (s[j] == '"') quote = !quote;
      if (!quote && s[j] == '<') return why = "'<' inside a tag at " + std::to_string(j), false;
      ++j;
    }
    if (j >= s.size()) return why = "unclosed tag", false;
    std::string tag = s.substr(i + 1, j - i - 1);
    if (tag.empty()) return why = "empty tag", false;
    if (tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return why = "mismatched </" + tag.substr(1) + ">", false;
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
    }
    i = j + 1;
  }
  if (!open.empty()) return why = "unclosed <" + open.back() + ">", false;
  return true;
}

TEST(Outputs, TraceSummaryAndPicturesAreWrittenAndWellFormed) {
  auto c = test::memory_patrol_controller(true);
  auto map = test::l_map();
  SimulationOptions o;
  o.seed = 2;
  auto r = simulate(c, test::memory_patrol_model(), map, pulses(0.3), o);
  ASSERT_FALSE(r.memory_changes.empty());
  const std::string dir = ::testing::TempDir() + "/mnemo-sim-outputs";
  std::filesystem::remove_all(dir);
  auto files = draw::write_simulation_outputs(dir, r, map);
  ASSERT_EQ(files.size(), 4u);

  std::istringstream trace(read_text_file(dir + "/trace.jsonl"));
  std::string line;
  std::size_t lines = 0;
  while (std::getline(trace, line)) {
    auto j = nlohmann::json::parse(line);
    for (const char* key : {"t", "x", "y", "region", "state", "props"}) ASSERT_TRUE(j.contains(key)) << key;
    ASSERT_EQ(j["props"].size(), 4u);
    ++lines;
  }
  EXPECT_EQ(lines, r.trace.size());
  auto summary = nlohmann::json::parse(read_text_file(dir + "/summary.json"));
  ASSERT_EQ(summary["memory"].size(), 1u);
  EXPECT_EQ(summary["memory"][0]["name"], "m_order");
  EXPECT_EQ(summary["memory"][0]["set"].size() + summary["memory"][0]["reset"].size(), r.memory_changes.size());

  for (const char* svg : {"map.svg", "timeline.svg"}) {
    std::string text = read_text_file(dir + "/" + svg), why;
    EXPECT_TRUE(well_formed_xml(text, why)) << svg << ": " << why;
    EXPECT_NE(text.find(">A</text>"), std::string::npos) << svg << " marks the first event";
  }
  std::string map_text = read_text_file(dir + "/map.svg");
  EXPECT_NE(map_text.find(">hall</text>"), std::string::npos);
  EXPECT_NE(map_text.find("stroke-dasharray"), std::string::npos) << "the piece after the first event is dashed";
  EXPECT_NE(read_text_file(dir + "/timeline.svg").find(">memory m_order</text>"), std::string::npos);
  // no temporary files left beside the outputs
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 4);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Over a decomposed map: the original regions with their names, every piece faintly, the
// locative's area outlined once around its pieces (not along the border between them).
TEST(Outputs, TheMapOfARunOverPiecesShowsTheOriginalRegionsAndThePieces) {
  auto d = test::overlap_decomposition();
  d.names.push_back({"near$others$10", "within 10 of others", true, {}, {2, 3}});
  const auto places = places_of(d);
  SimulationOptions o;
  o.places = &places;
  auto r = simulate(test::walk_controller(), test::walk_model(), d.pieces,
                    parse_scenario(R"({"duration": 20, "speed": 40, "start": {"region": "A"}})", "walk.json"), o);
  const std::string dir = ::testing::TempDir() + "/mnemo-sim-pieces";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(draw::write_simulation_outputs(dir, r, d).size(), 4u);
  const std::string svg = read_text_file(dir + "/map.svg");
  std::string why;
  EXPECT_TRUE(well_formed_xml(svg, why)) << why;
  EXPECT_EQ(count(svg, "class=\"region\""), 2u) << "the original A and B, not the pieces";
  EXPECT_NE(svg.find(">A</text>"), std::string::npos);
  EXPECT_NE(svg.find(">B</text>"), std::string::npos);
  EXPECT_EQ(count(svg, "class=\"piece\""), 4u);
  EXPECT_NE(svg.find(">A &amp; B</text>"), std::string::npos) << "the piece A & B labelled (faintly)";
  EXPECT_EQ(count(svg, "class=\"locative\""), 1u);
  EXPECT_NE(svg.find(">within 10 of others</text>"), std::string::npos);
  // The outline of B's piece and others' piece without the edge x = 160 between them: 6 segments.
  std::size_t at = svg.find("class=\"locative\" d=\"");
  ASSERT_NE(at, std::string::npos);
  std::string outline = svg.substr(at, svg.find('"', at + 22) - at);
  EXPECT_EQ(count(outline, "M"), 6u) << outline;
  const std::string timeline = read_text_file(dir + "/timeline.svg");
  EXPECT_TRUE(well_formed_xml(timeline, why)) << why;
  EXPECT_NE(timeline.find(">in A</text>"), std::string::npos) << "the timeline speaks in the user's names";
  EXPECT_NE(timeline.find(">in within 10 of others</text>"), std::string::npos);
  const auto summary = nlohmann::json::parse(read_text_file(dir + "/summary.json"));
  EXPECT_EQ(summary["arrivals"][0]["region"], "A") << "the start, in the piece labelled A";
}

TEST(Outputs, TenSimulatedMinutesRunAtAnyRateAndKeepTheirLength) {
  auto c = test::memory_patrol_controller(true);
  Scenario sc = pulses(0.2);
  SimulationOptions o;
  o.duration = 600;
  auto r = simulate(c, test::memory_patrol_model(), test::l_map(), sc, o);
  EXPECT_EQ(r.trace.size(), 600u * 20 + 1);
  EXPECT_DOUBLE_EQ(r.trace.back().time, 600);
  std::cout << "[ speed ] 600 simulated s in " << r.wall_seconds << " s of wall time\n";
}

}  // namespace
}  // namespace mnemo::sim
