#include "decompose/geometry.hpp"

namespace mnemo::decompose {

namespace {

bg::model::ring<BPoint> to_ring(const std::vector<ltlmop::Point>& points) {
  bg::model::ring<BPoint> ring;
  for (const auto& p : points) ring.push_back({p.x, p.y});
  return ring;
}

std::vector<ltlmop::Point> from_ring(const bg::model::ring<BPoint>& ring) {
  std::vector<ltlmop::Point> out;
  for (const auto& p : ring) out.push_back({p.x(), p.y()});
  if (out.size() > 1 && out.front().x == out.back().x && out.front().y == out.back().y) out.pop_back();
  return out;
}

}  // namespace

BMulti region_area(const ltlmop::Region& region) {
  BPolygon poly;
  poly.outer() = to_ring(region.outline);
  for (const auto& h : region.holes) poly.inners().push_back(to_ring(h));
  bg::correct(poly);
  bg::unique(poly);
  bg::remove_spikes(poly);
  BMulti out;
  if (bg::is_valid(poly)) {
    out.push_back(std::move(poly));
    return out;
  }
  // A self-touching or self-crossing outline: Boost's union of the polygon with nothing resolves
  // it into valid polygons (the area a user sees as filled).
  BMulti in{poly};
  bg::union_(in, BMulti{}, out);
  return out;
}

void set_outline(ltlmop::Region& region, const BPolygon& polygon) {
  region.outline = from_ring(polygon.outer());
  region.holes.clear();
  for (const auto& h : polygon.inners()) region.holes.push_back(from_ring(h));
}

}  // namespace mnemo::decompose
