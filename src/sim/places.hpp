// The places a user names, over the map the robot runs on: each name of the task (a region of the
// original map, `others`, a locative such as "between r1 and r2") stands for the set of map pieces
// it covers (decompose/decomposition.hpp), and holds wherever the robot is in any of them.
//
// The controller and the robot work in pieces; the scenario's region conditions and the summary's
// visits speak in these names, so a scenario written for the original map keeps its meaning when
// the map is cut into pieces. A map that was not decomposed has one place per proposition region.
#pragma once

#include <string>
#include <vector>

#include "decompose/decomposition.hpp"
#include "diag/diagnostic.hpp"
#include "ltlmop/region_map.hpp"

namespace mnemo::sim {

struct Place {
  std::string name;          // as the task says it: "kitchen", "others", "between$r1$and$r2$"
  std::string text;          // for people: "kitchen", "others", "between r1 and r2"
  bool locative = false;
  std::vector<int> regions;  // RegionMap indices of its pieces in the map the robot runs on, ascending
  SourceLocation where;      // its definition (region file or locative phrase)

  bool contains(int region) const;
};

// One place per proposition region of `map`, named as the region (a map without pieces).
std::vector<Place> places_of_map(const ltlmop::RegionMap& map);
// The decomposition's names over d.pieces (pieces map indices, through d.piece_region).
std::vector<Place> places_of(const decompose::Decomposition& d);

// The place a user means by `name` (its task name or its text, e.g. "between r1 and r2"), or -1.
int find_place(const std::vector<Place>& places, const std::string& name);
// What a user may write, for "did you mean" and "expected one of": each place's text.
std::vector<std::string> place_texts(const std::vector<Place>& places);

}  // namespace mnemo::sim
