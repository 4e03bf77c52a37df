#include "ltlmop/region_encoding.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <stdexcept>

namespace mnemo::ltlmop {

namespace {

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

// Region i's proposition: its name where that is a free identifier, else LTLMoP's piece name.
std::vector<std::string> proposition_names(const std::vector<std::string>& regions, const Gr1Spec& spec,
                                           const std::string& map_path) {
  std::set<std::string> taken;
  std::vector<std::string> out;
  for (const auto& r : regions)
    if (is_identifier(r)) taken.insert(r);
  for (std::size_t i = 0; i < regions.size(); ++i) {
    std::string name = regions[i];
    if (!is_identifier(name) || spec.find(name) || std::count(regions.begin(), regions.end(), name) > 1)
      name = std::string("p").append(std::to_string(i + 1));
    if (spec.find(name) || (name != regions[i] && taken.count(name)) ||
        std::find(out.begin(), out.end(), name) != out.end()) {
      throw InputError(SourceLocation::whole_file(map_path), "region '" + regions[i] + "' has no free proposition name",
                       {"without region bits each region is a proposition named as the region, or pN for the N-th "
                        "piece: rename the region or the proposition '" + name + "'"});
    }
    out.push_back(name);
  }
  return out;
}

}  // namespace

RegionEncoding::RegionEncoding(const RegionMap& map, Gr1Spec& spec, RegionCoding coding)
    : coding_(coding), map_path_(map.path) {
  for (int i : map.proposition_regions()) {
    names_.push_back(map.regions[i].name);
    map_index_.push_back(i);
    where_.push_back(map.regions[i].where);
  }
  const int k = static_cast<int>(names_.size());
  if (k == 0) {
    throw InputError(SourceLocation::whole_file(map.path), "the map has no region the robot can be in",
                     {"every region is the boundary or an obstacle"});
  }
  if (coding == RegionCoding::OnePerRegion) {
    for (const auto& name : proposition_names(names_, spec, map.path)) bits_.push_back(spec.add_variable(name, Owner::Sys));
  }
  int bits = 1;
  while ((1 << bits) < k) ++bits;
  for (int b = 0; coding == RegionCoding::Bits && b < bits; ++b) {
    std::string name = "bit" + std::to_string(b);
    if (spec.find(name)) {
      throw InputError(SourceLocation::whole_file(map.path), "proposition '" + name + "' is already declared",
                       {"the region encoding names its bits bit0, bit1, ...: rename the proposition"});
    }
    bits_.push_back(spec.add_variable(name, Owner::Sys));
  }
  // Straight from the adjacency list (pairs with the boundary or an obstacle drop out), so large
  // decomposed maps cost their number of faces, not the square of their regions.
  std::vector<int> proposition_of(map.regions.size(), -1);
  for (int i = 0; i < k; ++i) proposition_of[map_index_[i]] = i;
  neighbours_.resize(k);
  for (const auto& adj : map.adjacency) {
    int a = proposition_of.at(adj.first), b = proposition_of.at(adj.second);
    if (a < 0 || b < 0 || a == b) continue;
    neighbours_[a].push_back(b);
    neighbours_[b].push_back(a);
  }
  for (auto& n : neighbours_) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
}

int RegionEncoding::find(const std::string& region) const {
  for (int i = 0; i < static_cast<int>(names_.size()); ++i)
    if (names_[i] == region) return i;
  return -1;
}

Formula RegionEncoding::in_region(int region, bool primed) const {
  if (region < 0 || region >= static_cast<int>(names_.size())) throw std::out_of_range("region index");
  // One per region: the mutual exclusion makes the proposition alone say it.
  if (coding_ == RegionCoding::OnePerRegion) return f_atom(bits_[static_cast<std::size_t>(region)], primed);
  const int n = static_cast<int>(bits_.size());
  std::vector<Formula> literals;
  for (int b = 0; b < n; ++b) {
    bool set = (region >> (n - 1 - b)) & 1;  // bit0 is the most significant, as in LTLMoP
    Formula atom = f_atom(bits_[b], primed);
    literals.push_back(set ? atom : f_not(atom));
  }
  return f_and(literals);
}

int RegionEncoding::decode(const std::vector<bool>& values) const {
  if (coding_ == RegionCoding::OnePerRegion) {
    int found = -1;
    for (std::size_t i = 0; i < bits_.size(); ++i) {
      if (!values.at(static_cast<std::size_t>(bits_[i]))) continue;
      if (found >= 0) return -1;
      found = static_cast<int>(i);
    }
    return found;
  }
  int code = 0;
  for (int v : bits_) code = code * 2 + (values.at(v) ? 1 : 0);
  return code < static_cast<int>(names_.size()) ? code : -1;
}

Formula RegionEncoding::stay() const {
  std::vector<Formula> same;
  for (int v : bits_) same.push_back(f_iff(f_atom(v, true), f_atom(v, false)));
  return f_and(same);
}

Formula RegionEncoding::valid_code(bool primed) const {
  const int k = static_cast<int>(names_.size());
  std::vector<Formula> codes;
  for (int i = 0; i < k; ++i) {
    if (coding_ == RegionCoding::Bits) {
      codes.push_back(in_region(i, primed));
      continue;
    }
    // LTLMoP's mutual exclusion: a disjunction of the k valuations with exactly one region.
    std::vector<Formula> only;
    for (int j = 0; j < k; ++j) only.push_back(i == j ? f_atom(bits_[j], primed) : f_not(f_atom(bits_[j], primed)));
    codes.push_back(f_and(only));
  }
  return f_or(codes);
}

void RegionEncoding::add_topology(Gr1Spec& spec) const {
  const int k = static_cast<int>(names_.size());
  for (int i = 0; i < k; ++i) {
    std::vector<Formula> next{in_region(i, true)};
    for (int j : neighbours_[i]) next.push_back(in_region(j, true));
    spec[Part::SysTrans].push_back({f_implies(in_region(i), f_or(next)), where_[i], -1});
  }
  add_valid_codes(spec);
}

void RegionEncoding::add_valid_codes(Gr1Spec& spec) const {
  if (coding_ == RegionCoding::Bits && static_cast<int>(names_.size()) == (1 << bits_.size()))
    return;  // every code names a region
  // From a valid code topology alone keeps the robot on valid codes; stating it for the next state
  // too keeps every transition relation self-contained (for checking and for readable diagnostics).
  spec[Part::SysInit].push_back({valid_code(false), SourceLocation::whole_file(map_path_), -1});
  spec[Part::SysTrans].push_back({valid_code(true), SourceLocation::whole_file(map_path_), -1});
}

}  // namespace mnemo::ltlmop
