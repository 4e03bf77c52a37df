// Convex pieces (LTLMoP's `convexify: True`), for motion planners that need convex regions.
//
// convex_pieces: a polygon (holes included) is cut by the vertical lines through its vertices.
// Inside a slab [x_i, x_i+1] no vertex lies strictly between the lines, so the edges crossing the
// slab do not cross one another there, and between the 1st and 2nd, the 3rd and 4th, ... of them
// (sorted by height at the slab's middle: the even-odd rule) lie trapezoids, triangles where two
// edges meet on a line: the trapezoidal decomposition of Seidel's and de Berg et al.'s textbook
// (Computational Geometry, ch. 6), here by slabs. The trapezoids come from the edges directly, not
// from Boost's overlay, and their corners on a vertex's line are that vertex exactly. Neighbours are
// then merged greedily while the convex hull of the two has their summed area (the union is then
// that hull, so convex), to keep the count small.
// Guarantees: every piece is convex and valid; the pieces are disjoint and cover the polygon (up to
// the merge tolerance, a billionth of the areas); a convex polygon without holes is its own piece.
//
// convexify: every non-convex piece of a decomposition cut so, each part covered by the names its
// piece was (a name means all its parts), labels numbered, adjacency from shared edges; checked by
// points with piece_check.hpp against the pieces before the cut.
#pragma once

#include <vector>

#include "decompose/decomposition.hpp"
#include "decompose/geometry.hpp"

namespace mnemo::decompose {

std::vector<BPolygon> convex_pieces(const BPolygon& polygon);

// Whether the polygon has no hole and its outline turns one way only (collinear vertices allowed):
// a cross-product test on the ring, independent of Boost's algorithms.
bool is_convex(const BPolygon& polygon);

// The decomposition with each non-convex piece replaced by its convex pieces (unchanged when every
// piece is convex). Throws InputError at the map file when the points check finds the cut wrong.
Decomposition convexify(Decomposition d);

}  // namespace mnemo::decompose
