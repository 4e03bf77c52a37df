// The motion controller on real LTLMoP maps (the corpus in MNEMO_SHARED_DIR and the restaurant),
// as drawn and cut into pieces (decompose/decomposition.hpp, with locatives): from random points of
// every region to every neighbour, the driven path, sampled densely, stays in the region and its
// target and touches no obstacle.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "decompose/decomposition.hpp"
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

// From random points of each region to each neighbour: the driven path stays in the two regions,
// touches no obstacle and arrives strictly inside the target. Returns the number of moves.
int check_every_move(const ltlmop::RegionMap& map, std::mt19937_64& rng, int trials) {
  MapGeometry geo(map);
  int moves = 0;
  auto is_place = [&](int r) { return std::find(geo.places().begin(), geo.places().end(), r) != geo.places().end(); };
  for (const auto& adj : map.adjacency) {
    if (adj.faces.empty() || !is_place(adj.first) || !is_place(adj.second)) continue;
    for (auto [from, to] : {std::pair{adj.first, adj.second}, std::pair{adj.second, adj.first}}) {
      const std::string move = map.regions[static_cast<std::size_t>(from)].name + " -> " + map.regions[static_cast<std::size_t>(to)].name;
      for (int trial = 0; trial < trials; ++trial) {
        Pose start = random_point(geo, from, rng);
        const double speed = geo.scale() / 40, dt = 0.05;
        SimulatedRobot robot(geo, start, speed, dt);
        Pose prev = start;
        bool arrived = false;
        for (int tick = 0; tick < 20000 && !arrived; ++tick) {
          try {
            arrived = robot.goto_region(from, to);
          } catch (const InputError& e) {
            ADD_FAILURE() << move << ": " << e.what();
            return moves;
          }
          Pose now = robot.pose();
          for (int k = 0; k <= 20; ++k) {
            BPoint q(prev.x + (now.x - prev.x) * k / 20, prev.y + (now.y - prev.y) * k / 20);
            if (!bg::covered_by(q, geo.polygon(from)) && !bg::covered_by(q, geo.polygon(to))) {
              ADD_FAILURE() << move << " leaves the two regions at (" << q.x() << ", " << q.y() << ")";
              return moves;
            }
            for (int o : geo.obstacles())
              if (bg::within(q, geo.polygon(o))) {
                ADD_FAILURE() << move << " enters an obstacle at (" << q.x() << ", " << q.y() << ")";
                return moves;
              }
          }
          prev = now;
        }
        EXPECT_TRUE(arrived) << move;
        EXPECT_TRUE(geo.strictly_inside(robot.pose(), to)) << move;
        ++moves;
      }
    }
  }
  return moves;
}

TEST(RealMaps, EveryMoveBetweenNeighboursStaysInTheTwoRegions) {
  const auto files = maps();
  if (files.size() == 1) std::cout << "[ note ] no corpus under MNEMO_SHARED_DIR: only the restaurant's map\n";
  std::mt19937_64 rng(99);
  int moves = 0;
  for (const auto& file : files) {
    SCOPED_TRACE(file);
    moves += check_every_move(ltlmop::read_region_map(file), rng, 4);
  }
  EXPECT_GT(moves, 20);
  std::cout << "[ real maps ] " << files.size() << " maps, " << moves << " moves\n";
}

// The same over the pieces of the decomposed maps, with locatives that make long thin pieces and
// pieces with holes: `near` the first region (a ring around it), `within 15 of` the second, and
// `between` the first two (when that area is not empty), plus the free space `others`.
TEST(RealMaps, EveryMoveBetweenNeighbouringPiecesStaysInTheTwoPieces) {
  std::vector<std::string> files = maps();
  files.push_back(std::string(MNEMO_SOURCE_DIR) + "/examples/locatives/locatives.regions");
  std::mt19937_64 rng(7);
  int moves = 0, decomposed = 0;
  for (const auto& file : files) {
    SCOPED_TRACE(file);
    const auto map = ltlmop::read_region_map(file);
    const auto props = map.proposition_regions();
    if (props.size() < 2) continue;
    const std::string a = map.regions[static_cast<std::size_t>(props[0])].name, b = map.regions[static_cast<std::size_t>(props[1])].name;
    std::vector<decompose::Locative> locatives(3);
    locatives[0].a = a;
    locatives[1].kind = decompose::Locative::Kind::Within, locatives[1].a = b, locatives[1].distance = 15;
    locatives[2].kind = decompose::Locative::Kind::Between, locatives[2].a = a, locatives[2].b = b;
    decompose::Decomposition d;
    try {
      d = decompose::decompose(map, locatives);
    } catch (const InputError& e) {
      // Only an empty `between` of the two may be left out: another error (a map Boost could not
      // cut) is a failure, not a reason to test less.
      EXPECT_NE(e.diagnostic().message.find("between " + a + " and " + b + " is empty"), std::string::npos)
          << e.diagnostic().message;
      locatives.pop_back();
      d = decompose::decompose(map, locatives);
    }
    ++decomposed;
    moves += check_every_move(d.pieces, rng, 2);
  }
  EXPECT_GT(moves, 40);
  std::cout << "[ decomposed maps ] " << decomposed << " maps, " << moves << " moves between pieces\n";
}

}  // namespace
}  // namespace mnemo::sim
