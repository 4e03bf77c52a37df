#include "ltlmop/move_lengths.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "ltlmop/region_polygon.hpp"
#include "ltlmop/shared_edges.hpp"

namespace mnemo::ltlmop {

namespace {

BPoint centroid(const Region& r) {
  BPoint c;
  boost::geometry::centroid(region_polygon(r), c);
  return c;
}

double distance(const BPoint& p, const BPoint& q) { return std::hypot(p.x() - q.x(), p.y() - q.y()); }

}  // namespace

double move_length(const RegionMap& map, const RegionEncoding& encoding, int a, int b) {
  const int ma = encoding.map_index(a), mb = encoding.map_index(b);
  const BPoint ca = centroid(map.regions[static_cast<std::size_t>(ma)]);
  const BPoint cb = centroid(map.regions[static_cast<std::size_t>(mb)]);
  const Face* longest = nullptr;
  for (const RegionMap::Adjacency& adj : map.adjacency) {
    if (!((adj.first == ma && adj.second == mb) || (adj.first == mb && adj.second == ma))) continue;
    for (const Face& f : adj.faces)
      if (longest == nullptr || face_length(f) > face_length(*longest)) longest = &f;
  }
  if (longest == nullptr) return distance(ca, cb);
  const BPoint mid((longest->a.x + longest->b.x) / 2, (longest->a.y + longest->b.y) / 2);
  return distance(ca, mid) + distance(mid, cb);
}

std::vector<MoveCost> region_move_costs(const RegionMap& map, const RegionEncoding& encoding) {
  struct Move {
    int from, to;
    double length;
  };
  std::vector<Move> moves;
  double longest = 0;
  const int k = static_cast<int>(encoding.region_names().size());
  for (int a = 0; a < k; ++a)
    for (int b : encoding.neighbours(a)) {
      moves.push_back({a, b, move_length(map, encoding, a, b)});
      longest = std::max(longest, moves.back().length);
    }
  std::map<int, std::vector<Formula>> by_extra;
  for (const Move& m : moves) {
    const int extra = longest > 0 ? static_cast<int>(std::lround(10 * m.length / longest)) : 0;
    if (extra > 0) by_extra[extra].push_back(f_and(encoding.in_region(m.from), encoding.in_region(m.to, true)));
  }
  std::vector<MoveCost> costs;
  for (auto& [extra, transitions] : by_extra) costs.push_back({f_or(transitions), extra});
  return costs;
}

}  // namespace mnemo::ltlmop
