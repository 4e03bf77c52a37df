#include "ltlmop/shared_edges.hpp"

#include <algorithm>
#include <cmath>

#include "ltlmop/region_polygon.hpp"

namespace mnemo::ltlmop {

namespace {

namespace bg = boost::geometry;

// Every border edge of a region: its outline and its holes, each closed.
std::vector<Face> edges_of(const Region& r) {
  std::vector<Face> out;
  auto ring = [&](const std::vector<Point>& pts) {
    for (std::size_t i = 0; i < pts.size(); ++i) out.push_back({pts[i], pts[(i + 1) % pts.size()]});
  };
  ring(r.outline);
  for (const auto& h : r.holes) ring(h);
  return out;
}

double distance_to_line(const Point& p, const Face& line) {
  double dx = line.b.x - line.a.x, dy = line.b.y - line.a.y;
  double len = std::hypot(dx, dy);
  return std::abs(dx * (p.y - line.a.y) - dy * (p.x - line.a.x)) / len;
}

// The overlap of two collinear edges as a face of positive length, if any.
bool overlap(const Face& e, const Face& f, double tolerance, Face& out) {
  double dx = e.b.x - e.a.x, dy = e.b.y - e.a.y;
  double len = std::hypot(dx, dy);
  if (len <= tolerance || face_length(f) <= tolerance) return false;
  if (distance_to_line(f.a, e) > tolerance || distance_to_line(f.b, e) > tolerance) return false;
  // Parameters along e (0 at e.a, len at e.b) of f's endpoints.
  auto param = [&](const Point& p) { return ((p.x - e.a.x) * dx + (p.y - e.a.y) * dy) / len; };
  double lo = std::max(0.0, std::min(param(f.a), param(f.b)));
  double hi = std::min(len, std::max(param(f.a), param(f.b)));
  if (hi - lo <= tolerance) return false;
  auto at = [&](double t) { return Point{e.a.x + dx * t / len, e.a.y + dy * t / len}; };
  out = {at(lo), at(hi)};
  return true;
}

bool same_face(const Face& f, const Face& g, double tolerance) {
  auto near = [&](const Point& p, const Point& q) { return std::hypot(p.x - q.x, p.y - q.y) <= tolerance; };
  return (near(f.a, g.a) && near(f.b, g.b)) || (near(f.a, g.b) && near(f.b, g.a));
}

double default_tolerance(const std::vector<Region>& regions) {
  double extent = 1;
  for (const auto& r : regions)
    for (const auto& p : r.outline) extent = std::max({extent, std::abs(p.x), std::abs(p.y)});
  return extent * 1e-6;
}

}  // namespace

double face_length(const Face& f) { return std::hypot(f.b.x - f.a.x, f.b.y - f.a.y); }

bool on_face(const Point& p, const Face& f, double tolerance) {
  return bg::distance(to_bpoint(p), BSegment(to_bpoint(f.a), to_bpoint(f.b))) <= tolerance;
}

std::vector<RegionMap::Adjacency> shared_edges(const std::vector<Region>& regions, double tolerance) {
  if (tolerance < 0) tolerance = default_tolerance(regions);
  std::vector<std::vector<Face>> edges;
  std::vector<BBox> boxes;  // regions whose boxes are apart cannot share an edge
  for (const auto& r : regions) {
    edges.push_back(edges_of(r));
    BBox box = bg::make_inverse<BBox>();
    for (const Face& e : edges.back()) {
      bg::expand(box, to_bpoint(e.a));
      bg::expand(box, to_bpoint(e.b));
    }
    boxes.push_back(box);
  }
  auto apart = [&](std::size_t a, std::size_t b) {
    const BBox &p = boxes[a], &q = boxes[b];
    return p.min_corner().x() > q.max_corner().x() + tolerance || q.min_corner().x() > p.max_corner().x() + tolerance ||
           p.min_corner().y() > q.max_corner().y() + tolerance || q.min_corner().y() > p.max_corner().y() + tolerance;
  };
  std::vector<RegionMap::Adjacency> out;
  for (std::size_t a = 0; a < regions.size(); ++a) {
    for (std::size_t b = a + 1; b < regions.size(); ++b) {
      if (edges[a].empty() || edges[b].empty() || apart(a, b)) continue;
      RegionMap::Adjacency adj{static_cast<int>(a), static_cast<int>(b), {}};
      for (const Face& e : edges[a]) {
        for (const Face& f : edges[b]) {
          Face face;
          if (!overlap(e, f, tolerance, face)) continue;
          // A polygon that doubles back on itself (LTLMoP's editor leaves such spikes) would
          // otherwise report the same face twice.
          bool seen = std::any_of(adj.faces.begin(), adj.faces.end(),
                                  [&](const Face& g) { return same_face(face, g, tolerance); });
          if (!seen) adj.faces.push_back(face);
        }
      }
      if (!adj.faces.empty()) out.push_back(std::move(adj));
    }
  }
  return out;
}

}  // namespace mnemo::ltlmop
