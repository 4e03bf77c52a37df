// The user's places over a decomposed map (sim/places.hpp): a scenario's region conditions name
// the user's regions, hold in any of their pieces, count entries into the name (not into each
// piece), and unknown names are told with the user's names, not the pieces' labels; the reports
// name pieces by label and count visits per name.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "fixtures.hpp"
#include "sim/geometry.hpp"
#include "sim/places.hpp"
#include "sim/report.hpp"
#include "sim/scenario.hpp"
#include "sim/simulate.hpp"

namespace mnemo::sim {
namespace {

ExecutionModel ping_model() {
  ExecutionModel m;
  m.sensors = {"ping"};
  return m;
}

TEST(Places, EachNameStandsForItsPiecesInThePiecesMap) {
  const auto d = test::overlap_decomposition();
  const auto places = places_of(d);
  ASSERT_EQ(places.size(), 3u);
  EXPECT_EQ(places[0].regions, (std::vector<int>{1, 2}));
  EXPECT_EQ(places[1].regions, (std::vector<int>{2, 3}));
  EXPECT_EQ(places[2].regions, (std::vector<int>{4}));
  EXPECT_TRUE(places[1].contains(2) && !places[1].contains(1));
  EXPECT_EQ(find_place(places, "others"), 2);
  EXPECT_EQ(find_place(places, "A & B"), -1) << "a piece's label is not a user's name";
  // A map that was not decomposed: one place per proposition region.
  const auto plain = places_of_map(test::l_map());
  ASSERT_EQ(plain.size(), 3u);
  EXPECT_EQ(plain[2].name, "B");
  EXPECT_EQ(plain[2].regions, (std::vector<int>{3}));
}

TEST(Places, ALocativeIsFoundByItsTaskNameAndByItsText) {
  auto d = test::overlap_decomposition();
  d.names.push_back({"between$A$and$B$", "between A and B", true, {}, {1}});
  const auto places = places_of(d);
  EXPECT_EQ(find_place(places, "between A and B"), 3);
  EXPECT_EQ(find_place(places, "between$A$and$B$"), 3);
}

TEST(Places, ARegionConditionHoldsInAnyPieceAndAnEntryIsIntoTheName) {
  const auto d = test::overlap_decomposition();
  MapGeometry geo(d.pieces);
  Scenario sc = parse_scenario(R"({"events": [
      {"sensor": "ping", "while_in": "B", "from": 0, "to": 100},
      {"sensor": "ping", "on_entry": "A", "length": 1}]})",
                               "s.json");
  check_scenario(sc, ping_model(), geo, places_of(d));
  EXPECT_EQ(sc.events[0].regions, (std::vector<int>{2, 3}));
  ScenarioSensors s(sc, 0, 1000);
  // Times far apart so that each on_entry pulse (1 s) is over before the next step.
  s.advance(0, 1);  // the start, in A: an entry
  EXPECT_TRUE(s.value("ping"));
  s.advance(10, 1);
  EXPECT_FALSE(s.value("ping")) << "in A alone: not in B, the pulse is over";
  s.advance(20, 2);  // into A & B: in B; still in A, so no entry into A
  EXPECT_TRUE(s.value("ping"));
  s.advance(30, 3);  // B only
  EXPECT_TRUE(s.value("ping"));
  s.advance(40, 4);  // others
  EXPECT_FALSE(s.value("ping"));
  s.advance(200, 2);  // back into A (and B, but the window is over): a new entry into A
  EXPECT_TRUE(s.value("ping"));
  s.advance(200.5, 1);  // within A: the pulse runs on, no new one
  EXPECT_TRUE(s.value("ping"));
  s.advance(201.5, 1);
  EXPECT_FALSE(s.value("ping")) << "one pulse for the entry at t=200, none for the move inside A";
}

TEST(Places, UnknownRegionNamesAreToldWithTheUsersNames) {
  const auto d = test::overlap_decomposition();
  MapGeometry geo(d.pieces);
  Scenario sc = parse_scenario(R"({"events": [{"sensor": "ping", "while_in": "Bb"}]})", "s.json");
  try {
    check_scenario(sc, ping_model(), geo, places_of(d));
    FAIL() << "an unknown region was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic().where.line, 1);
    EXPECT_EQ(e.diagnostic().where.column, 44);  // at "Bb"
    std::string notes;
    for (const auto& n : e.diagnostic().notes) notes += n + "\n";
    EXPECT_NE(notes.find("did you mean 'B'?"), std::string::npos) << notes;
    EXPECT_NE(notes.find("A, B, others"), std::string::npos) << notes;
    EXPECT_EQ(notes.find("A & B"), std::string::npos) << "no piece label among the names: " << notes;
  }
  Scenario piece = parse_scenario(R"({"start": {"region": "A & B"}})", "s.json");
  EXPECT_THROW(check_scenario(piece, ping_model(), geo, places_of(d)), InputError);
}

TEST(Places, TheStartInARegionIsInItsLargestPiece) {
  const auto d = test::overlap_decomposition();
  MapGeometry geo(d.pieces);
  Scenario sc = parse_scenario(R"({"start": {"region": "B"}})", "s.json");
  Pose start = check_scenario(sc, ping_model(), geo, places_of(d));
  EXPECT_EQ(geo.locate(start), 3) << "B's own piece (6000) is larger than A & B (4000)";
}

TEST(Places, AWalkOverThePiecesIsReportedByLabelAndCountedPerName) {
  const auto d = test::overlap_decomposition();
  const auto places = places_of(d);
  SimulationOptions o;
  o.places = &places;
  Scenario sc = parse_scenario(R"({"duration": 60, "speed": 40, "start": {"region": "A"}})", "walk.json");
  SimulationResult r = simulate(test::walk_controller(), test::walk_model(), d.pieces, sc, o);
  ASSERT_TRUE(r.warnings.empty());
  std::set<int> seen;
  for (const auto& row : r.trace) seen.insert(row.region);
  EXPECT_EQ(seen, (std::set<int>{1, 2, 3, 4})) << "the robot drives through every piece";

  std::string trace = trace_jsonl(r, d.pieces);
  bool both = false;
  for (std::size_t at = 0, end; (end = trace.find('\n', at)) != std::string::npos; at = end + 1) {
    auto line = nlohmann::json::parse(trace.substr(at, end - at));
    if (line["region"] == "A & B") {
      EXPECT_EQ(line["in"], (nlohmann::json{"A", "B"}));
      both = true;
    }
  }
  EXPECT_TRUE(both);
  auto summary = nlohmann::json::parse(summary_json(r, d.pieces));
  ASSERT_EQ(summary["places"].size(), 3u);
  const auto& a = summary["places"][0];
  const auto& others = summary["places"][2];
  EXPECT_EQ(a["name"], "A");
  EXPECT_EQ(a["pieces"], 2);
  // A is entered once at the start and once per return from B: never on the move A -> A & B.
  std::size_t returns = 0;
  for (std::size_t k = 1; k < r.trace.size(); ++k) returns += r.trace[k].region == 2 && r.trace[k - 1].region == 3;
  EXPECT_EQ(a["arrivals"].size(), 1 + returns);
  EXPECT_GT(others["arrivals"].size(), 0u);
  std::size_t arrivals_in_pieces = summary["arrivals"].size();
  EXPECT_GT(arrivals_in_pieces, a["arrivals"].size() + others["arrivals"].size()) << "pieces are arrived at more often";
  double total = 0;
  for (const auto& p : summary["places"]) total += p["seconds"].get<double>();
  EXPECT_GT(total, 60.0) << "A & B counts for A and for B";
  EXPECT_NE(summary_text(r, d.pieces).find("visited: A "), std::string::npos);
}

}  // namespace
}  // namespace mnemo::sim
