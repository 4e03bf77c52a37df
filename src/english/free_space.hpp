// The free space of a map as one region, as LTLMoP's `decompose` option makes it.
//
// LTLMoP decomposes the area inside the boundary that no region covers into regions `others` (its
// RegionMapping: `others = p5, p6, ...`) that the robot may cross; tasks whose named regions touch
// only that free space (DeliverMeals, robotWaiter) need it to move at all. Here it is one region
// `others`, adjacent to every region whose border runs along it, found by sampling: points just
// outside each region's edges that lie inside the boundary and in no region (nor obstacle). Free
// space under 0.5% of the boundary's area (slivers between hand-drawn polygons) is ignored. Joining
// all pieces into one region is permissive when the free space falls apart into separate pieces.
#pragma once

#include "ltlmop/region_map.hpp"

namespace mnemo::english {

// Adds the region `others` with its adjacency when the map has a boundary and free space; returns
// whether it did. A map that already has a region named `others` is left alone.
bool add_free_space(ltlmop::RegionMap& map);

}  // namespace mnemo::english
