// The restaurant of the paper (Fig. 4), examples/restaurant/restaurant.regions: its floor plan
// must give the intended graph, whether read from Transitions or computed from the geometry.
#include <set>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <gtest/gtest.h>

#include "io/text_file.hpp"
#include "ltlmop/region_encoding.hpp"
#include "ltlmop/region_map.hpp"

namespace mnemo::ltlmop {
namespace {

namespace bg = boost::geometry;
using BgPolygon = bg::model::polygon<bg::model::d2::point_xy<double>>;

const std::string kPath = std::string(MNEMO_SOURCE_DIR) + "/examples/restaurant/restaurant.regions";

using PairSet = std::set<std::pair<std::string, std::string>>;

const PairSet kIntended = {
    {"check_in_desk", "entrance"}, {"check_in_desk", "room3"}, {"check_in_desk", "kitchen"},
    {"room1", "room2"},            {"room2", "room3"},         {"kitchen", "room1"},
    {"kitchen", "room2"},          {"kitchen", "room3"},       {"kitchen", "loading_dock"},
};

PairSet proposition_pairs(const RegionMap& m) {
  PairSet out;
  for (const auto& a : m.adjacency) {
    if (a.first == m.boundary || a.second == m.boundary) continue;
    out.insert(std::minmax(m.regions[a.first].name, m.regions[a.second].name));
  }
  return out;
}

BgPolygon polygon(const Region& r) {
  BgPolygon p;
  for (const auto& q : r.outline) bg::append(p.outer(), bg::model::d2::point_xy<double>(q.x, q.y));
  bg::correct(p);
  return p;
}

TEST(RestaurantMap, HasThePapersRegions) {
  RegionMap m = read_region_map(kPath);
  std::vector<std::string> names;
  for (int i : m.proposition_regions()) names.push_back(m.regions[i].name);
  EXPECT_EQ(names, (std::vector<std::string>{"entrance", "check_in_desk", "kitchen", "loading_dock", "room1",
                                             "room2", "room3"}));
  ASSERT_GE(m.boundary, 0);
  std::set<std::array<int, 3>> colors;
  for (const auto& r : m.regions) colors.insert(r.color);
  EXPECT_EQ(colors.size(), m.regions.size());  // distinct colours
}

TEST(RestaurantMap, TransitionsAndGeometryGiveTheIntendedGraph) {
  RegionMap given = read_region_map(kPath);
  EXPECT_EQ(proposition_pairs(given), kIntended);
  std::string text = read_text_file(kPath);
  text.resize(text.find("\nTransitions:") + 1);
  RegionMap computed = parse_region_map(text, kPath);
  EXPECT_EQ(proposition_pairs(computed), kIntended);
  // Every proposition region touches the outer limit or not, the same either way.
  EXPECT_EQ(given.adjacency.size(), computed.adjacency.size());
}

TEST(RestaurantMap, RegionsTileTheBoundary) {
  RegionMap m = read_region_map(kPath);
  BgPolygon boundary = polygon(m.regions[m.boundary]);
  auto props = m.proposition_regions();
  for (int i : props) {
    BgPolygon p = polygon(m.regions[i]);
    EXPECT_TRUE(bg::is_valid(p)) << m.regions[i].name;
    EXPECT_GT(bg::area(p), 0) << m.regions[i].name;
    EXPECT_TRUE(bg::covered_by(p, boundary)) << m.regions[i].name;
  }
  // The regions tile the building: every point of the boundary lies in exactly one region, so no
  // free space is left over for a decomposition to turn into an "others" region. Sampled at the
  // centres of a 5-unit grid (every coordinate of the map is a multiple of 10, so no sample falls
  // on a border).
  std::vector<BgPolygon> polygons;
  for (int i : props) polygons.push_back(polygon(m.regions[i]));
  for (double x = 2.5; x < 600; x += 5) {
    for (double y = 2.5; y < 400; y += 5) {
      int inside = 0;
      for (const auto& p : polygons) inside += bg::within(bg::model::d2::point_xy<double>(x, y), p);
      bool in_building = bg::within(bg::model::d2::point_xy<double>(x, y), boundary);
      ASSERT_EQ(inside, in_building ? 1 : 0) << x << "," << y;
    }
  }
}

TEST(RestaurantMap, RobotCanReachEveryRegionFromTheEntrance) {
  RegionMap m = read_region_map(kPath);
  Gr1Spec spec;
  RegionEncoding enc(m, spec);
  const int k = static_cast<int>(enc.region_names().size());
  std::vector<bool> seen(k);
  std::vector<int> todo{enc.find("entrance")};
  seen[todo[0]] = true;
  while (!todo.empty()) {
    int r = todo.back();
    todo.pop_back();
    for (int n : enc.neighbours(r))
      if (!seen[n]) seen[n] = true, todo.push_back(n);
  }
  for (int r = 0; r < k; ++r) EXPECT_TRUE(seen[r]) << enc.region_names()[r];
  EXPECT_EQ(enc.bit_vars().size(), 3u);
}

}  // namespace
}  // namespace mnemo::ltlmop
