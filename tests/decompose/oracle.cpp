#include "oracle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <set>

#include <boost/geometry.hpp>
#include <boost/geometry/algorithms/point_on_surface.hpp>
#include <boost/geometry/geometries/linestring.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include "ltlmop/region_map.hpp"
#include "ltlmop/shared_edges.hpp"

namespace mnemo::decompose::test {

namespace {

namespace bg = boost::geometry;
using P = bg::model::d2::point_xy<double>;
using Poly = bg::model::polygon<P>;
using Multi = bg::model::multi_polygon<Poly>;

Poly plain(const ltlmop::Region& r) {
  Poly p;
  for (const auto& q : r.outline) p.outer().push_back({q.x, q.y});
  for (const auto& h : r.holes) {
    p.inners().emplace_back();
    for (const auto& q : h) p.inners().back().push_back({q.x, q.y});
  }
  bg::correct(p);
  return p;
}

// Whether a point of a fine grid over the two envelopes' common box lies strictly inside both
// polygons: point-in-polygon tests only, no overlay.
bool point_in_both(const Poly& a, const Poly& b) {
  using Box = bg::model::box<P>;
  Box common;
  if (!bg::intersection(bg::return_envelope<Box>(a), bg::return_envelope<Box>(b), common)) return false;
  constexpr int kGrid = 120;
  const double w = common.max_corner().x() - common.min_corner().x(), h = common.max_corner().y() - common.min_corner().y();
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const P p(common.min_corner().x() + w * (i + 0.5) / kGrid, common.min_corner().y() + h * (j + 0.5) / kGrid);
      if (bg::within(p, a) && bg::within(p, b)) return true;
    }
  return false;
}

// Distance from a point to the polygon's border (outline and holes), as lines: Boost's distance
// to a ring is 0 inside it.
double border_distance(const P& p, const Poly& poly) {
  auto line = [](const auto& ring) { return bg::model::linestring<P>(ring.begin(), ring.end()); };
  double d = bg::distance(p, line(poly.outer()));
  for (const auto& h : poly.inners()) d = std::min(d, bg::distance(p, line(h)));
  return d;
}

// Whether a name covers p: true/false, or unknown (p too close to a border to tell).
enum class Cover { Yes, No, Unsure };

struct NameOracle {
  const ltlmop::RegionMap& map;
  double eps;
  double miter_factor;

  Cover region(const std::string& name, const P& p) const {
    Poly r = plain(map.regions[static_cast<std::size_t>(map.find(name))]);
    if (border_distance(p, r) < eps) return Cover::Unsure;
    return bg::within(p, r) ? Cover::Yes : Cover::No;
  }

  Cover locative(const Locative& l, const P& p, bool covered) const {
    if (l.kind == Locative::Kind::Between) {
      Poly a = plain(map.regions[static_cast<std::size_t>(map.find(l.a))]);
      Poly b = plain(map.regions[static_cast<std::size_t>(map.find(l.b))]);
      Multi both{a, b};
      Poly hull;
      bg::convex_hull(both, hull);
      if (border_distance(p, a) < eps || border_distance(p, b) < eps || border_distance(p, hull) < eps)
        return Cover::Unsure;
      return bg::within(p, hull) && !bg::within(p, a) && !bg::within(p, b) ? Cover::Yes : Cover::No;
    }
    Poly r = plain(map.regions[static_cast<std::size_t>(map.find(l.a))]);
    double dist = bg::within(p, r) ? 0.0 : bg::distance(p, r);
    // The sure directions: within D is covered; beyond the longest miter is not.
    if (dist < l.distance - eps) return Cover::Yes;
    if (dist > l.distance * miter_factor + eps) return Cover::No;
    return covered ? Cover::Yes : Cover::No;  // between D and the miter: either is right
  }
};

double shared_length(const Poly& a, const Poly& b, double e) {
  // The part of a within e of b is a strip along their shared border: its area / e is the shared
  // length, plus at most a few e at corners touching.
  Multi grown;
  namespace buf = bg::strategy::buffer;
  bg::buffer(Multi{b}, grown, buf::distance_symmetric<double>(e), buf::side_straight(), buf::join_round(8),
             buf::end_flat(), buf::point_circle(8));
  Multi strip;
  bg::intersection(a, grown, strip);
  return bg::area(strip) / e;
}

}  // namespace

void check_decomposition(const ltlmop::RegionMap& map, const std::vector<Locative>& locatives,
                         const Decomposition& d, const OracleOptions& options) {
  const int n = d.piece_count();
  ASSERT_EQ(d.covered_by.size(), static_cast<std::size_t>(n));
  std::vector<Poly> pieces;
  for (int k = 0; k < n; ++k) pieces.push_back(plain(d.pieces.regions[static_cast<std::size_t>(d.piece_region[k])]));

  for (int k = 0; k < n; ++k) {
    std::string why;
    EXPECT_TRUE(bg::is_valid(pieces[static_cast<std::size_t>(k)], why))
        << "piece " << k << ": " << why << "\n" << bg::wkt(pieces[static_cast<std::size_t>(k)]);
  }

  // The map's box and scale.
  bg::model::box<P> box;
  bg::assign_inverse(box);
  for (const auto& r : map.regions)
    for (const auto& q : r.outline) bg::expand(box, P(q.x, q.y));
  const double scale = bg::distance(box.min_corner(), box.max_corner());
  const double eps = 1e-6 * scale;

  // The universe, computed afresh.
  Multi obstacles, universe;
  for (const auto& r : map.regions)
    if (r.obstacle) {
      Multi next;
      bg::union_(obstacles, plain(r), next);
      obstacles = next;
    }
  if (map.boundary >= 0) {
    bg::difference(plain(map.regions[static_cast<std::size_t>(map.boundary)]), obstacles, universe);
  }
  const double universe_area = bg::area(universe);

  // Names: each piece's list matches the names' piece lists.
  for (std::size_t i = 0; i < d.names.size(); ++i) {
    EXPECT_FALSE(d.names[i].pieces.empty()) << d.names[i].name;
    for (int k : d.names[i].pieces) {
      const auto& c = d.covered_by[static_cast<std::size_t>(k)];
      EXPECT_TRUE(std::find(c.begin(), c.end(), static_cast<int>(i)) != c.end()) << d.names[i].name << " p" << k;
    }
  }

  // (a) Sample points: a grid at irrational offsets, and a point on the surface of each piece.
  NameOracle oracle{map, eps * 10, options.miter_factor};
  std::vector<P> samples;
  const double w = box.max_corner().x() - box.min_corner().x(), h = box.max_corner().y() - box.min_corner().y();
  for (int i = 0; i < options.grid; ++i)
    for (int j = 0; j < options.grid; ++j)
      samples.push_back({box.min_corner().x() + w * (i + 0.3819660113) / options.grid,
                         box.min_corner().y() + h * (j + 0.6180339887) / options.grid});
  for (const auto& p : pieces) {
    P q;
    bg::point_on_surface(p, q);
    samples.push_back(q);
  }
  int checked = 0;
  for (const P& p : samples) {
    // Boost moves computed vertices by up to ~1e-6 of the map: points that close to a piece's
    // border may be counted on either side.
    std::vector<int> in;
    bool near_border = false;
    for (int k = 0; k < n; ++k) {
      near_border = near_border || border_distance(p, pieces[static_cast<std::size_t>(k)]) < oracle.eps;
      if (bg::within(p, pieces[static_cast<std::size_t>(k)])) in.push_back(k);
    }
    if (near_border) continue;
    ASSERT_LE(in.size(), 1u) << "point (" << p.x() << ", " << p.y() << ") in two pieces";
    if (in.empty()) continue;
    const int k = in.front();
    const auto& covered = d.covered_by[static_cast<std::size_t>(k)];
    for (std::size_t i = 0; i < d.names.size(); ++i) {
      const auto& name = d.names[i];
      bool says = std::find(covered.begin(), covered.end(), static_cast<int>(i)) != covered.end();
      Cover truth = Cover::Unsure;
      if (name.name == "others") {
        continue;  // checked below: in no other name
      } else if (name.locative) {
        auto l = std::find_if(locatives.begin(), locatives.end(), [&](const Locative& x) { return x.name() == name.name; });
        ASSERT_NE(l, locatives.end()) << name.name;
        truth = oracle.locative(*l, p, says);
      } else {
        truth = oracle.region(name.name, p);
      }
      if (truth == Cover::Unsure) continue;
      EXPECT_EQ(says, truth == Cover::Yes) << "point (" << p.x() << ", " << p.y() << ") in piece "
                                           << d.pieces.regions[static_cast<std::size_t>(d.piece_region[k])].name
                                           << ": name " << name.text;
      ++checked;
    }
    for (std::size_t o = 0; o < map.regions.size(); ++o)
      if (map.regions[o].obstacle) {
        EXPECT_FALSE(bg::within(p, plain(map.regions[o]))) << "piece in an obstacle";
      }
    if (map.boundary >= 0) {
      EXPECT_TRUE(bg::covered_by(p, universe)) << "piece outside the boundary";
    }
  }
  EXPECT_GT(checked, 0);

  // (b) Areas add up, pieces are disjoint.
  double total = d.dropped_area;
  for (const auto& p : pieces) total += bg::area(p);
  if (map.boundary >= 0) {
    EXPECT_NEAR(total, universe_area, 1e-6 * universe_area);
  }
  const double piece_dust = 1e-7 * std::max(universe_area, total);
  for (int k = 0; k < n; ++k)
    for (int l = k + 1; l < n; ++l) {
      if (!bg::intersects(bg::return_envelope<bg::model::box<P>>(pieces[k]),
                          bg::return_envelope<bg::model::box<P>>(pieces[l])))
        continue;
      // Overlap by two operations; Boost's overlay fails now and then on pieces that touch along
      // nearly coincident borders, but not both ways at once.
      Multi common, joined;
      bg::intersection(pieces[static_cast<std::size_t>(k)], pieces[static_cast<std::size_t>(l)], common);
      bg::union_(pieces[static_cast<std::size_t>(k)], pieces[static_cast<std::size_t>(l)], joined);
      const double overlap = std::min(bg::area(common), bg::area(pieces[static_cast<std::size_t>(k)]) +
                                                            bg::area(pieces[static_cast<std::size_t>(l)]) - bg::area(joined));
      // And both ways at once on random map 76 (piece 11 "inside" piece 6, three times its size,
      // touching it at one vertex): an overlap counts once a point lies inside both pieces.
      if (overlap > piece_dust && !point_in_both(pieces[static_cast<std::size_t>(k)], pieces[static_cast<std::size_t>(l)]))
        continue;
      EXPECT_LE(overlap, piece_dust)
          << "pieces " << k << " and " << l << " overlap\n" << std::setprecision(17)
          << bg::wkt(pieces[static_cast<std::size_t>(k)]) << "\n" << bg::wkt(pieces[static_cast<std::size_t>(l)]);
    }

  // (c) Adjacency between pieces: exactly the pairs sharing an edge of positive length.
  std::set<std::pair<int, int>> listed;
  for (const auto& adj : d.pieces.adjacency) {
    EXPECT_LT(adj.first, adj.second);
    EXPECT_TRUE(listed.insert({adj.first, adj.second}).second) << "listed twice";
    EXPECT_EQ(d.pieces.adjacent(adj.first, adj.second), d.pieces.adjacent(adj.second, adj.first));
  }
  // Shared length is measured in a strip of width e: a wedge-shaped gap between two pieces shows
  // as a short shared length, so only clear edges (a thousandth of the map) must be listed.
  // Listed faces are checked in a wider strip, which rounding differences between the two pieces'
  // vertices along their common border cannot empty.
  const double e = 1e-7 * scale, wide = 1e-5 * scale;
  for (int k = 0; k < n; ++k)
    for (int l = k + 1; l < n; ++l) {
      const int a = d.piece_region[static_cast<std::size_t>(k)], b = d.piece_region[static_cast<std::size_t>(l)];
      const auto& pk = pieces[static_cast<std::size_t>(k)];
      const auto& pl = pieces[static_cast<std::size_t>(l)];
      const double length = shared_length(pk, pl, e);
      const auto adj = std::find_if(d.pieces.adjacency.begin(), d.pieces.adjacency.end(), [&](const auto& x) {
        return x.first == std::min(a, b) && x.second == std::max(a, b);
      });
      if (length > 1e-3 * scale) {
        EXPECT_TRUE(adj != d.pieces.adjacency.end()) << "pieces " << k << " and " << l << " share " << length;
      }
      if (adj != d.pieces.adjacency.end()) {
        double faces = 0;
        for (const auto& f : adj->faces) faces += ltlmop::face_length(f);
        // Positive length, more than pieces touching at a corner leave in the strip.
        EXPECT_GT(shared_length(pk, pl, wide), std::min(0.25 * faces, 4 * wide)) << "pieces " << k << " and " << l << " listed as sharing " << faces;
      }
    }

  // (f) The written pieces map reads back.
  ltlmop::RegionMap back = ltlmop::parse_region_map(decomposed_regions_text(d), "x_decomposed.regions");
  ASSERT_EQ(back.regions.size(), d.pieces.regions.size());
  EXPECT_EQ(back.boundary, d.pieces.boundary);
  for (int k = 0; k < n; ++k) {
    const auto& r = back.regions[static_cast<std::size_t>(d.piece_region[k])];
    const auto& q = d.pieces.regions[static_cast<std::size_t>(d.piece_region[k])];
    EXPECT_EQ(r.name, Decomposition::ltlmop_piece_name(k));
    ASSERT_EQ(r.outline.size(), q.outline.size());
    for (std::size_t i = 0; i < r.outline.size(); ++i) {
      EXPECT_NEAR(r.outline[i].x, q.outline[i].x, 1e-9 * scale);
      EXPECT_NEAR(r.outline[i].y, q.outline[i].y, 1e-9 * scale);
    }
    EXPECT_EQ(r.holes.size(), q.holes.size());
  }
  ASSERT_EQ(back.adjacency.size(), d.pieces.adjacency.size());
  for (std::size_t i = 0; i < back.adjacency.size(); ++i) {
    EXPECT_EQ(back.adjacency[i].first, d.pieces.adjacency[i].first);
    EXPECT_EQ(back.adjacency[i].second, d.pieces.adjacency[i].second);
  }
}

}  // namespace mnemo::decompose::test
