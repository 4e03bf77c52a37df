#include "english/free_space.hpp"

#include <algorithm>
#include <cmath>

namespace mnemo::english {

namespace {

using ltlmop::Point;

bool inside_polygon(const std::vector<Point>& poly, Point p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point& a = poly[i];
    const Point& b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

bool inside_region(const ltlmop::Region& r, Point p) {
  if (r.outline.size() < 3 || !inside_polygon(r.outline, p)) return false;
  for (const auto& hole : r.holes)
    if (hole.size() >= 3 && inside_polygon(hole, p)) return false;
  return true;
}

}  // namespace

bool add_free_space(ltlmop::RegionMap& map) {
  if (map.boundary < 0 || map.find("others") >= 0) return false;
  const ltlmop::Region& boundary = map.regions[static_cast<std::size_t>(map.boundary)];
  if (boundary.outline.size() < 3) return false;
  auto free_at = [&](Point p) {
    if (!inside_region(boundary, p)) return false;
    for (std::size_t i = 0; i < map.regions.size(); ++i)
      if (static_cast<int>(i) != map.boundary && inside_region(map.regions[i], p)) return false;
    return true;
  };

  // How much of the boundary is free, on a grid.
  double x0 = boundary.outline[0].x, x1 = x0, y0 = boundary.outline[0].y, y1 = y0;
  for (const Point& p : boundary.outline) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const int grid = 120;
  int in_boundary = 0, free = 0;
  for (int i = 0; i < grid; ++i)
    for (int j = 0; j < grid; ++j) {
      Point p{x0 + (x1 - x0) * (i + 0.5) / grid, y0 + (y1 - y0) * (j + 0.5) / grid};
      if (!inside_region(boundary, p)) continue;
      ++in_boundary;
      free += free_at(p) ? 1 : 0;
    }
  if (in_boundary == 0 || free * 200 < in_boundary) return false;

  ltlmop::Region others;
  others.name = "others";
  int index = static_cast<int>(map.regions.size());
  std::vector<int> touching;
  for (int r : map.proposition_regions()) {
    const auto& outline = map.regions[static_cast<std::size_t>(r)].outline;
    int hits = 0;
    for (std::size_t e = 0; e < outline.size(); ++e) {
      Point a = outline[e], b = outline[(e + 1) % outline.size()];
      double len = std::hypot(b.x - a.x, b.y - a.y);
      if (len < 1e-9) continue;
      double nx = -(b.y - a.y) / len, ny = (b.x - a.x) / len;  // a unit normal; both sides are tried
      const int samples = std::max(2, static_cast<int>(len / 5));
      for (int k = 0; k < samples; ++k) {
        double f = (k + 0.5) / samples;
        Point on{a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f};
        for (double side : {2.0, -2.0})
          if (free_at({on.x + nx * side, on.y + ny * side})) ++hits;
      }
    }
    if (hits >= 2) touching.push_back(r);  // a shared piece of border, not a single stray sample
  }
  if (touching.empty()) return false;
  map.regions.push_back(std::move(others));
  for (int r : touching) map.adjacency.push_back({r, index, {}});
  return true;
}

}  // namespace mnemo::english
