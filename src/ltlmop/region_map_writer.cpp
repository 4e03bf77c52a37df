// Writes a RegionMap as LTLMoP's region editor does (JSON layout), see region_map.hpp.
#include <algorithm>
#include <sstream>

#include <nlohmann/json.hpp>

#include "ltlmop/region_map.hpp"

namespace mnemo::ltlmop {

namespace {

// Coordinates with all the digits a double needs, so a written map reads back exactly.
nlohmann::json pair(double x, double y) { return nlohmann::json::array({x, y}); }

}  // namespace

std::string write_region_map(const RegionMap& map) {
  nlohmann::json regions = nlohmann::json::array();
  for (const Region& r : map.regions) {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    for (std::size_t i = 0; i < r.outline.size(); ++i) {
      const Point& p = r.outline[i];
      x0 = i ? std::min(x0, p.x) : p.x, x1 = i ? std::max(x1, p.x) : p.x;
      y0 = i ? std::min(y0, p.y) : p.y, y1 = i ? std::max(y1, p.y) : p.y;
    }
    auto relative = [&](const std::vector<Point>& ring) {
      nlohmann::json out = nlohmann::json::array();
      for (const Point& p : ring) out.push_back(pair(p.x - x0, p.y - y0));
      return out;
    };
    nlohmann::json holes = nlohmann::json::array();
    for (const auto& h : r.holes) holes.push_back(relative(h));
    regions.push_back({{"name", r.name},
                       {"color", r.color},
                       {"type", "poly"},
                       {"position", pair(x0, y0)},
                       {"size", pair(x1 - x0, y1 - y0)},
                       {"points", relative(r.outline)},
                       {"holeList", holes}});
  }
  std::ostringstream out;
  out.precision(17);
  out << "# This is a region definition file for the LTLMoP toolkit.\n"
         "# Format details are described at the beginning of each section below.\n"
         "# Note that all values are separated by *tabs*.\n\n"
         "Background: # Relative path of background image file\nNone\n\n"
         "CalibrationPoints: # Vertices to use for map calibration: (vertex_region_name, vertex_index)\n\n"
         "Obstacles: # Names of regions to treat as obstacles\n";
  for (const Region& r : map.regions)
    if (r.obstacle) out << r.name << "\n";
  out << "\nRegions: # Stored as JSON string\n" << regions.dump(4) << "\n\n";
  out << "Transitions: # Region 1 Name, Region 2 Name, Bidirectional transition faces (face1_x1, face1_y1, "
         "face1_x2, face1_y2, face2_x1, ...)\n";
  for (const auto& adj : map.adjacency) {
    out << map.regions.at(adj.first).name << '\t' << map.regions.at(adj.second).name;
    for (const Face& f : adj.faces) out << '\t' << f.a.x << '\t' << f.a.y << '\t' << f.b.x << '\t' << f.b.y;
    out << "\n";
  }
  return out.str();
}

}  // namespace mnemo::ltlmop
