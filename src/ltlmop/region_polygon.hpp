// A map's regions as Boost.Geometry shapes: the one set of model types that the map reader, the
// decomposition and the simulator share, and a Region as a polygon Boost can compute with.
//
// Coordinates stay the file's (y grows downward). region_polygon closes the rings and orients them
// as Boost expects (outline one way, holes the other), whatever way the file wound them; it repairs
// nothing else (decompose/geometry.hpp cleans spikes and self-crossings for boolean operations).
#pragma once

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>

#include <vector>

#include "ltlmop/region_map.hpp"

namespace mnemo::ltlmop {

using BPoint = boost::geometry::model::d2::point_xy<double>;
using BRing = boost::geometry::model::ring<BPoint>;
using BPolygon = boost::geometry::model::polygon<BPoint>;
using BSegment = boost::geometry::model::segment<BPoint>;
using BBox = boost::geometry::model::box<BPoint>;

inline BPoint to_bpoint(const Point& p) { return {p.x, p.y}; }

// The region as drawn, outline minus holes, closed and oriented for Boost.
BPolygon region_polygon(const Region& region);

}  // namespace mnemo::ltlmop
