// The motion controller on a non-convex map with a hole: random starts and targets, the driven path
// sampled densely, must leave the region only through a face shared with the target and never
// touch a third region or an obstacle.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fixtures.hpp"
#include "sim/geometry.hpp"
#include "sim/robot.hpp"

namespace mnemo::sim {
namespace {

bool on_face(Pose p, const ltlmop::RegionMap& map, int a, int b, double tol) {
  for (const auto& adj : map.adjacency)
    if ((adj.first == std::min(a, b)) && adj.second == std::max(a, b))
      for (const auto& f : adj.faces) {
        BSegment s({f.a.x, f.a.y}, {f.b.x, f.b.y});
        if (bg::distance(BPoint(p.x, p.y), s) <= tol) return true;
      }
  return false;
}

Pose random_point_in(const MapGeometry& geo, int region, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> x(0, 300), y(0, 200);
  for (;;) {
    Pose p{x(rng), y(rng)};
    if (geo.strictly_inside(p, region)) return p;
  }
}

TEST(Motion, LeavesOnlyThroughASharedFaceAndNeverEntersAThirdRegion) {
  const auto map = test::l_map();
  MapGeometry geo(map);
  std::mt19937_64 rng(12345);
  const int places[] = {1, 2, 3};
  int runs = 0;
  for (int trial = 0; trial < 300; ++trial) {
    int from = places[rng() % 3];
    int to = places[rng() % 3];
    if (from == to) continue;
    Pose start = random_point_in(geo, from, rng);
    const double speed = 7, dt = 0.05;
    SimulatedRobot robot(geo, start, speed, dt);
    ASSERT_EQ(robot.region(), from);
    Pose prev = start;
    bool arrived = false, left = false;
    for (int tick = 0; tick < 100000 && !arrived; ++tick) {
      arrived = robot.goto_region(from, to);
      Pose now = robot.pose();
      double step = std::hypot(now.x - prev.x, now.y - prev.y);
      ASSERT_LE(step, speed * dt + 0.01 * geo.scale()) << "speed bound";
      for (int k = 0; k <= 50; ++k) {  // the segment between two ticks, sampled densely
        Pose p{prev.x + (now.x - prev.x) * k / 50, prev.y + (now.y - prev.y) * k / 50};
        BPoint q(p.x, p.y);
        bool in_from = bg::covered_by(q, geo.polygon(from)), in_to = bg::covered_by(q, geo.polygon(to));
        ASSERT_TRUE(in_from || in_to) << "trial " << trial << ": (" << p.x << ", " << p.y << ") outside both regions";
        ASSERT_FALSE(bg::covered_by(q, geo.polygon(4))) << "trial " << trial << ": touches the pillar";
        for (int other : places) {
          if (other != from && other != to) {
            ASSERT_FALSE(bg::within(q, geo.polygon(other))) << "third region";
          }
        }
        if (!in_from && !left) {
          left = true;
          // the last sample still in `from` is within a step of a shared face
          Pose last{prev.x + (now.x - prev.x) * (k - 1) / 50, prev.y + (now.y - prev.y) * (k - 1) / 50};
          ASSERT_TRUE(on_face(last, map, from, to, 0.01 * geo.scale())) << "left through a face not shared with the target";
        }
        if (left) {
          ASSERT_TRUE(in_to) << "came back out of the target";
        }
      }
      prev = now;
    }
    ASSERT_TRUE(arrived) << "trial " << trial;
    EXPECT_TRUE(geo.strictly_inside(robot.pose(), to));
    EXPECT_EQ(robot.region(), to);
    ++runs;
  }
  EXPECT_GT(runs, 150);
}

TEST(Motion, GoesAroundTheInnerCornerOfTheHall) {
  const auto map = test::l_map();
  MapGeometry geo(map);
  MotionPlanner planner(geo);
  // From the bottom of the hall to A: the straight line would cross B.
  MotionPlan plan = planner.plan({50, 180}, 1, 2);
  ASSERT_GE(plan.waypoints.size(), 4u);  // start, the corner, inner, entry
  bool near_corner = false;
  for (const auto& w : plan.waypoints) near_corner |= std::hypot(w.x - 100, w.y - 100) < 10;
  EXPECT_TRUE(near_corner);
}

TEST(Motion, RegionsWithoutASharedFaceAreAnError) {
  auto map = test::l_map();
  map.adjacency.erase(map.adjacency.begin());  // hall and A no longer touch
  MapGeometry geo(map);
  MotionPlanner planner(geo);
  EXPECT_THROW(planner.plan({50, 50}, 1, 2), InputError);
}

TEST(Motion, StayingPutArrivesAtOnce) {
  const auto map = test::l_map();
  MapGeometry geo(map);
  SimulatedRobot robot(geo, {50, 50}, 10, 0.05);
  EXPECT_TRUE(robot.goto_region(1, 1));
  EXPECT_DOUBLE_EQ(robot.pose().x, 50);
}

}  // namespace
}  // namespace mnemo::sim
