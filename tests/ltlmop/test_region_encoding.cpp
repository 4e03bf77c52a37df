// The region bit encoding (ltlmop/region_encoding.hpp), as LTLMoP's use_region_bit_encoding: on
// maps of k squares every code is distinct and codes past k-1 are forbidden, the boundary and
// obstacles are no propositions, and on every corpus map the allowed moves are exactly the map's
// adjacency (and staying), checked against LTLMoP's own slugsin for the firefighting example.
#include <algorithm>
#include <numeric>

#include <gtest/gtest.h>

#include "corpus.hpp"
#include "io/slugsin.hpp"
#include "ltlmop/region_encoding.hpp"
#include "ltlmop/region_map.hpp"

namespace mnemo::ltlmop {
namespace {

using test::corpus_dir;

// A map of k unit squares in a row (plus a boundary around them): square i touches i-1 and i+1.
RegionMap row_map(int k) {
  std::string text = "Regions: # Name, Type, Pos X, Pos Y, Width, Height, Color R, Color G, Color B\n";
  text += "boundary\trect\t0\t0\t" + std::to_string(k) + "\t1\t0\t0\t0\n";
  for (int i = 0; i < k; ++i) {
    std::string index = std::to_string(i);
    text.append("r").append(index).append("\trect\t").append(index).append("\t0\t1\t1\t1\t2\t3\n");
  }
  return parse_region_map(text, "row.regions");
}

// Assignment of the bit variables to `code` (bit0 most significant) in a vector over all variables.
void set_code(std::vector<bool>& state, const RegionEncoding& enc, int code) {
  const int n = static_cast<int>(enc.bit_vars().size());
  for (int b = 0; b < n; ++b) state[enc.bit_vars()[b]] = (code >> (n - 1 - b)) & 1;
}

// Which (from, to) code pairs the sys_trans requirements allow, all other variables false.
std::vector<std::vector<bool>> allowed_moves(const Gr1Spec& spec, const RegionEncoding& enc) {
  const int codes = 1 << enc.bit_vars().size();
  std::vector<std::vector<bool>> out(codes, std::vector<bool>(codes));
  CompiledFormula trans(spec.conjunction(Part::SysTrans));
  for (int c = 0; c < codes; ++c) {
    for (int d = 0; d < codes; ++d) {
      std::vector<bool> now(spec.num_vars()), next(spec.num_vars());
      set_code(now, enc, c);
      set_code(next, enc, d);
      out[c][d] = trans(now, next);
    }
  }
  return out;
}

TEST(RegionEncoding, CodesAreDistinctAndInvalidCodesForbidden) {
  for (int k : {1, 2, 3, 4, 5, 7, 8, 9, 13}) {
    SCOPED_TRACE(k);
    RegionMap map = row_map(k);
    Gr1Spec spec;
    spec.add_variable("sensor", Owner::Env);
    spec.add_variable("action", Owner::Sys);
    RegionEncoding enc(map, spec);
    int bits = 1;
    while ((1 << bits) < k) ++bits;
    ASSERT_EQ(static_cast<int>(enc.bit_vars().size()), bits);
    EXPECT_EQ(spec.variables[enc.bit_vars()[0]].name, "bit0");
    EXPECT_EQ(spec.variables[enc.bit_vars()[0]].owner, Owner::Sys);
    ASSERT_EQ(static_cast<int>(enc.region_names().size()), k);
    EXPECT_EQ(enc.find("r0"), 0);
    EXPECT_EQ(enc.map_index(0), 1);  // the boundary is the file's first region
    EXPECT_EQ(enc.find("boundary"), -1);
    enc.add_topology(spec);
    EXPECT_NO_THROW(check_parts(spec));
    Formula init = spec.conjunction(Part::SysInit);
    for (int code = 0; code < (1 << bits); ++code) {
      std::vector<bool> now(spec.num_vars()), next(spec.num_vars());
      set_code(now, enc, code);
      set_code(next, enc, code);
      // Exactly the region with this code holds (none for an invalid code).
      for (int i = 0; i < k; ++i) {
        EXPECT_EQ(evaluate(enc.in_region(i), now, next), i == code);
        EXPECT_EQ(evaluate(enc.in_region(i, true), now, next), i == code);
      }
      EXPECT_EQ(evaluate(init, now, next), code < k) << code;
      EXPECT_EQ(enc.decode(now), code < k ? code : -1);
      EXPECT_TRUE(evaluate(enc.stay(), now, next));
    }
    // Topology: from a valid code exactly the region itself and its neighbours; never into an
    // invalid code.
    auto moves = allowed_moves(spec, enc);
    for (int c = 0; c < k; ++c)
      for (int d = 0; d < (1 << bits); ++d) EXPECT_EQ(moves[c][d], d < k && std::abs(c - d) <= 1) << c << "->" << d;
    for (int c = 0; c < k; ++c) {
      std::vector<bool> now(spec.num_vars()), next(spec.num_vars());
      set_code(now, enc, c);
      set_code(next, enc, (c + 1) % k);
      EXPECT_EQ(evaluate(enc.stay(), now, next), k == 1);
    }
    // One topology requirement per region, located at the region's definition.
    int located = 0;
    for (const auto& r : spec[Part::SysTrans])
      if (r.where.line > 0) ++located;
    EXPECT_EQ(located, k);
    ASSERT_FALSE(spec[Part::SysTrans].empty());
    EXPECT_EQ(spec[Part::SysTrans][0].where.line, 3);  // r0 is the file's third line
    EXPECT_EQ(spec[Part::SysInit].size(), (k == (1 << bits)) ? 0u : 1u);
  }
}

TEST(RegionEncoding, BoundaryAndObstaclesAreNotPropositions) {
  RegionMap map = parse_region_map(
      "Obstacles:\nwall\n\nRegions:\n"
      "a\trect\t0\t0\t1\t1\t0\t0\t0\n"
      "wall\trect\t1\t0\t1\t1\t0\t0\t0\n"
      "boundary\trect\t0\t0\t3\t1\t0\t0\t0\n"
      "b\trect\t2\t0\t1\t1\t0\t0\t0\n",
      "walls.regions");
  Gr1Spec spec;
  RegionEncoding enc(map, spec);
  EXPECT_EQ(enc.region_names(), (std::vector<std::string>{"a", "b"}));
  enc.add_topology(spec);
  // a and b only touch the wall between them: the robot cannot pass.
  auto moves = allowed_moves(spec, enc);
  EXPECT_TRUE(moves[0][0]);
  EXPECT_FALSE(moves[0][1]);
  EXPECT_FALSE(moves[1][0]);
}

TEST(RegionEncoding, RefusesClashesAndEmptyMaps) {
  RegionMap map = row_map(3);
  Gr1Spec spec;
  spec.add_variable("bit1", Owner::Sys);
  EXPECT_THROW(RegionEncoding(map, spec), InputError);
  RegionMap only_boundary = parse_region_map("Regions:\nboundary\trect\t0\t0\t1\t1\t0\t0\t0\n", "b.regions");
  Gr1Spec empty;
  EXPECT_THROW(RegionEncoding(only_boundary, empty), InputError);
}

// On every map of the corpus: the encoding's moves are exactly the map's adjacency between
// proposition regions (plus staying), and the requirements obey slugs' rules for sys parts.
TEST(RegionEncoding, CorpusMapsAllowExactlyNeighbourMoves) {
  auto files = test::corpus_files(".regions");
  if (files.empty()) GTEST_SKIP() << "no LTLMoP corpus at " << corpus_dir();
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    RegionMap map = read_region_map(f);
    Gr1Spec spec;
    spec.add_variable("sensor", Owner::Env);
    RegionEncoding enc(map, spec);
    enc.add_topology(spec);
    EXPECT_NO_THROW(check_parts(spec));
    auto moves = allowed_moves(spec, enc);
    const int k = static_cast<int>(enc.region_names().size());
    auto props = map.proposition_regions();
    for (int c = 0; c < k; ++c)
      for (int d = 0; d < k; ++d)
        EXPECT_EQ(moves[c][d], c == d || map.adjacent(props[c], props[d])) << enc.region_names()[c] << "->" << enc.region_names()[d];
  }
}

// The moves allowed between the first `k` codes by the first `k` SYS_TRANS lines of LTLMoP's own
// slugsin for the firefighting example (its topology).
TEST(RegionEncoding, FirefightingTopologyMatchesLtlmop) {
  auto regions = corpus_dir() / "firefighting" / "floorplan.regions";
  auto slugsin = std::filesystem::path(MNEMO_SHARED_DIR) / "bench" / "slugsin" / "examples" / "firefighting.slugsin";
  if (!std::filesystem::exists(regions) || !std::filesystem::exists(slugsin)) GTEST_SKIP() << "no firefighting files";
  RegionMap map = read_region_map(regions.string());
  Gr1Spec ours;
  RegionEncoding enc(map, ours);
  enc.add_topology(ours);
  const int k = static_cast<int>(enc.region_names().size());
  ASSERT_EQ(k, 6);
  auto our_moves = allowed_moves(ours, enc);

  Gr1Spec theirs = read_slugsin(slugsin.string());
  std::vector<int> bits;
  for (int b = 0; b < 3; ++b) bits.push_back(*theirs.find("bit" + std::to_string(b)));
  std::vector<std::vector<bool>> their_moves(k, std::vector<bool>(k));
  for (int c = 0; c < k; ++c) {
    for (int d = 0; d < k; ++d) {
      std::vector<bool> now(theirs.num_vars()), next(theirs.num_vars());
      for (int b = 0; b < 3; ++b) {
        now[bits[b]] = (c >> (2 - b)) & 1;
        next[bits[b]] = (d >> (2 - b)) & 1;
      }
      bool ok = true;
      for (int line = 0; line < k; ++line) ok = ok && evaluate(theirs[Part::SysTrans][line].formula, now, next);
      their_moves[c][d] = ok;
    }
  }
  // LTLMoP numbers the decomposed pieces differently: the graphs must be isomorphic.
  std::vector<int> perm(k);
  std::iota(perm.begin(), perm.end(), 0);
  bool isomorphic = false;
  do {
    bool same = true;
    for (int c = 0; c < k && same; ++c)
      for (int d = 0; d < k && same; ++d) same = our_moves[c][d] == their_moves[perm[c]][perm[d]];
    isomorphic = same;
  } while (!isomorphic && std::next_permutation(perm.begin(), perm.end()));
  EXPECT_TRUE(isomorphic);
  // And the graph is the one the floor plan shows.
  auto adjacent = [&](const std::string& a, const std::string& b) { return our_moves[enc.find(a)][enc.find(b)]; };
  EXPECT_TRUE(adjacent("porch", "living"));
  EXPECT_TRUE(adjacent("porch", "kitchen"));
  EXPECT_FALSE(adjacent("porch", "deck"));  // they touch at one corner only
  EXPECT_TRUE(adjacent("kitchen", "dining"));
  EXPECT_TRUE(adjacent("deck", "bedroom"));
  EXPECT_FALSE(adjacent("bedroom", "dining"));  // wall2 lies between them
}

}  // namespace
}  // namespace mnemo::ltlmop
