#include "sim/motion_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "diag/diagnostic.hpp"

namespace mnemo::sim {

namespace {

double dist(Pose a, Pose b) { return std::hypot(a.x - b.x, a.y - b.y); }

bg::model::linestring<BPoint> ring_line(const BRing& ring) {
  bg::model::linestring<BPoint> line(ring.begin(), ring.end());
  if (!ring.empty() && !bg::equals(ring.front(), ring.back())) line.push_back(ring.front());
  return line;
}

// Faces between two regions, longest first.
std::vector<ltlmop::Face> shared_faces(const ltlmop::RegionMap& map, int a, int b) {
  std::vector<ltlmop::Face> out;
  for (const auto& adj : map.adjacency)
    if ((adj.first == a && adj.second == b) || (adj.first == b && adj.second == a))
      out.insert(out.end(), adj.faces.begin(), adj.faces.end());
  auto len = [](const ltlmop::Face& f) { return std::hypot(f.a.x - f.b.x, f.a.y - f.b.y); };
  std::stable_sort(out.begin(), out.end(), [&](const auto& f, const auto& g) { return len(f) > len(g); });
  return out;
}

}  // namespace

MotionPlanner::MotionPlanner(const MapGeometry& geometry) : geo_(geometry) {
  for (std::size_t r = 0; r < geo_.map().regions.size(); ++r) {
    std::vector<bg::model::linestring<BPoint>> lines;
    const auto& poly = geo_.polygon(static_cast<int>(r));
    lines.push_back(ring_line(poly.outer()));
    for (const auto& h : poly.inners()) lines.push_back(ring_line(h));
    borders_.push_back(std::move(lines));
  }
}

bool MotionPlanner::visible(Pose a, Pose b, int region) const {
  BSegment s(to_bpoint(a), to_bpoint(b));
  for (const auto& line : borders_[static_cast<std::size_t>(region)])
    if (bg::intersects(s, line)) return false;
  for (int o : geo_.obstacles())
    if (bg::intersects(s, geo_.polygon(o))) return false;
  return true;
}

// Every vertex of the region's rings and of the obstacles, pulled along its bisector into the free
// interior of the region (vertices where no such point is near are left out).
std::vector<Pose> MotionPlanner::graph_nodes(int region) const {
  std::vector<const BRing*> rings;
  const auto& poly = geo_.polygon(region);
  rings.push_back(&poly.outer());
  for (const auto& h : poly.inners()) rings.push_back(&h);
  for (int o : geo_.obstacles()) rings.push_back(&geo_.polygon(o).outer());
  std::vector<Pose> nodes;
  for (const BRing* ring : rings) {
    std::size_t n = ring->size();
    if (n >= 2 && bg::equals((*ring)[0], (*ring)[n - 1])) --n;  // closed rings repeat the first point
    for (std::size_t i = 0; i < n; ++i) {
      Pose v = to_pose((*ring)[i]), p = to_pose((*ring)[(i + n - 1) % n]), q = to_pose((*ring)[(i + 1) % n]);
      double lp = dist(v, p), lq = dist(v, q);
      if (lp <= 0 || lq <= 0) continue;
      double bx = (p.x - v.x) / lp + (q.x - v.x) / lq, by = (p.y - v.y) / lp + (q.y - v.y) / lq;
      double bl = std::hypot(bx, by);
      if (bl < 1e-9) {  // a straight vertex: step off perpendicular to its edges
        bx = -(q.y - v.y) / lq;
        by = (q.x - v.x) / lq;
        bl = 1;
      }
      bx /= bl;
      by /= bl;
      bool placed = false;
      for (double e = std::min(0.02 * geo_.scale(), 0.3 * std::min(lp, lq)); e > 1e-6 * geo_.scale() && !placed; e /= 4)
        for (double sign : {1.0, -1.0}) {
          Pose c{v.x + sign * e * bx, v.y + sign * e * by};
          if (geo_.strictly_inside(c, region)) {
            nodes.push_back(c);
            placed = true;
            break;
          }
        }
    }
  }
  return nodes;
}

MotionPlan MotionPlanner::plan(Pose start, int from, int to) const {
  const auto& map = geo_.map();
  const auto& from_region = map.regions[static_cast<std::size_t>(from)];
  auto faces = shared_faces(map, from, to);
  if (faces.empty())
    throw InputError(from_region.where,
                     "the controller moves from '" + from_region.name + "' to '" +
                         map.regions[static_cast<std::size_t>(to)].name + "', which share no face in the map",
                     {"expected the map's adjacency to list a shared face for every move of the controller"});
  std::vector<Pose> nodes = graph_nodes(from);
  const bool start_free = geo_.strictly_inside(start, from);
  for (const auto& face : faces) {
    Pose m{(face.a.x + face.b.x) / 2, (face.a.y + face.b.y) / 2};
    double len = std::hypot(face.b.x - face.a.x, face.b.y - face.a.y);
    if (len <= 0) continue;
    Pose normal{-(face.b.y - face.a.y) / len, (face.b.x - face.a.x) / len};
    Pose inner{}, entry{};
    bool found = false;
    for (double d = std::min(0.1 * len, 0.002 * geo_.scale()); d > 1e-7 * geo_.scale() && !found; d /= 2)
      for (double sign : {1.0, -1.0}) {
        inner = {m.x - sign * d * normal.x, m.y - sign * d * normal.y};
        entry = {m.x + sign * d * normal.x, m.y + sign * d * normal.y};
        if (geo_.strictly_inside(inner, from) && geo_.strictly_inside(entry, to)) {
          found = true;
          break;
        }
      }
    if (!found) continue;
    // Approach the face head-on from a point a little way in (when there is room), so that paths
    // from one face to the next do not run along the border between them.
    Pose goal = inner;
    for (double back = std::min(0.3 * len, 0.05 * geo_.scale()); back > 4 * std::hypot(inner.x - m.x, inner.y - m.y); back /= 2) {
      Pose a{m.x + (inner.x - m.x) / std::hypot(inner.x - m.x, inner.y - m.y) * back,
             m.y + (inner.y - m.y) / std::hypot(inner.x - m.x, inner.y - m.y) * back};
      if (geo_.strictly_inside(a, from) && visible(a, inner, from)) {
        goal = a;
        break;
      }
    }
    // Dijkstra over start (0), the goal (1) and the pulled-in vertices.
    std::vector<Pose> all = {start, goal};
    all.insert(all.end(), nodes.begin(), nodes.end());
    const std::size_t n = all.size();
    std::vector<double> best(n, std::numeric_limits<double>::infinity());
    std::vector<std::size_t> prev(n, n);
    std::vector<bool> done(n, false);
    best[0] = 0;
    // A start on a border (never produced by the robot itself) may only reach the nearest node.
    std::size_t start_link = n;
    if (!start_free) {
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t j = 1; j < n; ++j)
        if (dist(start, all[j]) < nearest) nearest = dist(start, all[j]), start_link = j;
    }
    for (;;) {
      std::size_t u = n;
      for (std::size_t i = 0; i < n; ++i)
        if (!done[i] && best[i] < std::numeric_limits<double>::infinity() && (u == n || best[i] < best[u])) u = i;
      if (u == n || u == 1) break;
      done[u] = true;
      for (std::size_t v = 1; v < n; ++v) {
        if (done[v]) continue;
        double w = best[u] + dist(all[u], all[v]);
        if (w >= best[v]) continue;
        bool ok = (u == 0 && !start_free) ? v == start_link : visible(all[u], all[v], from);
        if (ok) best[v] = w, prev[v] = u;
      }
    }
    if (!done[1] && best[1] == std::numeric_limits<double>::infinity()) continue;
    std::vector<Pose> path;
    for (std::size_t v = 1; v != n; v = prev[v]) {
      path.push_back(all[v]);
      if (v == 0) break;
    }
    std::reverse(path.begin(), path.end());
    if (goal.x != inner.x || goal.y != inner.y) path.push_back(inner);
    path.push_back(entry);
    return {from, to, path};
  }
  throw InputError(from_region.where,
                   "the robot finds no way from its place in '" + from_region.name + "' to a face shared with '" +
                       map.regions[static_cast<std::size_t>(to)].name + "'",
                   {"expected the region to connect every point inside it with its shared faces"});
}

}  // namespace mnemo::sim
