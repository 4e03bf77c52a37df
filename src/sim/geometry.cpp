#include "sim/geometry.hpp"

#include <cmath>
#include <limits>

#include "exec/execution_model.hpp"

namespace mnemo::sim {

MapGeometry::MapGeometry(const ltlmop::RegionMap& map) : map_(map), places_(proposition_regions(map)) {
  ltlmop::BBox box;
  bg::assign_inverse(box);
  for (std::size_t i = 0; i < map.regions.size(); ++i) {
    const auto& r = map.regions[i];
    BPolygon poly = ltlmop::region_polygon(r);
    for (const auto& p : poly.outer()) bg::expand(box, p);
    polygons_.push_back(std::move(poly));
    if (r.obstacle && static_cast<int>(i) != map.boundary) obstacles_.push_back(static_cast<int>(i));
  }
  if (!map.regions.empty()) scale_ = std::max(1e-9, bg::distance(box.min_corner(), box.max_corner()));
}

bool MapGeometry::strictly_inside(Pose p, int region) const {
  if (region < 0) return false;
  BPoint q = to_bpoint(p);
  return bg::within(q, polygon(region)) && obstacle_at(p) < 0;
}

int MapGeometry::obstacle_at(Pose p) const {
  BPoint q = to_bpoint(p);
  for (int o : obstacles_)
    if (bg::covered_by(q, polygon(o))) return o;
  return -1;
}

int MapGeometry::locate(Pose p, int hint) const {
  if (strictly_inside(p, hint)) return hint;
  for (int r : places_)
    if (strictly_inside(p, r)) return r;
  if (obstacle_at(p) >= 0) return -1;
  BPoint q = to_bpoint(p);
  if (hint >= 0 && bg::covered_by(q, polygon(hint))) return hint;
  for (int r : places_)
    if (bg::covered_by(q, polygon(r))) return r;
  return -1;
}

Pose MapGeometry::interior_point(int region) const {
  BPoint c(0, 0);
  bg::centroid(polygon(region), c);
  if (strictly_inside(to_pose(c), region)) return to_pose(c);
  // A non-convex region or an obstacle over the centroid: the free point of a grid over the
  // region's box nearest to the centroid, on ever finer grids.
  double x0 = c.x(), y0 = c.y(), x1 = c.x(), y1 = c.y();
  for (const auto& p : polygon(region).outer())
    x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y()), x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
  for (int n = 4; n <= 256; n *= 2) {
    Pose best{};
    double best_d = std::numeric_limits<double>::infinity();
    for (int i = 1; i < n; ++i)
      for (int j = 1; j < n; ++j) {
        Pose p{x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * j / n};
        if (strictly_inside(p, region) && std::hypot(p.x - c.x(), p.y - c.y()) < best_d)
          best = p, best_d = std::hypot(p.x - c.x(), p.y - c.y());
      }
    if (best_d < std::numeric_limits<double>::infinity()) return best;
  }
  return to_pose(c);
}

}  // namespace mnemo::sim
