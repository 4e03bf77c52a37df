// The robot's region as system propositions, and the map's topology as GR(1) requirements.
//
// As LTLMoP with `use_region_bit_encoding`: the k proposition regions are encoded on
// ceil(log2 k) bits `bit0 ... bitN` (bit0 the most significant), region i (in region-file order,
// boundary and obstacles skipped) having code i. Requirements added to a spec: topology
// G(r_i -> X(r_i | neighbours of r_i)), a valid code always (codes >= k forbidden), and, when the
// task names one, the initial region. With k == 1 one bit is used; when k is a power of two every
// code is valid and no valid-code requirement is added.
//
// As LTLMoP without it (`use_region_bit_encoding: False`, RegionCoding::OnePerRegion): one system
// proposition per region, named as the region (a piece whose label is no identifier, or whose name
// is taken, is named as LTLMoP names pieces: p1 ... pN), and the mutual exclusion LTLMoP adds:
// exactly one region proposition holds, in sys_init and (primed) in sys_trans. Topology and the
// initial region are the same formulas over these propositions. Both codings name the same
// positions (region i <-> code i <-> proposition i), so a task's verdict is the same under either;
// the one-per-region coding has k variables instead of ceil(log2 k).
//
// The encoding stores variable indices: declare the inputs (sensors) before constructing it, since
// Gr1Spec::add_variable renumbers outputs when an input is added.
#pragma once

#include <string>
#include <vector>

#include "formula/formula.hpp"
#include "gr1/spec.hpp"
#include "ltlmop/region_map.hpp"

namespace mnemo::ltlmop {

enum class RegionCoding { Bits, OnePerRegion };

class RegionEncoding {
 public:
  // Declares the bit propositions (or one proposition per region) as system variables of `spec`
  // (appended after the outputs it already has) and remembers the map. Throws InputError when the
  // map has no proposition region or `spec` already has a proposition named like a bit (or, one per
  // region, when neither a region's name nor its pN name is free).
  RegionEncoding(const RegionMap& map, Gr1Spec& spec, RegionCoding coding = RegionCoding::Bits);

  RegionCoding coding() const { return coding_; }

  const std::vector<std::string>& region_names() const { return names_; }  // proposition regions
  int find(const std::string& region) const;                                // index in region_names, or -1
  // The variables that say the region, indices in spec: the bits (bit0 first), or region i's
  // proposition at i.
  const std::vector<int>& bit_vars() const { return bits_; }
  const std::vector<int>& neighbours(int region) const { return neighbours_.at(region); }
  int map_index(int region) const { return map_index_.at(region); }        // index in RegionMap::regions

  // The region whose code the bit variables hold in `values` (indexed like the spec's variables),
  // or -1 for a code that names no region (one per region: unless exactly one proposition holds). Reads a controller's state back as a place.
  int decode(const std::vector<bool>& values) const;

  // "the robot is in region i", read now or (primed) in the next state.
  Formula in_region(int region, bool primed = false) const;
  // X v = v for every region variable: the robot stays where it is.
  Formula stay() const;

  // The variables hold the code of a region (one per region: exactly one proposition holds); true
  // on bits when every code names a region.
  Formula valid_code(bool primed = false) const;
  const SourceLocation& where(int region) const { return where_.at(static_cast<std::size_t>(region)); }
  const std::string& map_path() const { return map_path_; }

  // Topology and valid-code (or mutual exclusion) requirements, appended to spec's sys_trans and
  // sys_init.
  void add_topology(Gr1Spec& spec) const;
  // The valid-code (or mutual exclusion) requirements alone (the fast-slow topology is its own:
  // english/fast_slow.hpp).
  void add_valid_codes(Gr1Spec& spec) const;

 private:
  RegionCoding coding_;
  std::vector<std::string> names_;
  std::vector<int> map_index_;   // region_names index -> RegionMap::regions index
  std::vector<int> bits_;
  std::vector<std::vector<int>> neighbours_;  // region_names indices, without the region itself
  std::vector<SourceLocation> where_;         // each region's definition in the .regions file
  std::string map_path_;
};

}  // namespace mnemo::ltlmop
