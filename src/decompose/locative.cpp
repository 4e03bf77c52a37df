#include "decompose/locative.hpp"

#include <charconv>
#include <cmath>

#include "decompose/locative_area.hpp"

namespace mnemo::decompose {

namespace {

// The shortest text that reads back as the same distance: 50, 40, 12.5.
std::string number(double d) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, d);
  return ec == std::errc{} ? std::string(buf, end) : std::to_string(d);
}

// The region a locative refers to, or a located error saying why it cannot be used. An obstacle is
// a fine reference (LTLMoP's hideandseek goes "between Tree and Wall", two obstacles): the area
// is cut from the free space like any other, so the robot is never placed inside the obstacle.
// The boundary is not: near it or between it and a region is the whole map or nothing.
const ltlmop::Region& named_region(const ltlmop::RegionMap& map, const Locative& locative, const std::string& name) {
  int i = map.find(name);
  if (i < 0) {
    std::vector<std::string> known;
    for (std::size_t r = 0; r < map.regions.size(); ++r)
      if (static_cast<int>(r) != map.boundary) known.push_back(map.regions[r].name);
    std::vector<std::string> notes;
    std::string close = closest_name(name, known);
    if (!close.empty()) notes.push_back("did you mean '" + close + "'?");
    throw InputError(locative.where, "unknown region '" + name + "' in '" + locative.text() + "'", notes);
  }
  if (i == map.boundary) {
    throw InputError(locative.where, "the boundary cannot be named in '" + locative.text() + "'",
                     {"a locative names a region or an obstacle of the map"});
  }
  return map.regions[static_cast<std::size_t>(i)];
}

}  // namespace

std::string Locative::name() const {
  if (kind == Kind::Between) return "between$" + a + "$and$" + b + "$";
  return "near$" + a + "$" + number(distance) + "$";
}

std::string Locative::text() const {
  switch (kind) {
    case Kind::Near: return distance == kNearDistance ? "near " + a : "near " + a + " (" + number(distance) + ")";
    case Kind::Within: return "within " + number(distance) + " of " + a;
    case Kind::Between: return "between " + a + " and " + b;
  }
  return a;
}

bool operator==(const Locative& x, const Locative& y) {
  if (x.kind != y.kind || x.a != y.a) return false;
  return x.kind == Locative::Kind::Between ? x.b == y.b : x.distance == y.distance;
}

BMulti locative_area(const ltlmop::RegionMap& map, const Locative& locative) {
  BMulti out;
  if (locative.kind == Locative::Kind::Between) {
    BMulti a = region_area(named_region(map, locative, locative.a));
    BMulti b = region_area(named_region(map, locative, locative.b));
    // The hull of the two outlines' points, less A, then less B: no union of A and B, which Boost
    // 1.74's overlay gets wrong now and then where they share vertices (random maps 80 and 320
    // of tests/decompose lost most of `between` that way).
    BMulti both = a;
    both.insert(both.end(), b.begin(), b.end());
    BPolygon hull;
    bg::convex_hull(both, hull);
    BMulti hull_minus_a, hull_minus;
    bg::difference(hull, a, hull_minus_a);
    bg::difference(hull_minus_a, b, hull_minus);
    if (bg::area(hull_minus) <= 1e-9 * (bg::area(a) + bg::area(b))) {
      throw InputError(locative.where,
                       "the region between " + locative.a + " and " + locative.b + " is empty: " + locative.a +
                           " and " + locative.b + " touch or overlap so that their convex hull adds nothing",
                       {"'between A and B' is the convex hull of A and B without A and B"});
    }
    out = std::move(hull_minus);
  } else {
    if (!(locative.distance > 0) || !std::isfinite(locative.distance)) {
      throw InputError(locative.where, "the distance in '" + locative.text() + "' is not a positive number");
    }
    BMulti r = region_area(named_region(map, locative, locative.a));
    namespace buf = bg::strategy::buffer;
    bg::buffer(r, out, buf::distance_symmetric<double>(locative.distance), buf::side_straight(), buf::join_miter(),
               buf::end_flat(), buf::point_circle(32));
  }
  if (map.boundary >= 0) {
    BMulti clipped;
    bg::intersection(out, region_area(map.regions[static_cast<std::size_t>(map.boundary)]), clipped);
    out = std::move(clipped);
  }
  clean(out);
  return out;
}

}  // namespace mnemo::decompose
