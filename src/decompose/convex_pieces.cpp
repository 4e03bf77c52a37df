#include "decompose/convex_pieces.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "decompose/piece_check.hpp"
#include "ltlmop/shared_edges.hpp"

namespace mnemo::decompose {

namespace {

struct Edge {
  BPoint a, b;  // a.x() < b.x(): vertical edges are left out (they lie on slab lines)
  // Exact at the edge's own ends, so that trapezoid corners on a vertex's line are that vertex.
  double y_at(double x) const {
    if (x == a.x()) return a.y();
    if (x == b.x()) return b.y();
    return a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
  }
};

void add_edges(const BRing& ring, std::vector<Edge>& edges, std::vector<double>& xs) {
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
    const BPoint& p = ring[i];
    const BPoint& q = ring[i + 1];
    xs.push_back(p.x());
    if (p.x() < q.x()) edges.push_back({p, q});
    else if (q.x() < p.x()) edges.push_back({q, p});
  }
}

// The slabs' trapezoids, slab by slab, bottom to top (in y) within a slab.
std::vector<BPolygon> trapezoids(const BPolygon& polygon) {
  std::vector<Edge> edges;
  std::vector<double> xs;
  add_edges(polygon.outer(), edges, xs);
  for (const auto& hole : polygon.inners()) add_edges(hole, edges, xs);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<BPolygon> out;
  for (std::size_t s = 0; s + 1 < xs.size(); ++s) {
    const double left = xs[s], right = xs[s + 1], middle = 0.5 * (left + right);
    std::vector<std::pair<double, const Edge*>> crossing;
    for (const Edge& e : edges)
      if (e.a.x() <= left && e.b.x() >= right) crossing.emplace_back(e.y_at(middle), &e);
    std::sort(crossing.begin(), crossing.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    for (std::size_t k = 0; k + 1 < crossing.size(); k += 2) {
      const Edge& low = *crossing[k].second;
      const Edge& high = *crossing[k + 1].second;
      BRing ring{{left, low.y_at(left)}, {right, low.y_at(right)}, {right, high.y_at(right)}, {left, high.y_at(left)}};
      ring.erase(std::unique(ring.begin(), ring.end(), [](const BPoint& p, const BPoint& q) { return bg::equals(p, q); }),
                 ring.end());
      if (ring.size() > 1 && bg::equals(ring.front(), ring.back())) ring.pop_back();
      if (ring.size() < 3) continue;
      BPolygon t;
      t.outer() = std::move(ring);
      bg::correct(t);
      if (bg::area(t) > 0) out.push_back(std::move(t));
    }
  }
  return out;
}

BPolygon hull_of(const BPolygon& x, const BPolygon& y) {
  bg::model::multi_point<BPoint> points;
  for (const BPolygon* p : {&x, &y})
    for (const auto& q : p->outer()) points.push_back(q);
  BPolygon hull;
  bg::convex_hull(points, hull);
  return hull;
}

}  // namespace

bool is_convex(const BPolygon& polygon) {
  if (!polygon.inners().empty()) return false;
  const auto& ring = polygon.outer();
  const std::size_t n = ring.size() > 0 && bg::equals(ring.front(), ring.back()) ? ring.size() - 1 : ring.size();
  if (n < 3) return false;
  double scale = 0;
  for (std::size_t i = 0; i < n; ++i) scale = std::max({scale, std::abs(ring[i].x()), std::abs(ring[i].y())});
  const double eps = 1e-12 * std::max(scale * scale, 1.0);
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const BPoint& p = ring[i];
    const BPoint& q = ring[(i + 1) % n];
    const BPoint& r = ring[(i + 2) % n];
    const double cross = (q.x() - p.x()) * (r.y() - q.y()) - (q.y() - p.y()) * (r.x() - q.x());
    if (std::abs(cross) <= eps) continue;
    const int s = cross > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  return sign != 0;
}

std::vector<BPolygon> convex_pieces(const BPolygon& polygon) {
  if (is_convex(polygon)) return {polygon};
  std::vector<BPolygon> parts = trapezoids(polygon);
  std::vector<double> areas;
  std::vector<BBox> boxes;
  for (const auto& p : parts) {
    areas.push_back(bg::area(p));
    boxes.push_back(bg::return_envelope<BBox>(p));
  }
  // Greedy: merge a part with the first later neighbour whose hull it fills, until none is left.
  // Touching boxes first (a cheap test): parts that share no border cannot have a filled hull.
  auto touch = [](const BBox& x, const BBox& y) {
    return x.min_corner().x() <= y.max_corner().x() && y.min_corner().x() <= x.max_corner().x() &&
           x.min_corner().y() <= y.max_corner().y() && y.min_corner().y() <= x.max_corner().y();
  };
  std::vector<bool> gone(parts.size(), false);
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (gone[i]) continue;
      for (std::size_t j = i + 1; j < parts.size(); ++j) {
        if (gone[j] || !touch(boxes[i], boxes[j])) continue;
        BPolygon hull = hull_of(parts[i], parts[j]);
        const double sum = areas[i] + areas[j];
        if (bg::area(hull) > sum * (1 + 1e-9)) continue;
        parts[i] = std::move(hull);
        areas[i] = sum;
        boxes[i] = bg::return_envelope<BBox>(parts[i]);
        gone[j] = true;
        merged = true;
      }
    }
  }
  std::vector<BPolygon> out;
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (!gone[i]) out.push_back(std::move(parts[i]));
  return out;
}

Decomposition convexify(Decomposition d) {
  const int count = d.piece_count();
  std::vector<std::vector<BPolygon>> parts(static_cast<std::size_t>(count));
  std::vector<BMulti> old_areas(static_cast<std::size_t>(count));
  bool split = false;
  for (int k = 0; k < count; ++k) {
    const auto& region = d.pieces.regions[static_cast<std::size_t>(d.piece_region[static_cast<std::size_t>(k)])];
    old_areas[static_cast<std::size_t>(k)] = region_area(region);
    for (const BPolygon& p : old_areas[static_cast<std::size_t>(k)]) {
      auto cut = convex_pieces(p);
      parts[static_cast<std::size_t>(k)].insert(parts[static_cast<std::size_t>(k)].end(), cut.begin(), cut.end());
    }
    if (parts[static_cast<std::size_t>(k)].empty()) {  // nothing Boost sees as area: kept as drawn
      parts[static_cast<std::size_t>(k)].push_back(ltlmop::region_polygon(region));
      old_areas[static_cast<std::size_t>(k)] = BMulti{parts[static_cast<std::size_t>(k)].front()};
    }
    split = split || parts[static_cast<std::size_t>(k)].size() != 1 ||
            !is_convex(old_areas[static_cast<std::size_t>(k)].front());
  }
  if (!split) return d;

  Decomposition out;
  out.original = d.original;
  out.dropped_area = d.dropped_area;
  out.pieces.path = d.pieces.path;
  if (d.pieces.boundary >= 0) {
    out.pieces.boundary = 0;
    out.pieces.regions.push_back(d.pieces.regions[static_cast<std::size_t>(d.pieces.boundary)]);
  }
  std::vector<std::vector<int>> new_of(static_cast<std::size_t>(count));  // old piece -> its parts' numbers
  for (int k = 0; k < count; ++k) {
    const auto& old = d.pieces.regions[static_cast<std::size_t>(d.piece_region[static_cast<std::size_t>(k)])];
    const auto& cut = parts[static_cast<std::size_t>(k)];
    for (std::size_t j = 0; j < cut.size(); ++j) {
      ltlmop::Region r = old;
      if (cut.size() > 1) r.name.append(" ").append(std::to_string(j + 1));
      r.holes.clear();
      set_outline(r, cut[j]);
      new_of[static_cast<std::size_t>(k)].push_back(out.piece_count());
      out.piece_region.push_back(static_cast<int>(out.pieces.regions.size()));
      out.pieces.regions.push_back(std::move(r));
      out.covered_by.push_back(d.covered_by[static_cast<std::size_t>(k)]);
    }
  }
  std::vector<bool> is_piece(d.pieces.regions.size(), false);
  for (int r : d.piece_region) is_piece[static_cast<std::size_t>(r)] = true;
  for (std::size_t r = 0; r < d.pieces.regions.size(); ++r)
    if (!is_piece[r] && static_cast<int>(r) != d.pieces.boundary) out.pieces.regions.push_back(d.pieces.regions[r]);
  out.pieces.adjacency = ltlmop::shared_edges(out.pieces.regions);
  out.names = d.names;
  for (auto& name : out.names) {
    std::vector<int> now;
    for (int k : name.pieces) now.insert(now.end(), new_of[static_cast<std::size_t>(k)].begin(), new_of[static_cast<std::size_t>(k)].end());
    std::sort(now.begin(), now.end());
    name.pieces = std::move(now);
  }

  // Checked by points against the pieces before the cut: each name's area is its old pieces.
  BMulti universe;
  for (const auto& a : old_areas) universe.insert(universe.end(), a.begin(), a.end());
  std::vector<BMulti> name_areas;
  for (const auto& name : d.names) {
    BMulti area;
    for (int k : name.pieces) area.insert(area.end(), old_areas[static_cast<std::size_t>(k)].begin(), old_areas[static_cast<std::size_t>(k)].end());
    name_areas.push_back(std::move(area));
  }
  std::vector<BPolygon> polygons;
  for (const auto& cut : parts) polygons.insert(polygons.end(), cut.begin(), cut.end());
  std::vector<CheckedPiece> checked;
  for (std::size_t k = 0; k < polygons.size(); ++k) checked.push_back({&polygons[k], &out.covered_by[k]});
  const BBox extent = bg::return_envelope<BBox>(universe);
  const double diagonal = bg::distance(extent.min_corner(), extent.max_corner());
  if (auto fault = misplaced_point(universe, name_areas, checked, {}, 1e-4 * diagonal)) {
    throw InputError(SourceLocation::whole_file(d.original.path),
                     fmt::format("the map could not be cut into convex pieces: the point ({:.6g}, {:.6g}) {}",
                                 fault->where.x(), fault->where.y(), fault->what),
                     {"`convexify: True` asks for convex pieces; `convexify: False` keeps them as they are"});
  }
  return out;
}

}  // namespace mnemo::decompose
