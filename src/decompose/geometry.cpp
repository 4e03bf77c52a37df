#include "decompose/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace mnemo::decompose {

namespace {

std::vector<ltlmop::Point> from_ring(const BRing& ring) {
  std::vector<ltlmop::Point> out;
  for (const auto& p : ring) out.push_back({p.x(), p.y()});
  if (out.size() > 1 && out.front().x == out.back().x && out.front().y == out.back().y) out.pop_back();
  return out;
}

// Boost's remove_spikes asks for exact collinearity; a spike whose tip Boost computed as an
// intersection point lies only within rounding of the line. A vertex is the tip (or the fold) of
// a spike when the ring turns back on itself there: the edges into and out of it run in opposite
// directions and its neighbour lies within `tolerance` of the line through it.
template <typename Ring>
void remove_near_spikes(Ring& ring, double tolerance) {
  auto spike_at = [&](const BPoint& a, const BPoint& b, const BPoint& c) {
    const double ux = b.x() - a.x(), uy = b.y() - a.y(), vx = c.x() - b.x(), vy = c.y() - b.y();
    const double lu = std::hypot(ux, uy), lv = std::hypot(vx, vy);
    if (lu <= tolerance || lv <= tolerance) return true;  // a repeated point
    return ux * vx + uy * vy < 0 && std::abs(ux * vy - uy * vx) / std::max(lu, lv) <= tolerance;
  };
  bool changed = true;
  while (changed && ring.size() > 4) {
    changed = false;
    // The ring is closed: the last point repeats the first.
    const std::size_t n = ring.size() - 1;
    for (std::size_t i = 0; i < n && n > 3; ++i) {
      if (!spike_at(ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n])) continue;
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      if (i == 0) ring.back() = ring.front();
      changed = true;
      break;
    }
  }
}

}  // namespace

BMulti region_area(const ltlmop::Region& region) {
  BPolygon poly = ltlmop::region_polygon(region);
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

void clean(BMulti& area) {
  bg::unique(area);
  bg::remove_spikes(area);
  double extent = 1;
  for (const auto& p : area)
    for (const auto& q : p.outer()) extent = std::max({extent, std::abs(q.x()), std::abs(q.y())});
  for (auto& p : area) {
    remove_near_spikes(p.outer(), 1e-9 * extent);
    for (auto& h : p.inners()) remove_near_spikes(h, 1e-9 * extent);
    std::erase_if(p.inners(), [](const auto& h) { return h.size() < 4; });
  }
  std::erase_if(area, [](const BPolygon& p) { return p.outer().size() < 4 || !(bg::area(p) > 0); });
}

void set_outline(ltlmop::Region& region, const BPolygon& polygon) {
  region.outline = from_ring(polygon.outer());
  region.holes.clear();
  for (const auto& h : polygon.inners()) region.holes.push_back(from_ring(h));
}

}  // namespace mnemo::decompose
