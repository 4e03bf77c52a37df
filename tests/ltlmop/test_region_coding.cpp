// One proposition per region (RegionCoding::OnePerRegion, LTLMoP's use_region_bit_encoding: False)
// against the bits, on every corpus map and on rows of k squares: sys_init admits exactly the
// valuations with one region proposition true, sys_trans exactly the moves the bits allow between
// the same regions (staying and the map's adjacency), decode() inverts in_region(), and a region
// whose name is no free identifier gets LTLMoP's piece name p<k+1>.
#include <gtest/gtest.h>

#include "corpus.hpp"
#include "ltlmop/region_encoding.hpp"
#include "ltlmop/region_map.hpp"

namespace mnemo::ltlmop {
namespace {

RegionMap row_map(int k, const std::string& prefix = "r") {
  std::string text = "Regions: # Name, Type, Pos X, Pos Y, Width, Height, Color R, Color G, Color B\n";
  text += "boundary\trect\t0\t0\t" + std::to_string(k) + "\t1\t0\t0\t0\n";
  for (int i = 0; i < k; ++i) {
    std::string index = std::to_string(i);
    text.append(prefix).append(index).append("\trect\t").append(index).append("\t0\t1\t1\t1\t2\t3\n");
  }
  return parse_region_map(text, "row.regions");
}

// A valuation over spec's variables with region `code` in the encoding (all else false).
std::vector<bool> at(const Gr1Spec& spec, const RegionEncoding& enc, int code) {
  std::vector<bool> v(static_cast<std::size_t>(spec.num_vars()));
  CompiledFormula place(enc.in_region(code));
  // Search the region variables' valuations for the one in_region accepts: independent of how the
  // encoding lays codes out.
  const std::size_t n = enc.bit_vars().size();
  for (std::size_t bits = 0; bits < (std::size_t{1} << n); ++bits) {
    for (std::size_t b = 0; b < n; ++b) v[static_cast<std::size_t>(enc.bit_vars()[b])] = (bits >> b) & 1;
    if (place(v, v) && (enc.coding() == RegionCoding::Bits || __builtin_popcountll(bits) == 1)) return v;
  }
  ADD_FAILURE() << "no valuation for region " << code;
  return v;
}

void compare_codings(const RegionMap& map) {
  Gr1Spec with_bits, one_each;
  for (Gr1Spec* s : {&with_bits, &one_each}) s->add_variable("sensor", Owner::Env), s->add_variable("action", Owner::Sys);
  RegionEncoding bits(map, with_bits), props(map, one_each, RegionCoding::OnePerRegion);
  ASSERT_EQ(props.region_names(), bits.region_names());
  const int k = static_cast<int>(props.region_names().size());
  ASSERT_EQ(static_cast<int>(props.bit_vars().size()), k);
  bits.add_topology(with_bits);
  props.add_topology(one_each);
  ASSERT_NO_THROW(check_parts(one_each));
  CompiledFormula init(one_each.conjunction(Part::SysInit)), trans(one_each.conjunction(Part::SysTrans));
  CompiledFormula bits_trans(with_bits.conjunction(Part::SysTrans));
  for (int i = 0; i < k; ++i) {
    const std::vector<bool> here = at(one_each, props, i);
    EXPECT_EQ(props.decode(here), i);
    EXPECT_TRUE(init(here, here));
    for (int j = 0; j < k; ++j)
      EXPECT_EQ(trans(here, at(one_each, props, j)), bits_trans(at(with_bits, bits, i), at(with_bits, bits, j)))
          << props.region_names()[i] << " -> " << props.region_names()[j];
  }
  if (k > 12) return;  // below, every valuation of the region propositions
  for (std::size_t v = 0; v < (std::size_t{1} << k); ++v) {
    std::vector<bool> values(static_cast<std::size_t>(one_each.num_vars()));
    for (int b = 0; b < k; ++b) values[static_cast<std::size_t>(props.bit_vars()[b])] = (v >> b) & 1;
    const bool one = __builtin_popcountll(v) == 1;
    EXPECT_EQ(init(values, values), one) << v;
    EXPECT_EQ(props.decode(values) >= 0, one) << v;
    // Primed: no move leads to zero or two regions, from anywhere.
    if (!one) {
      EXPECT_FALSE(trans(at(one_each, props, 0), values)) << v;
    }
  }
}

TEST(RegionCoding, RowsBehaveAsTheBits) {
  for (int k : {1, 2, 3, 5, 8, 9}) {
    SCOPED_TRACE(k);
    RegionMap map = row_map(k);
    compare_codings(map);
    Gr1Spec spec;
    RegionEncoding props(map, spec, RegionCoding::OnePerRegion);
    EXPECT_EQ(spec.variables[static_cast<std::size_t>(props.bit_vars()[0])].name, "r0");
    EXPECT_FALSE(spec.find("bit0"));
  }
}

TEST(RegionCoding, CorpusMapsBehaveAsTheBits) {
  auto maps = test::corpus_files(".regions");
  if (maps.empty()) GTEST_SKIP() << "no LTLMoP corpus at " << test::corpus_dir();
  for (const auto& path : maps) {
    SCOPED_TRACE(path);
    compare_codings(read_region_map(path));
  }
}

TEST(RegionCoding, ANameTakenOrNoIdentifierBecomesPk) {
  RegionMap map = row_map(3);
  map.regions[2].name = "r1 & near r0";  // a piece label
  Gr1Spec spec;
  spec.add_variable("r2", Owner::Sys);  // a proposition of the task named as a region
  RegionEncoding props(map, spec, RegionCoding::OnePerRegion);
  std::vector<std::string> names;
  for (int v : props.bit_vars()) names.push_back(spec.variables[static_cast<std::size_t>(v)].name);
  EXPECT_EQ(names, (std::vector<std::string>{"r0", "p2", "p3"}));
  // No way out: region p1's name is taken, and so is its piece name p2.
  RegionMap clash = row_map(2, "p");
  Gr1Spec taken;
  taken.add_variable("p1", Owner::Sys);
  taken.add_variable("p2", Owner::Sys);
  try {
    RegionEncoding e(clash, taken, RegionCoding::OnePerRegion);
    ADD_FAILURE() << "p1 and p2 are both taken";
  } catch (const InputError& e) {
    EXPECT_NE(e.diagnostic().message.find("no free proposition name"), std::string::npos) << e.diagnostic().message;
  }
}

}  // namespace
}  // namespace mnemo::ltlmop
