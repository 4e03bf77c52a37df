#include "decompose/piece_check.hpp"

#include <algorithm>
#include <limits>

namespace mnemo::decompose {

namespace {

double ring_distance(const BPoint& p, const BRing& ring) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < ring.size(); ++i)
    best = std::min(best, bg::distance(p, ltlmop::BSegment(ring[i], ring[i + 1])));
  return best;
}

double border_distance(const BPoint& p, const BPolygon& polygon) {
  double best = ring_distance(p, polygon.outer());
  for (const BRing& hole : polygon.inners()) best = std::min(best, ring_distance(p, hole));
  return best;
}

double border_distance(const BPoint& p, const BMulti& area) {
  double best = std::numeric_limits<double>::infinity();
  for (const BPolygon& polygon : area) best = std::min(best, border_distance(p, polygon));
  return best;
}

}  // namespace

std::optional<PieceFault> misplaced_point(const BMulti& universe, const std::vector<BMulti>& areas,
                                          const std::vector<CheckedPiece>& pieces,
                                          const std::vector<BPolygon>& slivers, double clearance, int grid) {
  for (const CheckedPiece& piece : pieces)
    if (!bg::is_valid(*piece.polygon))
      return PieceFault{piece.polygon->outer().front(), "is a vertex of a piece whose outline crosses itself"};
  if (universe.empty() || grid <= 0) return std::nullopt;
  const BBox box = bg::return_envelope<BBox>(universe);
  const double w = box.max_corner().x() - box.min_corner().x(), h = box.max_corner().y() - box.min_corner().y();
  std::vector<BBox> piece_boxes;
  for (const CheckedPiece& piece : pieces) piece_boxes.push_back(bg::return_envelope<BBox>(*piece.polygon));
  for (int i = 0; i < grid; ++i)
    for (int j = 0; j < grid; ++j) {
      // Offsets off the half-way points, so that the grid does not run along drawn axis-parallel
      // borders at round coordinates.
      const BPoint p(box.min_corner().x() + w * (i + 0.5 + 0.0917) / grid,
                     box.min_corner().y() + h * (j + 0.5 + 0.0613) / grid);
      if (!bg::within(p, universe) || border_distance(p, universe) < clearance) continue;
      bool near_border = false;
      std::vector<int> names;
      for (std::size_t n = 0; n < areas.size() && !near_border; ++n) {
        if (border_distance(p, areas[n]) < clearance) near_border = true;
        else if (bg::within(p, areas[n])) names.push_back(static_cast<int>(n));
      }
      std::vector<std::size_t> holding;
      for (std::size_t k = 0; k < pieces.size() && !near_border; ++k) {
        if (!bg::covered_by(p, piece_boxes[k])) continue;
        if (border_distance(p, *pieces[k].polygon) < clearance) near_border = true;
        else if (bg::within(p, *pieces[k].polygon)) holding.push_back(k);
      }
      if (near_border) continue;
      if (holding.size() > 1) return PieceFault{p, "lies in two pieces"};
      if (holding.empty()) {
        bool in_sliver = false;
        for (const BPolygon& s : slivers) in_sliver = in_sliver || !bg::disjoint(p, s) || border_distance(p, s) < clearance;
        if (!in_sliver) return PieceFault{p, "lies in no piece"};
        continue;
      }
      if (*pieces[holding.front()].covered != names) return PieceFault{p, "lies in a piece labelled with other names"};
    }
  return std::nullopt;
}

}  // namespace mnemo::decompose
