// The map cut into pieces, each covered by exactly one combination of named and locative regions.
//
// LTLMoP's `decompose` step: regions may overlap, and locative phrases (`near R`, `within D of R`,
// `between A and B`, locative.hpp) add regions of their own; the robot's position must still be one
// proposition value. So the area inside `boundary` (without obstacles) is cut into pieces, each the
// connected part of one cell of the arrangement: the set of points covered by exactly the same
// names. Each name then means the disjunction of its pieces; pieces covered by no name form the
// free space `others`. The region bits encode pieces (ltlmop/region_encoding.hpp over `pieces`),
// and the topology is the adjacency of pieces sharing an edge (ltlmop/shared_edges.hpp).
//
// Computed with Boost.Geometry (intersection, difference, union, buffer, convex hull; holes kept).
// Guarantees: pieces are disjoint, each lies in exactly the names `covered_by` says, and together
// with the `dropped` slivers they tile the boundary minus the obstacles (areas add up); checked by
// points after the cut (piece_check.hpp), since Boost 1.74's overlay can be wrong silently. Pieces
// are not made convex unless Options::convexify says so: the motion planner (sim/motion_planner.hpp)
// drives through non-convex pieces.
//
// When no two regions overlap and there are no locatives, every named region is exactly one piece,
// named as the region and in the map's order, so maps LTLMoP did not need to decompose keep their
// region codes.
#pragma once

#include <string>
#include <vector>

#include "decompose/locative.hpp"
#include "diag/diagnostic.hpp"
#include "ltlmop/region_map.hpp"

namespace mnemo::decompose {

struct Decomposition {
  ltlmop::RegionMap original;  // the map as read (boundary, regions, obstacles)
  // The pieces as a map: the original boundary (if any), then one Region per piece, in code order,
  // then the original obstacles (kept for drawing; never propositions), adjacency between pieces
  // from shared edges. A piece's Region::name is its label (below), so every later stage (encoding,
  // execution model, reports, plays) reads pieces under readable names.
  ltlmop::RegionMap pieces;
  // pieces.regions index of piece k (k = 0 .. number of pieces - 1, = its region code).
  std::vector<int> piece_region;

  struct Name {
    std::string name;      // as the task says it: the region's name, `others`, or Locative::name()
    std::string text;      // for people: "kitchen", "others", "between r1 and r2", "within 40 of r3"
    bool locative = false;
    SourceLocation where;  // the region's definition in the .regions file, or the locative phrase
    std::vector<int> pieces;  // piece numbers k, ascending; never empty (decompose() throws)
  };
  // The map's proposition regions in file order, then the locatives in the order given, then
  // `others` when some piece is covered by no name.
  std::vector<Name> names;
  std::vector<std::vector<int>> covered_by;  // per piece k: indices into names, ascending

  double dropped_area = 0;  // free-space slivers left out (under min_free_fraction, see Options)

  int piece_count() const { return static_cast<int>(piece_region.size()); }
  int find(const std::string& name) const;  // index in names, or -1
  // Piece k under LTLMoP's name, p1 .. pN, as in its RegionMapping and _decomposed.regions.
  // (Appended, not "p" + ...: GCC 12 warns falsely of overlapping memcpy in operator+(const char*, string&&).)
  static std::string ltlmop_piece_name(int k) { return std::string("p").append(std::to_string(k + 1)); }
};

struct Options {
  // Free-space pieces smaller than this fraction of the boundary's area, and thinner (mean width,
  // 2 area / perimeter) than this fraction of the map's diagonal, are slivers between hand-drawn
  // polygons, not places: left out (counted in dropped_area).
  double min_free_fraction = 0.005;
  // false (the .spec says `decompose: False`): regions are taken as drawn, no `others`, and a
  // locative or two overlapping regions are an error.
  bool decompose = true;
  // true (`convexify: True`): every non-convex piece is cut into convex ones (convex_pieces.hpp),
  // each covered by its piece's names.
  bool convexify = false;
};

// Throws InputError: at the locative's phrase when it names an unknown region (with the closest
// name) or when a `between` region is empty; at a region's definition when it has no piece left
// (inside obstacles or outside the boundary); at the second of two overlapping regions when
// options.decompose is false; at the map file when Boost's overlay fails to cut the map right
// three times over (each from the name areas moved a little further).
Decomposition decompose(const ltlmop::RegionMap& map, const std::vector<Locative>& locatives,
                        const Options& options = {});

// LTLMoP's RegionMapping section body, one line per name: `kitchen = p3`, `between$r1$and$r2$ = p14`,
// `others = p1, p2` (`others = ` when there is no free space, as LTLMoP writes it).
std::string region_mapping_text(const Decomposition& d);
// The pieces map in LTLMoP's layout with pieces named p1 .. pN (its _decomposed.regions).
std::string decomposed_regions_text(const Decomposition& d);

}  // namespace mnemo::decompose
