#include "sim/places.hpp"

#include <algorithm>

#include "exec/execution_model.hpp"

namespace mnemo::sim {

bool Place::contains(int region) const { return std::binary_search(regions.begin(), regions.end(), region); }

std::vector<Place> places_of_map(const ltlmop::RegionMap& map) {
  std::vector<Place> out;
  for (int r : proposition_regions(map)) {
    const auto& region = map.regions[static_cast<std::size_t>(r)];
    out.push_back({region.name, region.name, false, {r}, region.where});
  }
  return out;
}

std::vector<Place> places_of(const decompose::Decomposition& d) {
  std::vector<Place> out;
  for (const auto& n : d.names) {
    Place p{n.name, n.text.empty() ? n.name : n.text, n.locative, {}, n.where};
    for (int k : n.pieces)
      if (k >= 0 && k < d.piece_count()) p.regions.push_back(d.piece_region[static_cast<std::size_t>(k)]);
    std::sort(p.regions.begin(), p.regions.end());
    out.push_back(std::move(p));
  }
  return out;
}

int find_place(const std::vector<Place>& places, const std::string& name) {
  for (std::size_t i = 0; i < places.size(); ++i)
    if (places[i].text == name || places[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<std::string> place_texts(const std::vector<Place>& places) {
  std::vector<std::string> out;
  for (const auto& p : places) out.push_back(p.text);
  return out;
}

}  // namespace mnemo::sim
