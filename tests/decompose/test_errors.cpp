// Small hand-made maps: labels, codes and the RegionMapping, and every error located.
#include <gtest/gtest.h>

#include <boost/geometry/algorithms/area.hpp>

#include "decompose/decomposition.hpp"
#include "decompose/geometry.hpp"
#include "oracle.hpp"

namespace mnemo::decompose {
namespace {

// Rows of LTLMoP's older layout: name, rect, x, y, width, height, R, G, B.
std::string rect(const std::string& name, int x, int y, int w, int h) {
  return name + "\trect\t" + std::to_string(x) + "\t" + std::to_string(y) + "\t" + std::to_string(w) + "\t" +
         std::to_string(h) + "\t10\t20\t30\n";
}

ltlmop::RegionMap map_of(const std::string& rows, const std::string& obstacles = "") {
  return ltlmop::parse_region_map("Obstacles: # names\n" + obstacles + "\nRegions: # rows\n" + rows, "m.regions");
}

Locative at_line(Locative l, int line) {
  l.where = {"task.spec", line, 5, 7, std::string("visit ").append(l.text())};
  return l;
}

InputError error_of(const ltlmop::RegionMap& map, const std::vector<Locative>& locatives, const Options& o = {}) {
  try {
    decompose(map, locatives, o);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return InputError(SourceLocation{}, "");
}

const std::string kTwoRooms = rect("boundary", 0, 0, 1000, 800) + rect("a", 100, 100, 200, 200) +
                              rect("b", 300, 100, 200, 200) + rect("c", 600, 400, 100, 100);

TEST(Locative, NamesAndTexts) {
  Locative near{Locative::Kind::Near, "kitchen", "", kNearDistance, {}};
  Locative within{Locative::Kind::Within, "r3", "", 40, {}};
  Locative between{Locative::Kind::Between, "r1", "r2", 0, {}};
  EXPECT_EQ(near.name(), "near$kitchen$50$");
  EXPECT_EQ(within.name(), "near$r3$40$");
  EXPECT_EQ(between.name(), "between$r1$and$r2$");
  EXPECT_EQ(near.text(), "near kitchen");
  EXPECT_EQ(within.text(), "within 40 of r3");
  EXPECT_EQ(between.text(), "between r1 and r2");
  Locative within_half = within;
  within_half.distance = 12.5;
  EXPECT_EQ(within_half.text(), "within 12.5 of r3");
  EXPECT_TRUE(within == within);
  EXPECT_FALSE(within == within_half);
  EXPECT_FALSE(near == between);
  Locative elsewhere = between;
  elsewhere.where.line = 9;  // the place of the phrase is not part of its meaning
  EXPECT_TRUE(elsewhere == between);
}

TEST(Decompose, OverlapsBecomeLabelledPiecesInCodeOrder) {
  auto map = map_of(rect("boundary", 0, 0, 1000, 800) + rect("a", 100, 100, 300, 200) + rect("b", 300, 200, 300, 200));
  Decomposition d = decompose(map, {});
  test::check_decomposition(map, {}, d);
  ASSERT_EQ(d.piece_count(), 4);
  std::vector<std::string> labels;
  for (int k = 0; k < d.piece_count(); ++k) labels.push_back(d.pieces.regions[static_cast<std::size_t>(d.piece_region[k])].name);
  EXPECT_EQ(labels, (std::vector<std::string>{"a", "a & b", "b", "others"}));
  EXPECT_EQ(region_mapping_text(d), "a = p1, p2\nb = p2, p3\nothers = p4\n");
  EXPECT_EQ(d.pieces.regions[0].name, "boundary");
  EXPECT_EQ(d.pieces.boundary, 0);
  const auto& others = d.pieces.regions[static_cast<std::size_t>(d.piece_region[3])];
  EXPECT_EQ(others.holes.size(), 1u);  // the free space around the two rooms
  EXPECT_TRUE(d.pieces.adjacent(d.piece_region[0], d.piece_region[1]));
  EXPECT_TRUE(d.pieces.adjacent(d.piece_region[1], d.piece_region[2]));
  EXPECT_FALSE(d.pieces.adjacent(d.piece_region[0], d.piece_region[2]));  // they meet at a corner only
  EXPECT_EQ(d.pieces.regions[static_cast<std::size_t>(d.piece_region[1])].color, (std::array<int, 3>{10, 20, 30}));
}

TEST(Decompose, ARegionCutInTwoIsNumbered) {
  auto map = map_of(rect("boundary", 0, 0, 1000, 800) + rect("hall", 100, 100, 600, 100) + rect("wall", 350, 50, 100, 200),
                    "wall\n");
  Decomposition d = decompose(map, {});
  test::check_decomposition(map, {}, d);
  ASSERT_EQ(d.names[0].pieces, (std::vector<int>{0, 1}));
  EXPECT_EQ(d.pieces.regions[static_cast<std::size_t>(d.piece_region[0])].name, "hall 1");
  EXPECT_EQ(d.pieces.regions[static_cast<std::size_t>(d.piece_region[1])].name, "hall 2");
  for (const auto& p : d.pieces.regions[static_cast<std::size_t>(d.piece_region[0])].outline) EXPECT_LE(p.x, 350);
  EXPECT_EQ(d.pieces.regions.back().name, "wall");
  EXPECT_TRUE(d.pieces.regions.back().obstacle);
}

TEST(Decompose, FreeSpaceSliversAreDropped) {
  // Two rooms filling the boundary but for a strip of 0.2 % of its area.
  auto map = map_of(rect("boundary", 0, 0, 1000, 500) + rect("a", 0, 0, 499, 500) + rect("b", 500, 0, 500, 500));
  Decomposition d = decompose(map, {});
  test::check_decomposition(map, {}, d);
  EXPECT_EQ(d.piece_count(), 2);
  EXPECT_EQ(d.find("others"), -1);
  EXPECT_NEAR(d.dropped_area, 500, 1e-6);
  EXPECT_EQ(region_mapping_text(d), "a = p1\nb = p2\nothers = \n");
  Options keep;
  keep.min_free_fraction = 0;
  EXPECT_EQ(decompose(map, {}, keep).piece_count(), 3);
}

TEST(Decompose, WithoutABoundaryTheRegionsAreTheWorld) {
  auto map = map_of(rect("a", 0, 0, 100, 100) + rect("b", 50, 0, 100, 100));
  std::vector<Locative> near{{Locative::Kind::Near, "a", "", kNearDistance, {}}};
  Decomposition d = decompose(map, near);
  test::check_decomposition(map, near, d);
  EXPECT_EQ(d.find("others"), -1);
  EXPECT_EQ(d.pieces.boundary, -1);
}

TEST(DecomposeErrors, UnknownRegionInALocative) {
  auto map = map_of(kTwoRooms);
  InputError e = error_of(map, {at_line({Locative::Kind::Near, "bb", "", kNearDistance, {}}, 3)});
  EXPECT_EQ(e.diagnostic().where.file, "task.spec");
  EXPECT_EQ(e.diagnostic().where.line, 3);
  EXPECT_EQ(e.diagnostic().message, "unknown region 'bb' in 'near bb'");
  ASSERT_FALSE(e.diagnostic().notes.empty());
  EXPECT_NE(e.diagnostic().notes[0].find("did you mean 'b'"), std::string::npos);
}

TEST(DecomposeErrors, TheBoundaryCannotBeNamed) {
  auto map = map_of(kTwoRooms + rect("pillar", 800, 100, 50, 50), "pillar\n");
  InputError e = error_of(map, {at_line({Locative::Kind::Near, "boundary", "", kNearDistance, {}}, 4)});
  EXPECT_EQ(e.diagnostic().where.line, 4);
  EXPECT_EQ(e.diagnostic().message, "the boundary cannot be named in 'near boundary'");
  InputError f = error_of(map, {at_line({Locative::Kind::Near, "pilar", "", kNearDistance, {}}, 5)});
  EXPECT_EQ(f.diagnostic().where.line, 5);
  ASSERT_FALSE(f.diagnostic().notes.empty());
  EXPECT_NE(f.diagnostic().notes[0].find("did you mean 'pillar'"), std::string::npos);  // obstacles are names
}

// Issue #31: a landmark the robot cannot enter is a fine reference (LTLMoP's hideandseek goes
// "between Tree and Wall", two obstacles). The area is free space only: the obstacles are cut out,
// and the points oracle confirms each piece.
TEST(Decompose, ObstaclesAreReferencesOfLocatives) {
  // Two pillars with a gap between them, a room a beside one of them.
  auto map = map_of(kTwoRooms + rect("tree", 700, 100, 50, 50) + rect("wall", 850, 100, 100, 30), "tree\nwall\n");
  std::vector<Locative> locatives = {at_line({Locative::Kind::Between, "tree", "wall", 0, {}}, 3),
                                     at_line({Locative::Kind::Near, "tree", "", kNearDistance, {}}, 4),
                                     at_line({Locative::Kind::Between, "b", "tree", 0, {}}, 5)};
  Decomposition d = decompose(map, locatives);
  test::check_decomposition(map, locatives, d);
  const int between = d.find("between$tree$and$wall$"), near = d.find("near$tree$50$");
  ASSERT_GE(between, 0);
  ASSERT_GE(near, 0);
  // The hull of the pillars (700..750 x 100..150 and 850..950 x 100..130) less the pillars: below
  // the hull's top edge from (750, 150) to (950, 130), a trapezoid over 750..850 (heights 50 and 40)
  // and a triangle over the wall (100 by 10), all of it free space.
  double area = 0;
  for (int k : d.names[static_cast<std::size_t>(between)].pieces) {
    const auto& piece = d.pieces.regions[static_cast<std::size_t>(d.piece_region[static_cast<std::size_t>(k)])];
    EXPECT_FALSE(piece.obstacle);
    for (const auto& p : piece.outline) EXPECT_GE(p.x, 750 - 1e-6);
    area += bg::area(region_area(piece));
  }
  EXPECT_NEAR(area, 100 * 45 + 100 * 10 / 2.0, 1e-6);
  // `near tree` is the ring around it: the tree itself is no piece of it.
  for (int k : d.names[static_cast<std::size_t>(near)].pieces)
    EXPECT_NE(d.pieces.regions[static_cast<std::size_t>(d.piece_region[static_cast<std::size_t>(k)])].name, "tree");
}

TEST(DecomposeErrors, EmptyBetween) {
  auto map = map_of(kTwoRooms);  // a and b share a whole side: their hull is their union
  InputError e = error_of(map, {at_line({Locative::Kind::Between, "a", "b", 0, {}}, 7)});
  EXPECT_EQ(e.diagnostic().where.line, 7);
  EXPECT_EQ(e.diagnostic().message,
            "the region between a and b is empty: a and b touch or overlap so that their convex hull adds nothing");
  EXPECT_NO_THROW(decompose(map, {at_line({Locative::Kind::Between, "a", "c", 0, {}}, 7)}));
}

TEST(DecomposeErrors, ARegionUnderAnObstacleHasNoPiece) {
  auto map = map_of(kTwoRooms + rect("pillar", 590, 390, 200, 200), "pillar\n");
  InputError e = error_of(map, {});
  EXPECT_EQ(e.diagnostic().where.file, "m.regions");
  EXPECT_EQ(e.diagnostic().where.line, map.regions[static_cast<std::size_t>(map.find("c"))].where.line);
  EXPECT_EQ(e.diagnostic().message, "region 'c' has no area inside the boundary outside the obstacles");
  auto outside = map_of(kTwoRooms + rect("far", 2000, 2000, 10, 10));
  EXPECT_EQ(error_of(outside, {}).diagnostic().message, "region 'far' has no area inside the boundary outside the obstacles");
}

TEST(DecomposeErrors, DecomposeFalseForbidsLocativesAndOverlaps) {
  Options as_drawn;
  as_drawn.decompose = false;
  auto map = map_of(kTwoRooms);
  InputError e = error_of(map, {at_line({Locative::Kind::Near, "a", "", kNearDistance, {}}, 2)}, as_drawn);
  EXPECT_EQ(e.diagnostic().where.line, 2);
  ASSERT_FALSE(e.diagnostic().notes.empty());
  EXPECT_NE(e.diagnostic().notes[0].find("decompose: False"), std::string::npos);

  auto overlapping = map_of(kTwoRooms + rect("d", 250, 250, 100, 100));
  InputError f = error_of(overlapping, {}, as_drawn);
  EXPECT_EQ(f.diagnostic().where.line, overlapping.regions[static_cast<std::size_t>(overlapping.find("d"))].where.line);
  EXPECT_NE(f.diagnostic().message.find("region 'd' overlaps region 'a'"), std::string::npos);
  ASSERT_FALSE(f.diagnostic().notes.empty());
  EXPECT_NE(f.diagnostic().notes[0].find("decompose: False"), std::string::npos);

  // Without overlaps, the regions are the pieces as drawn, with no free space.
  Decomposition d = decompose(map, {}, as_drawn);
  EXPECT_EQ(d.piece_count(), 3);
  EXPECT_EQ(d.find("others"), -1);
  EXPECT_EQ(d.pieces.regions[static_cast<std::size_t>(d.piece_region[1])].name, "b");
  EXPECT_TRUE(d.pieces.adjacent(d.piece_region[0], d.piece_region[1]));
}

}  // namespace
}  // namespace mnemo::decompose
