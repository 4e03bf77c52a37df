// The motion controller's plan: from a point inside one region, out through a face it shares with
// the target region, and into the target, without touching any other region or an obstacle.
//
// The exit is the midpoint of the longest face the two regions share (away from the corners, where
// a third region may meet them). The path to it is the shortest path in the visibility graph over
// the region's vertices (outline, holes, and obstacles), each vertex pulled a little into free
// space so that the path never runs along a border; every edge of the graph is checked with
// Boost.Geometry to stay strictly inside the region (it meets no border ring and no obstacle). This
// works in non-convex regions and regions with holes, and is complete up to the pull-in distance.
// The face is approached head-on, from a point a short way in front of its midpoint when there is
// room, and crossed on a short segment through the midpoint, from a point `inner` just inside the
// region to a point `entry` just inside the target.
#pragma once

#include <vector>

#include "sim/geometry.hpp"

namespace mnemo::sim {

struct MotionPlan {
  int from = -1, to = -1;
  std::vector<Pose> waypoints;  // the start first; waypoints[size-2] is `inner`, the last `entry`
};

class MotionPlanner {
 public:
  explicit MotionPlanner(const MapGeometry& geometry);

  // Throws InputError at the region's definition when the two regions share no face or no path
  // through the region reaches the face.
  MotionPlan plan(Pose start, int from, int to) const;

 private:
  bool visible(Pose a, Pose b, int region) const;
  std::vector<Pose> graph_nodes(int region) const;
  const MapGeometry& geo_;
  std::vector<std::vector<bg::model::linestring<BPoint>>> borders_;  // per region: its rings
};

}  // namespace mnemo::sim
