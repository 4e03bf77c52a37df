// The map as Boost.Geometry polygons: which region a point is in, points strictly inside regions.
//
// Regions keep the file's coordinates (y grows downward); polygons are corrected to Boost's
// orientation once, here, so callers never care how the file wound its outlines. Obstacles are
// solid: a point in an obstacle is in no region the robot may be in.
#pragma once

#include <vector>

#include "exec/handlers.hpp"
#include "ltlmop/region_map.hpp"
#include "ltlmop/region_polygon.hpp"

namespace mnemo::sim {

namespace bg = boost::geometry;
using ltlmop::BPoint;
using ltlmop::BPolygon;
using ltlmop::BRing;
using ltlmop::BSegment;

inline BPoint to_bpoint(Pose p) { return {p.x, p.y}; }
inline Pose to_pose(const BPoint& p) { return {p.x(), p.y()}; }

class MapGeometry {
 public:
  explicit MapGeometry(const ltlmop::RegionMap& map);

  const ltlmop::RegionMap& map() const { return map_; }
  const BPolygon& polygon(int region) const { return polygons_[static_cast<std::size_t>(region)]; }
  const std::vector<int>& obstacles() const { return obstacles_; }
  const std::vector<int>& places() const { return places_; }  // the proposition regions

  // The proposition region strictly containing p, else one whose border p is on (preferring
  // `hint`), else -1. Points in an obstacle are in no region.
  int locate(Pose p, int hint = -1) const;
  bool strictly_inside(Pose p, int region) const;  // in the region's interior, outside every obstacle
  int obstacle_at(Pose p) const;                   // an obstacle covering p (border included), else -1
  // A point well inside a region (Boost's point_on_surface, checked against obstacles).
  Pose interior_point(int region) const;
  // The length of the diagonal of the map's bounding box: the scale for every tolerance.
  double scale() const { return scale_; }

 private:
  const ltlmop::RegionMap& map_;
  std::vector<BPolygon> polygons_;
  std::vector<int> obstacles_, places_;
  double scale_ = 1;
};

}  // namespace mnemo::sim
