#include "ltlmop/region_polygon.hpp"

namespace mnemo::ltlmop {

namespace {

BRing to_ring(const std::vector<Point>& points) {
  BRing ring;
  for (const Point& p : points) ring.push_back(to_bpoint(p));
  return ring;
}

}  // namespace

BPolygon region_polygon(const Region& region) {
  BPolygon polygon;
  polygon.outer() = to_ring(region.outline);
  for (const auto& hole : region.holes) polygon.inners().push_back(to_ring(hole));
  boost::geometry::correct(polygon);
  return polygon;
}

}  // namespace mnemo::ltlmop
