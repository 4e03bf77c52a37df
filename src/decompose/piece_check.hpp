// A check of the pieces by points, independent of the boolean operations that cut them.
//
// Boost 1.74's overlay now and then returns, without throwing, pieces that overlap, leave a hole,
// lie in other names than the cell they came from, or cross themselves, where polygons share
// vertices exactly (2 of 400 random maps of tests/decompose, 116 and 245, before this check). The
// areas of such pieces can still add up, so decomposition.cpp's area checks do not see them.
// Validity and sample points on a grid over the universe do: each point clear of every border must
// lie in exactly one piece (or in a sliver left out) and in exactly the names that piece says cover
// it. Only point-in-polygon tests and distances, which do not go through the overlay.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "decompose/geometry.hpp"

namespace mnemo::decompose {

struct CheckedPiece {
  const BPolygon* polygon = nullptr;
  const std::vector<int>* covered = nullptr;  // indices into the name areas, ascending
};

struct PieceFault {
  BPoint where;
  std::string what;  // "lies in two pieces", ...
};

// A vertex of the first piece that is not a valid polygon (its outline crossing itself, say), or
// the first sample point (of grid x grid over the universe's box) where the pieces are wrong;
// points within `clearance` of a border of the universe, a name area, a piece or a sliver are
// skipped, as are points outside the universe.
std::optional<PieceFault> misplaced_point(const BMulti& universe, const std::vector<BMulti>& areas,
                                          const std::vector<CheckedPiece>& pieces,
                                          const std::vector<BPolygon>& slivers, double clearance, int grid = 40);

}  // namespace mnemo::decompose
