// The motion controller on real LTLMoP maps (the corpus in MNEMO_SHARED_DIR and the restaurant):
// from random points of every region to every neighbour, the driven path, sampled densely, stays in
// the region and its target and touches no obstacle.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "ltlmop/region_map.hpp"
#include "sim/geometry.hpp"
#include "sim/robot.hpp"

namespace mnemo::sim {
namespace {

std::vector<std::string> maps() {
  std::vector<std::string> out = {std::string(MNEMO_SOURCE_DIR) + "/examples/restaurant/restaurant.regions"};
  const std::filesystem::path corpus = std::filesystem::path(MNEMO_SHARED_DIR) / "corpus" / "ltlmop";
  if (std::filesystem::is_directory(corpus))
    for (const auto& e : std::filesystem::recursive_directory_iterator(corpus))
      if (e.path().extension() == ".regions") out.push_back(e.path().string());
  std::sort(out.begin() + 1, out.end());
  return out;
}

Pose random_point(const MapGeometry& geo, int region, std::mt19937_64& rng) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& p : geo.polygon(region).outer())
    x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y()), x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
  std::uniform_real_distribution<double> x(x0, x1), y(y0, y1);
  for (int k = 0; k < 10000; ++k) {
    Pose p{x(rng), y(rng)};
    if (geo.strictly_inside(p, region)) return p;
  }
  return geo.interior_point(region);
}

TEST(RealMaps, EveryMoveBetweenNeighboursStaysInTheTwoRegions) {
  const auto files = maps();
  if (files.size() == 1) std::cout << "[ note ] no corpus under MNEMO_SHARED_DIR: only the restaurant's map\n";
  std::mt19937_64 rng(99);
  int moves = 0;
  for (const auto& file : files) {
    SCOPED_TRACE(file);
    const auto map = ltlmop::read_region_map(file);
    MapGeometry geo(map);
    for (const auto& adj : map.adjacency) {
      if (adj.faces.empty()) continue;
      for (auto [from, to] : {std::pair{adj.first, adj.second}, std::pair{adj.second, adj.first}}) {
        if (std::find(geo.places().begin(), geo.places().end(), from) == geo.places().end()) continue;
        if (std::find(geo.places().begin(), geo.places().end(), to) == geo.places().end()) continue;
        for (int trial = 0; trial < 4; ++trial) {
          Pose start = random_point(geo, from, rng);
          const double speed = geo.scale() / 40, dt = 0.05;
          SimulatedRobot robot(geo, start, speed, dt);
          Pose prev = start;
          bool arrived = false;
          for (int tick = 0; tick < 20000 && !arrived; ++tick) {
            ASSERT_NO_THROW(arrived = robot.goto_region(from, to))
                << map.regions[static_cast<std::size_t>(from)].name << " -> " << map.regions[static_cast<std::size_t>(to)].name;
            Pose now = robot.pose();
            for (int k = 0; k <= 20; ++k) {
              BPoint q(prev.x + (now.x - prev.x) * k / 20, prev.y + (now.y - prev.y) * k / 20);
              ASSERT_TRUE(bg::covered_by(q, geo.polygon(from)) || bg::covered_by(q, geo.polygon(to)))
                  << map.regions[static_cast<std::size_t>(from)].name << " -> " << map.regions[static_cast<std::size_t>(to)].name
                  << " at (" << q.x() << ", " << q.y() << ")";
              for (int o : geo.obstacles()) ASSERT_FALSE(bg::within(q, geo.polygon(o)));
            }
            prev = now;
          }
          ASSERT_TRUE(arrived);
          EXPECT_TRUE(geo.strictly_inside(robot.pose(), to));
          ++moves;
        }
      }
    }
  }
  EXPECT_GT(moves, 20);
  std::cout << "[ real maps ] " << files.size() << " maps, " << moves << " moves\n";
}

}  // namespace
}  // namespace mnemo::sim
