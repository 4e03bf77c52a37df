// Adjacency of polygonal regions from their shared edges, for maps without a Transitions section.
//
// Two regions are adjacent when an edge of one and an edge of the other are collinear and overlap
// in a segment of positive length (touching at a corner is not adjacency: the robot cannot pass
// through a point). Edges are split where they overlap only in part, as LTLMoP's region editor does
// when it writes faces, so each face is the overlap of one edge of each region. Holes count as
// borders too. Coordinates may be floats: `tolerance` is the distance within which points are
// treated as lying on a line (by default a millionth of the map's extent).
#pragma once

#include <vector>

#include "ltlmop/region_map.hpp"

namespace mnemo::ltlmop {

// Every adjacent pair (first < second, in region-index order) with its faces.
std::vector<RegionMap::Adjacency> shared_edges(const std::vector<Region>& regions, double tolerance = -1);

// Length of a face, and whether point p lies on segment f (within tolerance).
double face_length(const Face& f);
bool on_face(const Point& p, const Face& f, double tolerance);

}  // namespace mnemo::ltlmop
