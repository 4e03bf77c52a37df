// Checks of a decomposition against the original polygons, computed independently of
// src/decompose: plain Boost polygons of the map's regions, point membership, distances, hulls.
#pragma once

#include <vector>

#include "decompose/decomposition.hpp"

namespace mnemo::decompose::test {

struct OracleOptions {
  // How far beyond D a mitred `near` may reach, as a factor of D (√2 for right-angled corners;
  // Boost's miter limit 5 bounds sharper ones).
  double miter_factor = 5.0;
  int grid = 48;  // sample points per side of the map's box
};

// (a) every sample point strictly inside piece k lies in exactly the names covered_by[k] says;
// (b) pieces are pairwise disjoint and their areas with dropped_area add up to the universe's;
// (c) adjacency is well formed, symmetric, and lists exactly the pairs sharing an edge;
// (f) decomposed_regions_text reads back as the same pieces and adjacency.
// Reports failures through GoogleTest's EXPECT macros.
void check_decomposition(const ltlmop::RegionMap& map, const std::vector<Locative>& locatives,
                         const Decomposition& d, const OracleOptions& options = {});

}  // namespace mnemo::decompose::test
