#include "decompose/decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>

#include <fmt/format.h>

#include "decompose/convex_pieces.hpp"
#include "decompose/geometry.hpp"
#include "decompose/locative_area.hpp"
#include "decompose/piece_check.hpp"
#include "ltlmop/shared_edges.hpp"

namespace mnemo::decompose {

namespace {

constexpr std::array<int, 3> kFreeSpaceColor{220, 220, 220};
// Numerical debris of the boolean operations: a polygon of less than a billionth of the universe's
// area, or a needle whose mean width (2 area / perimeter) is under a millionth of the map's extent
// (the tolerance within which ltlmop::shared_edges sees borders as one).
struct Dust {
  double area = 0, width = 0;
  bool operator()(const BPolygon& p) const {
    const double a = bg::area(p);
    return a <= area || 2 * a <= width * bg::perimeter(p);
  }
  bool all(const BMulti& m) const { return std::all_of(m.begin(), m.end(), *this); }
};

// A cell of the arrangement under construction: a connected part of the points covered by
// exactly `covered`.
struct Cell {
  BPolygon area;
  std::vector<int> covered;  // indices into the name areas, ascending
};

struct Piece {
  BPolygon polygon;
  std::vector<int> covered;  // as Cell::covered
  BPoint corner;             // the outline's smallest vertex (x, then y): a deterministic tie-break
};

BPoint smallest_vertex(const BPolygon& p) {
  BPoint best = p.outer().front();
  for (const auto& q : p.outer())
    if (std::tie(q.x(), q.y()) < std::tie(best.x(), best.y())) best = q;
  return best;
}

// C ∩ N and C − N, checked: Boost 1.74's overlay now and then loses or doubles a part of C where
// C and N share vertices or nearly so. A pair is accepted when its areas add up to C's and the
// intersection's area is the one the union implies (|C| + |N| − |C ∪ N|, a third, independent
// operation); when the direct pair fails, each side is computed from the other instead.
bool split(const BPolygon& c, const BMulti& n, BMulti& in, BMulti& out, std::string& why) {
  const double whole = bg::area(c), tolerance = 1e-9 * (whole + bg::area(n));
  // |C ∩ N| from unions, part by part (N's parts are disjoint); a union that fails shows as an
  // impossible area, and then there is no arbiter.
  double expected_in = 0;
  bool arbiter = true;
  for (const auto& part : n) {
    BMulti joined;
    bg::union_(c, part, joined);
    const double common = whole + bg::area(part) - bg::area(joined);
    arbiter = arbiter && common >= -tolerance && common <= std::min(whole, bg::area(part)) + tolerance;
    expected_in += common;
  }
  auto good = [&](const BMulti& i, const BMulti& o) {
    return std::abs(bg::area(i) + bg::area(o) - whole) <= tolerance &&
           (!arbiter || std::abs(bg::area(i) - expected_in) <= tolerance);
  };
  bg::intersection(c, n, in);
  clean(in);
  bg::difference(c, n, out);
  clean(out);
  // Without an arbiter a wrong pair can add up (nothing in, all out): fail, and let the caller
  // move N a little.
  if (!arbiter) {
    why = "a union failed";
    return false;
  }
  if (good(in, out)) return true;
  BMulti other;
  bg::difference(c, in, other);
  clean(other);
  if (good(in, other)) {
    out = std::move(other);
    return true;
  }
  other.clear();
  bg::difference(c, out, other);
  clean(other);
  if (good(other, out)) {
    in = std::move(other);
    return true;
  }
  why = "C " + std::to_string(whole) + " in " + std::to_string(bg::area(in)) + " out " + std::to_string(bg::area(out)) +
        " expected in " + std::to_string(expected_in);
  return false;
}

// Every cell C split into the parts of C ∩ N and of C − N (into next); false when a split fails.
bool step(std::vector<Cell>& cells, const BMulti& area, int n, const Dust& dust, std::vector<Cell>& next,
          std::string& why) {
  const BBox box = bg::return_envelope<BBox>(area);
  for (const Cell& cell : cells) {
    if (!bg::intersects(bg::return_envelope<BBox>(cell.area), box)) {
      next.push_back(cell);
      continue;
    }
    BMulti in, out;
    if (!split(cell.area, area, in, out, why)) return false;
    if (dust.all(in)) {
      next.push_back(cell);
      continue;
    }
    std::vector<int> covered = cell.covered;
    covered.push_back(n);
    if (dust.all(out)) {
      next.push_back({cell.area, std::move(covered)});
      continue;
    }
    for (auto& p : in) next.push_back({std::move(p), covered});
    for (auto& p : out) next.push_back({std::move(p), cell.covered});
  }
  return true;
}

BMulti translated(const BMulti& area, double dx, double dy) {
  BMulti moved;
  bg::transform(area, moved, bg::strategy::transform::translate_transformer<double, 2, 2>(dx, dy));
  return moved;
}

// The universe cut by each name area in turn: every cell C becomes the parts of C ∩ N and of
// C − N. A side of dust is not split off, so that neighbouring cells keep the same border vertices.
// Nothing, with `why` said, when Boost cannot split a cell however N is moved.
std::optional<std::vector<Cell>> arrangement(const BMulti& universe, const std::vector<BMulti>& areas, const Dust& dust,
                                             std::string& why) {
  std::vector<Cell> cells;
  for (const auto& p : universe) cells.push_back({p, {}});
  for (std::size_t n = 0; n < areas.size(); ++n) {
    // Boost fails where a cell and N share vertices exactly or nearly; N moved by a few
    // ten-millionths of the map (far below shared_edges' tolerance) no longer does.
    std::vector<Cell> next;
    bool done = false;
    for (int attempt = 0; attempt < 4 && !done; ++attempt) {
      const double shift = 1e-7 * attempt * dust.width * 1e6;
      const BMulti area = attempt == 0 ? areas[n] : translated(areas[n], shift, 0.618 * shift);
      done = step(cells, area, static_cast<int>(n), dust, next, why);
      if (!done) next.clear();
    }
    if (!done) {
      why = "Boost.Geometry could not split a piece (its areas do not add up: " + why + ")";
      return std::nullopt;
    }
    cells = std::move(next);
  }
  why.clear();  // a split that failed before a move of N made it work is no failure
  return cells;
}

std::vector<BMulti> nudged(const std::vector<BMulti>& areas, double shift) {
  std::vector<BMulti> out;
  for (const BMulti& a : areas) out.push_back(translated(a, -0.382 * shift, shift));
  return out;
}

BMulti union_of(const std::vector<BMulti>& areas) {
  BMulti out;
  for (const auto& a : areas) {
    BMulti next;
    bg::union_(out, a, next);
    out = std::move(next);
  }
  return out;
}

// With `decompose: False`: the regions as drawn are the pieces, and nothing may make that wrong.
Decomposition as_drawn(const ltlmop::RegionMap& map, const std::vector<Locative>& locatives,
                       const std::vector<BMulti>& areas, const Dust& dust) {
  const std::string forbids = "the .spec's `decompose: False` forbids it (LTLMoP decomposes the map only when "
                              "`decompose: True`)";
  if (!locatives.empty()) {
    throw InputError(locatives.front().where, "'" + locatives.front().text() + "' needs the map decomposed",
                     {forbids});
  }
  const std::vector<int> props = map.proposition_regions();
  for (std::size_t j = 0; j < props.size(); ++j)
    for (std::size_t i = 0; i < j; ++i) {
      BMulti common;
      bg::intersection(areas[i], areas[j], common);
      if (!dust.all(common)) {
        const auto& later = map.regions[static_cast<std::size_t>(props[j])];
        throw InputError(later.where,
                         "region '" + later.name + "' overlaps region '" +
                             map.regions[static_cast<std::size_t>(props[i])].name + "'",
                         {forbids});
      }
    }
  Decomposition d;
  d.original = map;
  d.pieces.path = map.path;
  std::vector<int> index(map.regions.size(), -1);  // original region -> pieces.regions
  auto add = [&](int r) {
    index[static_cast<std::size_t>(r)] = static_cast<int>(d.pieces.regions.size());
    d.pieces.regions.push_back(map.regions[static_cast<std::size_t>(r)]);
  };
  if (map.boundary >= 0) d.pieces.boundary = 0, add(map.boundary);
  for (std::size_t k = 0; k < props.size(); ++k) {
    d.piece_region.push_back(static_cast<int>(d.pieces.regions.size()));
    add(props[k]);
    const auto& r = map.regions[static_cast<std::size_t>(props[k])];
    d.names.push_back({r.name, r.name, false, r.where, {static_cast<int>(k)}});
    d.covered_by.push_back({static_cast<int>(k)});
  }
  for (std::size_t r = 0; r < map.regions.size(); ++r)
    if (index[r] < 0 && map.regions[r].obstacle) add(static_cast<int>(r));
  for (const auto& adj : map.adjacency) {
    int a = index[static_cast<std::size_t>(adj.first)], b = index[static_cast<std::size_t>(adj.second)];
    if (a < 0 || b < 0) continue;
    d.pieces.adjacency.push_back({std::min(a, b), std::max(a, b), adj.faces});
  }
  return d;
}

std::string decomposed_path(const std::string& path) {
  const std::string ext = ".regions";
  if (path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0)
    return path.substr(0, path.size() - ext.size()) + "_decomposed" + ext;
  return path.empty() ? path : path + "_decomposed";
}

Decomposition decompose_map(const ltlmop::RegionMap& map, const std::vector<Locative>& given,
                            const Options& options) {
  // The names: proposition regions in file order, then each distinct locative once.
  std::vector<Decomposition::Name> names;
  std::vector<BMulti> areas;
  std::vector<std::array<int, 3>> colors;
  for (int r : map.proposition_regions()) {
    const auto& region = map.regions[static_cast<std::size_t>(r)];
    names.push_back({region.name, region.name, false, region.where, {}});
    areas.push_back(region_area(region));
    colors.push_back(region.color);
  }
  std::vector<Locative> locatives;
  for (const Locative& l : given) {
    if (std::any_of(locatives.begin(), locatives.end(), [&](const Locative& m) { return m.name() == l.name(); }))
      continue;
    locatives.push_back(l);
    names.push_back({l.name(), l.text(), true, l.where, {}});
    areas.push_back(locative_area(map, l));
    colors.push_back(map.regions[static_cast<std::size_t>(map.find(l.a))].color);
  }

  std::vector<BMulti> obstacle_areas;
  for (std::size_t r = 0; r < map.regions.size(); ++r)
    if (map.regions[r].obstacle && static_cast<int>(r) != map.boundary)
      obstacle_areas.push_back(region_area(map.regions[r]));
  const BMulti obstacles = union_of(obstacle_areas);
  const BMulti outer =
      map.boundary >= 0 ? region_area(map.regions[static_cast<std::size_t>(map.boundary)]) : union_of(areas);
  BMulti universe;
  bg::difference(outer, obstacles, universe);
  clean(universe);
  const BBox extent = bg::return_envelope<BBox>(universe.empty() ? outer : universe);
  const Dust dust{1e-9 * bg::area(universe), 1e-6 * bg::distance(extent.min_corner(), extent.max_corner())};

  if (!options.decompose) return as_drawn(map, locatives, areas, dust);

  // The connected parts of the cells are the pieces; free-space slivers are left out.
  const double sliver = options.min_free_fraction * bg::area(outer);
  const double thin_width = options.min_free_fraction * bg::distance(extent.min_corner(), extent.max_corner());
  Decomposition d;
  d.original = map;
  std::vector<Piece> pieces;
  // Boost's overlay can be wrong without saying so (piece_check.hpp): the pieces are checked by
  // points, and when wrong cut again from the name areas moved by a few ten-millionths of the map.
  const double diagonal = bg::distance(extent.min_corner(), extent.max_corner());
  std::string failure;
  for (int attempt = 0; attempt < 3; ++attempt) {
    pieces.clear();
    d.dropped_area = 0;
    failure.clear();
    std::optional<std::vector<Cell>> cells =
        arrangement(universe, attempt == 0 ? areas : nudged(areas, 3e-7 * attempt * diagonal), dust, failure);
    if (!cells) continue;
    std::vector<BPolygon> slivers;
    for (Cell& cell : *cells) {
      const double a = bg::area(cell.area);
      // A small free cell is a sliver only when it is thin too (a gap between polygons drawn by
      // hand); a small but wide one is a passage (hideandseek's 13-unit corridor between Closet and
      // Classroom1, 0.48 % of the map, is the Closet's only way out).
      const bool thin = 2 * a < thin_width * bg::perimeter(cell.area);
      if (dust(cell.area) || (cell.covered.empty() && a < sliver && thin)) {
        d.dropped_area += a;
        slivers.push_back(std::move(cell.area));
        continue;
      }
      BPoint corner = smallest_vertex(cell.area);
      pieces.push_back({std::move(cell.area), std::move(cell.covered), corner});
    }
    std::vector<CheckedPiece> checked;
    for (const Piece& piece : pieces) checked.push_back({&piece.polygon, &piece.covered});
    // Sample points this close to a border are not judged: far beyond the nudges and the dust,
    // far below a place's width.
    if (auto fault = misplaced_point(universe, areas, checked, slivers, 1e-4 * diagonal))
      failure = fmt::format("the point ({:.6g}, {:.6g}) {}", fault->where.x(), fault->where.y(), fault->what);
    if (failure.empty()) break;
  }
  if (!failure.empty()) {
    throw InputError(SourceLocation::whole_file(map.path), "the map could not be cut into pieces: " + failure,
                     {"Boost.Geometry's overlay (1.74) can fail where regions share vertices exactly; moving one of "
                      "those vertices a little avoids it"});
  }
  std::sort(pieces.begin(), pieces.end(), [](const Piece& x, const Piece& y) {
    return std::make_tuple(x.covered.empty(), std::cref(x.covered), x.corner.x(), x.corner.y()) <
           std::make_tuple(y.covered.empty(), std::cref(y.covered), y.corner.x(), y.corner.y());
  });

  const bool free_space = !pieces.empty() && pieces.back().covered.empty();
  const int others = static_cast<int>(names.size());
  if (free_space) {
    SourceLocation where =
        map.boundary >= 0 ? map.regions[static_cast<std::size_t>(map.boundary)].where : SourceLocation{};
    names.push_back({"others", "others", false, where, {}});
  }
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    std::vector<int> covered = pieces[k].covered.empty() ? std::vector<int>{others} : pieces[k].covered;
    for (int n : covered) names[static_cast<std::size_t>(n)].pieces.push_back(static_cast<int>(k));
    d.covered_by.push_back(std::move(covered));
  }
  for (const auto& n : names) {
    if (n.pieces.empty()) {
      throw InputError(n.where, (n.locative ? "'" + n.text + "'" : "region '" + n.name + "'") +
                                    " has no area inside the boundary outside the obstacles",
                       {"every name the task may use must be a place the robot can be in"});
    }
  }

  // Labels: the covering names, numbered where several pieces share them; a region that is one
  // piece of its own keeps its name.
  std::vector<std::string> labels;
  std::map<std::string, int> label_count;
  for (const auto& covered : d.covered_by) {
    std::string label;
    for (int n : covered) label.append(label.empty() ? "" : " & ").append(names[static_cast<std::size_t>(n)].text);
    labels.push_back(label);
    ++label_count[label];
  }
  std::map<std::string, int> label_seen;
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const auto& covered = d.covered_by[k];
    const auto& first = names[static_cast<std::size_t>(covered.front())];
    bool own_region = covered.size() == 1 && !first.locative && first.pieces.size() == 1;
    if (label_count[labels[k]] > 1 && !own_region) labels[k].append(" ").append(std::to_string(++label_seen[labels[k]]));
  }

  d.pieces.path = decomposed_path(map.path);
  if (map.boundary >= 0) {
    d.pieces.boundary = 0;
    d.pieces.regions.push_back(map.regions[static_cast<std::size_t>(map.boundary)]);
  }
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    ltlmop::Region r;
    r.name = labels[k];
    const int first = d.covered_by[k].front();
    r.color = first == others && free_space ? kFreeSpaceColor : colors[static_cast<std::size_t>(first)];
    r.where = names[static_cast<std::size_t>(first)].where;
    set_outline(r, pieces[k].polygon);
    d.piece_region.push_back(static_cast<int>(d.pieces.regions.size()));
    d.pieces.regions.push_back(std::move(r));
  }
  for (std::size_t r = 0; r < map.regions.size(); ++r)
    if (map.regions[r].obstacle && static_cast<int>(r) != map.boundary) d.pieces.regions.push_back(map.regions[r]);
  d.pieces.adjacency = ltlmop::shared_edges(d.pieces.regions);
  d.names = std::move(names);
  return d;
}

}  // namespace

int Decomposition::find(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i].name == name) return static_cast<int>(i);
  return -1;
}

Decomposition decompose(const ltlmop::RegionMap& map, const std::vector<Locative>& locatives,
                        const Options& options) {
  try {
    Decomposition d = decompose_map(map, locatives, options);
    return options.convexify ? convexify(std::move(d)) : d;
  } catch (const bg::exception& e) {
    // Boost refuses polygons it cannot make valid (an outline crossing itself badly).
    throw InputError(SourceLocation::whole_file(map.path), "the map's regions cannot be decomposed", {e.what()});
  }
}

}  // namespace mnemo::decompose
