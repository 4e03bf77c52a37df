// LTLMoP's map (.regions): named polygonal regions, their adjacency, and the obstacles.
//
// Both of LTLMoP's region-file layouts are read: the JSON `Regions:` array ({name, color, type:
// poly|rect, position, size, points relative to position, holeList}) and the older tab-separated
// rows. Coordinates are as in the file (y grows downward). The region named `boundary` is the outer
// limit, never a proposition; regions listed under `Obstacles:` may not be entered and are not
// propositions either. Adjacency comes from `Transitions:` when present, else from shared edges
// (ltlmop/shared_edges.hpp); either way it includes pairs with the boundary and with obstacles
// (LTLMoP's files list them), which RegionEncoding ignores since those are not propositions.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "diag/diagnostic.hpp"

namespace mnemo::ltlmop {

struct Point {
  double x = 0, y = 0;
};

struct Region {
  std::string name;
  std::array<int, 3> color{128, 128, 128};  // RGB
  std::vector<Point> outline;               // absolute coordinates, in file order
  std::vector<std::vector<Point>> holes;    // absolute coordinates
  bool obstacle = false;
  SourceLocation where;                     // where the region is defined in the file
};

struct Face {  // a shared piece of border between two regions
  Point a, b;
};

struct RegionMap {
  std::string path;
  std::vector<Region> regions;      // every region in file order, boundary and obstacles included
  int boundary = -1;                // index in regions, or -1 when the file has none
  // For each pair of adjacent regions (indices into regions, first < second): the shared faces.
  struct Adjacency {
    int first = -1, second = -1;
    std::vector<Face> faces;
  };
  std::vector<Adjacency> adjacency;

  // The regions that are propositions, in file order: not the boundary, not obstacles.
  std::vector<int> proposition_regions() const;
  int find(const std::string& name) const;  // index in regions, or -1
  bool adjacent(int a, int b) const;
};

// Throws InputError (file:line:column) on a malformed file.
RegionMap read_region_map(const std::string& path);
RegionMap parse_region_map(const std::string& text, const std::string& path);

// The map in LTLMoP's JSON layout, every region a polygon (points relative to its bounding box's
// corner), with its Obstacles and a Transitions section listing `adjacency`: reading the text back
// gives the same regions, obstacles and adjacency.
std::string write_region_map(const RegionMap& map);

}  // namespace mnemo::ltlmop
