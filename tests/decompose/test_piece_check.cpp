// The check by points of the pieces (decompose/piece_check.hpp): silent on a right cut, and each
// kind of wrong cut Boost's overlay has been seen to return is named.
#include <gtest/gtest.h>

#include "decompose/piece_check.hpp"

namespace mnemo::decompose {
namespace {

BPolygon box(double x0, double y0, double x1, double y1) {
  BPolygon p;
  bg::read_wkt("POLYGON((" + std::to_string(x0) + " " + std::to_string(y0) + "," + std::to_string(x0) + " " +
                   std::to_string(y1) + "," + std::to_string(x1) + " " + std::to_string(y1) + "," + std::to_string(x1) +
                   " " + std::to_string(y0) + "," + std::to_string(x0) + " " + std::to_string(y0) + "))",
               p);
  bg::correct(p);
  return p;
}

// A 10 x 10 universe, one name A over its left half.
struct Square {
  BMulti universe{box(0, 0, 10, 10)};
  std::vector<BMulti> areas{BMulti{box(0, 0, 5, 10)}};
  std::vector<int> in_a{0}, in_none{};
  std::optional<PieceFault> check(const BPolygon& left, const std::vector<int>& left_names, const BPolygon& right,
                                  const std::vector<BPolygon>& slivers = {}) const {
    return misplaced_point(universe, areas, {{&left, &left_names}, {&right, &in_none}}, slivers, 1e-3);
  }
};

TEST(PieceCheck, IsSilentOnARightCut) {
  Square s;
  EXPECT_FALSE(s.check(box(0, 0, 5, 10), s.in_a, box(5, 0, 10, 10)));
}

TEST(PieceCheck, NamesOverlappingPieces) {
  Square s;
  auto fault = s.check(box(0, 0, 6, 10), s.in_a, box(5, 0, 10, 10));
  ASSERT_TRUE(fault);
  EXPECT_EQ(fault->what, "lies in two pieces");
  EXPECT_GT(fault->where.x(), 5);
  EXPECT_LT(fault->where.x(), 6);
}

TEST(PieceCheck, NamesAHoleUnlessASliverFillsIt) {
  Square s;
  auto fault = s.check(box(0, 0, 5, 10), s.in_a, box(6, 0, 10, 10));
  ASSERT_TRUE(fault);
  EXPECT_EQ(fault->what, "lies in no piece");
  EXPECT_FALSE(s.check(box(0, 0, 5, 10), s.in_a, box(6, 0, 10, 10), {box(5, 0, 6, 10)}));
}

TEST(PieceCheck, NamesAPieceLabelledWithOtherNames) {
  Square s;
  auto fault = s.check(box(0, 0, 5, 10), s.in_none, box(5, 0, 10, 10));
  ASSERT_TRUE(fault);
  EXPECT_EQ(fault->what, "lies in a piece labelled with other names");
}

TEST(PieceCheck, NamesAPieceWhoseOutlineCrossesItself) {
  Square s;
  BPolygon bowtie;
  bg::read_wkt("POLYGON((0 0,5 10,5 0,0 10,0 0))", bowtie);
  auto fault = s.check(bowtie, s.in_a, box(5, 0, 10, 10));
  ASSERT_TRUE(fault);
  EXPECT_EQ(fault->what, "is a vertex of a piece whose outline crosses itself");
}

}  // namespace
}  // namespace mnemo::decompose
