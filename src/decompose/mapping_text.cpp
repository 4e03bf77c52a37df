// LTLMoP's two records of a decomposition: the .spec's RegionMapping and the _decomposed.regions.
#include "decompose/decomposition.hpp"

namespace mnemo::decompose {

std::string region_mapping_text(const Decomposition& d) {
  std::string out;
  bool others = false;
  for (const auto& n : d.names) {
    others = others || n.name == "others";
    out.append(n.name).append(" =");
    for (std::size_t i = 0; i < n.pieces.size(); ++i)
      out.append(i ? ", " : " ").append(Decomposition::ltlmop_piece_name(n.pieces[i]));
    out.append("\n");
  }
  if (!others) out += "others = \n";
  return out;
}

std::string decomposed_regions_text(const Decomposition& d) {
  ltlmop::RegionMap map = d.pieces;
  for (int k = 0; k < d.piece_count(); ++k)
    map.regions[static_cast<std::size_t>(d.piece_region[static_cast<std::size_t>(k)])].name =
        Decomposition::ltlmop_piece_name(k);
  return ltlmop::write_region_map(map);
}

}  // namespace mnemo::decompose
