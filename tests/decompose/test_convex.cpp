// `convexify: True` (decompose/convex_pieces.hpp): every piece convex by a cross-product test of its
// own (not the library's is_convex), the pieces still the arrangement of the names by the points
// oracle (oracle.hpp: every point in exactly one piece, in the right names; areas add up; adjacency
// exactly the shared edges), on hand-made shapes, the corpus maps and 200 random maps.
#include <gtest/gtest.h>

#include "decompose/convex_pieces.hpp"
#include "decompose/decomposition.hpp"
#include "ltlmop/corpus.hpp"
#include "oracle.hpp"
#include "random_map.hpp"

namespace mnemo::decompose {
namespace {

// Every turn of the outline the same way (collinear points allowed), no hole.
bool turns_one_way(const std::vector<ltlmop::Point>& ring, const std::vector<std::vector<ltlmop::Point>>& holes) {
  if (!holes.empty() || ring.size() < 3) return false;
  double scale = 1;
  for (const auto& p : ring) scale = std::max({scale, std::abs(p.x), std::abs(p.y)});
  bool left = false, right = false;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const auto& a = ring[i];
    const auto& b = ring[(i + 1) % ring.size()];
    const auto& c = ring[(i + 2) % ring.size()];
    const double cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    if (cross > 1e-9 * scale * scale) left = true;
    if (cross < -1e-9 * scale * scale) right = true;
  }
  return left != right;
}

void expect_all_convex(const Decomposition& d) {
  for (int k = 0; k < d.piece_count(); ++k) {
    const auto& r = d.pieces.regions[static_cast<std::size_t>(d.piece_region[static_cast<std::size_t>(k)])];
    EXPECT_TRUE(turns_one_way(r.outline, r.holes)) << r.name;
  }
}

BPolygon polygon(std::vector<std::pair<double, double>> outer, std::vector<std::pair<double, double>> hole = {}) {
  BPolygon p;
  for (auto [x, y] : outer) p.outer().push_back({x, y});
  if (!hole.empty()) {
    p.inners().emplace_back();
    for (auto [x, y] : hole) p.inners().back().push_back({x, y});
  }
  bg::correct(p);
  return p;
}

void expect_cover(const BPolygon& p, const std::vector<BPolygon>& pieces) {
  double sum = 0;
  for (const auto& q : pieces) {
    sum += bg::area(q);
    ltlmop::Region r;
    set_outline(r, q);
    EXPECT_TRUE(turns_one_way(r.outline, r.holes));
    BMulti outside;
    bg::difference(q, p, outside);
    EXPECT_LE(bg::area(outside), 1e-9 * bg::area(p));
  }
  EXPECT_NEAR(sum, bg::area(p), 1e-9 * bg::area(p));
}

TEST(Convexify, HandShapes) {
  const BPolygon square = polygon({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  ASSERT_EQ(convex_pieces(square).size(), 1u);
  const BPolygon ell = polygon({{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}});
  auto cut = convex_pieces(ell);
  EXPECT_EQ(cut.size(), 2u);
  expect_cover(ell, cut);
  const BPolygon ring = polygon({{0, 0}, {30, 0}, {30, 30}, {0, 30}}, {{10, 10}, {20, 10}, {20, 20}, {10, 20}});
  cut = convex_pieces(ring);
  EXPECT_EQ(cut.size(), 4u) << "left, right, and above and below the hole";
  expect_cover(ring, cut);
  const BPolygon star = polygon({{0, 10}, {8, 8}, {10, 0}, {12, 8}, {20, 10}, {12, 12}, {10, 20}, {8, 12}});
  cut = convex_pieces(star);
  EXPECT_GE(cut.size(), 2u);
  EXPECT_LE(cut.size(), 6u);
  expect_cover(star, cut);
  EXPECT_FALSE(is_convex(ell));
  EXPECT_FALSE(is_convex(ring));
  EXPECT_TRUE(is_convex(square));
}

Options convex() {
  Options o;
  o.convexify = true;
  return o;
}

TEST(Convexify, CorpusMapsAreCutIntoConvexPieces) {
  auto maps = ltlmop::test::corpus_files(".regions");
  if (maps.empty()) GTEST_SKIP() << "no LTLMoP corpus at " << ltlmop::test::corpus_dir();
  int split = 0;
  for (const auto& path : maps) {
    SCOPED_TRACE(path);
    const ltlmop::RegionMap map = ltlmop::read_region_map(path);
    const Decomposition plain = decompose(map, {});
    const Decomposition d = decompose(map, {}, convex());
    expect_all_convex(d);
    test::check_decomposition(map, {}, d, {5.0, 40});
    ASSERT_EQ(d.names.size(), plain.names.size());
    split += d.piece_count() > plain.piece_count();
  }
  EXPECT_GT(split, 0) << "some corpus map has a non-convex piece (its free space, at least)";
}

TEST(Convexify, RandomMapsAreCutIntoConvexPieces) {
  int checked = 0;
  for (unsigned seed = 1; seed <= 200; ++seed) {
    SCOPED_TRACE(std::string("seed ").append(std::to_string(seed)));
    test::RandomMap m = test::random_map(seed);
    Decomposition d;
    try {
      d = decompose(m.map, {}, convex());
    } catch (const InputError& e) {
      EXPECT_NE(e.diagnostic().message.find("has no area"), std::string::npos) << e.diagnostic().message;
      continue;
    }
    ++checked;
    expect_all_convex(d);
    // The full oracle on a quarter of them (it costs most of the time), the pieces' own on all.
    if (seed % 4 == 0) test::check_decomposition(m.map, {}, d, {5.0, 24});
  }
  EXPECT_GE(checked, 150);
}

// With `decompose: False` the regions as drawn are the pieces, and a non-convex one is cut too.
TEST(Convexify, RegionsAsDrawnAreCut) {
  ltlmop::RegionMap map;
  map.path = "ell.regions";
  ltlmop::Region ell, box;
  ell.name = "hall";
  ell.outline = {{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}};
  box.name = "room";
  box.outline = {{10, 10}, {20, 10}, {20, 20}, {10, 20}};
  map.regions = {ell, box};
  Options o = convex();
  o.decompose = false;
  const Decomposition d = decompose(map, {}, o);
  ASSERT_EQ(d.piece_count(), 3);
  expect_all_convex(d);
  ASSERT_EQ(d.names.size(), 2u);
  EXPECT_EQ(d.names[0].pieces, (std::vector<int>{0, 1}));
  EXPECT_EQ(d.names[1].pieces, (std::vector<int>{2}));
  EXPECT_EQ(d.pieces.regions[static_cast<std::size_t>(d.piece_region[0])].name, "hall 1");
  EXPECT_EQ(d.pieces.regions[static_cast<std::size_t>(d.piece_region[2])].name, "room");
  // hall's two parts touch each other and the room.
  EXPECT_EQ(d.pieces.adjacency.size(), 3u);
}

}  // namespace
}  // namespace mnemo::decompose
