// The polygon a locative phrase describes (locative.hpp), with Boost.Geometry.
//
//   near R / within D of R   buffer of R by D: distance_symmetric(D), join_miter (Boost's default
//                            limit 5), end_flat, point_circle, side_straight. Mitred corners reach
//                            beyond D at convex corners (up to D/sin(angle/2), capped by the
//                            limit), as LTLMoP's overEstimate offset polygon does; concave corners
//                            are exact. Holes of R shrink by D.
//   between A and B          convex hull of A ∪ B, minus A, minus B (LTLMoP's definition).
//
// Both are clipped to the boundary when the map has one. The regions named are proposition regions
// or obstacles (not the boundary); the decomposition cuts the obstacles out of every area.
#pragma once

#include "decompose/geometry.hpp"
#include "decompose/locative.hpp"
#include "ltlmop/region_map.hpp"

namespace mnemo::decompose {

// Throws InputError at locative.where when it names an unknown region (with the closest name) or the
// boundary, when the distance is not positive, or when a `between` is empty (the
// hull adds less than a billionth of A ∪ B).
BMulti locative_area(const ltlmop::RegionMap& map, const Locative& locative);

}  // namespace mnemo::decompose
