// The map's regions as Boost.Geometry polygons, and pieces back as Regions.
//
// Decomposition works on Boost's multi_polygons of doubles in the file's coordinates (y down).
// Every polygon taken from a Region is corrected (closed, oriented as Boost expects, holes the
// other way) and cleaned of repeated points and spikes (LTLMoP's region editor leaves both), since
// Boost's boolean operations assume valid input.
#pragma once

#include <boost/geometry/geometries/multi_polygon.hpp>

#include "ltlmop/region_map.hpp"
#include "ltlmop/region_polygon.hpp"

namespace mnemo::decompose {

namespace bg = boost::geometry;
using ltlmop::BBox;
using ltlmop::BPoint;
using ltlmop::BPolygon;
using ltlmop::BRing;
using BMulti = bg::model::multi_polygon<BPolygon>;

// The region's area as drawn (outline minus holes), valid for Boost's boolean operations.
BMulti region_area(const ltlmop::Region& region);
// The result of a boolean operation made fit for the next one: Boost sometimes leaves a spike (an
// edge running back along itself) where a computed intersection point lies on an input edge.
void clean(BMulti& area);
// A polygon as a Region's outline and holes (absolute coordinates, no repeated closing point).
void set_outline(ltlmop::Region& region, const BPolygon& polygon);

}  // namespace mnemo::decompose
