// How long the robot's moves between adjacent regions are, as the GR(1) move costs the eager
// strategy ranks its forced layers by (gr1/spec.hpp MoveCost, synth/eager_layers.hpp).
//
// A move from region a to its neighbour b is measured as the executor drives it (sim/motion_planner.hpp
// leaves through the midpoint of the longest shared face): from a's centroid to that midpoint and on
// to b's centroid (centroid to centroid where the map lists the pair without a shared face). The
// lengths are rounded to tenths of the longest move, so a move costs 1 + 0..10: the 1 of a step
// keeps ties (and a move that stays, cost 1) ranked by steps, and the costs small integers, which
// the layers' fixpoint counts through.
#pragma once

#include <vector>

#include "gr1/spec.hpp"
#include "ltlmop/region_encoding.hpp"
#include "ltlmop/region_map.hpp"

namespace mnemo::ltlmop {

// The length of the move from proposition region a to b (RegionEncoding indices), in map units.
double move_length(const RegionMap& map, const RegionEncoding& encoding, int a, int b);

// One MoveCost per rounded length, over the encoding's region variables; empty for a one-region map.
std::vector<MoveCost> region_move_costs(const RegionMap& map, const RegionEncoding& encoding);

}  // namespace mnemo::ltlmop
