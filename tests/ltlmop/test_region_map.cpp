// LTLMoP's maps (ltlmop/region_map.hpp): both layouts of Regions: (JSON and tab-separated rows)
// read to the same regions, bad input is located and never crashes, adjacency from shared edges
// equals an interval oracle on random partitions and LTLMoP's own Transitions on the corpus, and a
// written map reads back the same.
#include <algorithm>
#include <random>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "corpus.hpp"
#include "io/text_file.hpp"
#include "ltlmop/lines.hpp"
#include "ltlmop/region_map.hpp"
#include "ltlmop/region_polygon.hpp"
#include "ltlmop/shared_edges.hpp"

namespace mnemo::ltlmop {
namespace {

using test::corpus_dir;
using test::corpus_files;

using PairSet = std::set<std::pair<std::string, std::string>>;

PairSet pairs(const RegionMap& m, const std::vector<RegionMap::Adjacency>& adjacency) {
  PairSet out;
  for (const auto& a : adjacency) {
    auto x = m.regions[a.first].name, y = m.regions[a.second].name;
    out.insert(std::minmax(x, y));
  }
  return out;
}

// The map without its Transitions section: adjacency then comes from the geometry.
RegionMap without_transitions(const std::string& path) {
  std::string text = read_text_file(path);
  auto at = text.find("\nTransitions:");
  if (at != std::string::npos) text.resize(at + 1);
  return parse_region_map(text, path);
}

const char* kJson =
    "# a region file\n"                                          // 1
    "Obstacles: # Names of regions to treat as obstacles\n"       // 2
    "pillar\n"                                                    // 3
    "\n"                                                          // 4
    "Regions: # Stored as JSON string\n"                          // 5
    "[\n"                                                         // 6
    "  {\"name\": \"boundary\", \"type\": \"rect\", \"position\": [0, 0], \"size\": [30, 10],\n"  // 7
    "   \"color\": [1, 2, 3]},\n"                                 // 8
    "  {\"name\": \"left\", \"type\": \"poly\", \"position\": [0, 0], \"holeList\": [],\n"       // 9
    "   \"points\": [[0, 0], [10, 0], [10, 10], [0, 10]], \"color\": [255, 0, 0]},\n"          // 10
    "  {\"name\": \"pillar\", \"type\": \"rect\", \"position\": [10.0, 0.0], \"size\": [10.0, 5.0]},\n"  // 11
    "  {\"name\": \"right\", \"type\": \"poly\", \"position\": [20, 0], \"height\": 0,\n"       // 12
    "   \"points\": [[0, 0], [10, 0], [10, 10], [0, 10]], \"holeList\": [[[2, 2], [3, 2], [3, 3]]]},\n"  // 13
    "  {\"name\": \"middle\", \"type\": \"rect\", \"position\": [10, 5], \"size\": [10, 5]}\n"  // 14
    "]\n"                                                         // 15
    "\n"                                                          // 16
    "Thumbnail: # image\n"                                        // 17
    "x.png\n";                                                    // 18

TEST(RegionMap, JsonLayout) {
  RegionMap m = parse_region_map(kJson, "j.regions");
  ASSERT_EQ(m.regions.size(), 5u);
  EXPECT_EQ(m.boundary, 0);
  EXPECT_EQ(m.find("pillar"), 2);
  EXPECT_TRUE(m.regions[2].obstacle);
  EXPECT_EQ(m.proposition_regions(), (std::vector<int>{1, 3, 4}));
  const Region& right = m.regions[3];
  EXPECT_EQ(right.where.line, 12);
  EXPECT_EQ(m.regions[1].where.line, 9);
  EXPECT_EQ(m.regions[1].color, (std::array<int, 3>{255, 0, 0}));
  EXPECT_EQ(m.regions[4].color, (std::array<int, 3>{128, 128, 128}));  // no color given
  // Points are relative to the position; rectangles span position .. position + size.
  ASSERT_EQ(right.outline.size(), 4u);
  EXPECT_DOUBLE_EQ(right.outline[1].x, 30);
  EXPECT_DOUBLE_EQ(right.outline[2].y, 10);
  ASSERT_EQ(right.holes.size(), 1u);
  EXPECT_DOUBLE_EQ(right.holes[0][0].x, 22);
  const Region& pillar = m.regions[2];
  ASSERT_EQ(pillar.outline.size(), 4u);
  EXPECT_DOUBLE_EQ(pillar.outline[0].x, 10);
  EXPECT_DOUBLE_EQ(pillar.outline[2].x, 20);
  EXPECT_DOUBLE_EQ(pillar.outline[2].y, 5);
  // No Transitions: adjacency from shared edges. left|pillar|right on top, middle under pillar.
  PairSet expected = {{"boundary", "left"}, {"boundary", "pillar"}, {"boundary", "right"}, {"boundary", "middle"},
                      {"left", "pillar"},   {"pillar", "right"},    {"left", "middle"},    {"middle", "right"},
                      {"middle", "pillar"}};
  EXPECT_EQ(pairs(m, m.adjacency), expected);
  // Symmetric, and a corner is not a face.
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) EXPECT_EQ(m.adjacent(a, b), m.adjacent(b, a));
  // left and middle share x = 10 from y = 5 to y = 10 only (the rest of that edge faces the pillar).
  for (const auto& adj : m.adjacency) {
    if (m.regions[adj.first].name == "left" && m.regions[adj.second].name == "middle") {
      ASSERT_EQ(adj.faces.size(), 1u);
      EXPECT_DOUBLE_EQ(face_length(adj.faces[0]), 5);
      EXPECT_DOUBLE_EQ(std::min(adj.faces[0].a.y, adj.faces[0].b.y), 5);
    }
  }
}

TEST(RegionMap, RowLayout) {
  RegionMap m = parse_region_map(
      "Regions: # Name, Type, Pos X, Pos Y, Width, Height, Color R, Color G, Color B, Vertices\n"
      "tri\tpoly\t10\t20\t5\t5\t0\t255\t0\t0\t0\t5\t0\t5\t5\n"
      "box\trect\t15\t20\t4\t5\t9\t8\t7\n"
      "\n"
      "Transitions: # faces\n"
      "box\ttri\t15\t20\t15\t25\n",
      "rows.regions");
  ASSERT_EQ(m.regions.size(), 2u);
  EXPECT_EQ(m.boundary, -1);
  EXPECT_EQ(m.regions[0].outline.size(), 3u);
  EXPECT_DOUBLE_EQ(m.regions[0].outline[1].x, 15);
  EXPECT_DOUBLE_EQ(m.regions[0].outline[2].y, 25);
  EXPECT_EQ(m.regions[1].color, (std::array<int, 3>{9, 8, 7}));
  EXPECT_DOUBLE_EQ(m.regions[1].outline[2].x, 19);
  EXPECT_EQ(m.regions[1].where.line, 3);
  ASSERT_EQ(m.adjacency.size(), 1u);
  EXPECT_EQ(m.adjacency[0].first, 0);  // stored with first < second whatever the file's order
  EXPECT_EQ(m.adjacency[0].second, 1);
  EXPECT_TRUE(m.adjacent(1, 0));
  // The computed adjacency agrees (tri's edge x = 15 is box's left side).
  auto computed = shared_edges(m.regions);
  ASSERT_EQ(computed.size(), 1u);
  EXPECT_DOUBLE_EQ(face_length(computed[0].faces[0]), 5);
}

SourceLocation error_of(const std::string& text) {
  try {
    parse_region_map(text, "bad.regions");
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic().where.file, "bad.regions");
    return e.diagnostic().where;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

std::string with_line(const std::string& text, int line, const std::string& replacement) {
  auto lines = split_lines(text);
  std::string out;
  for (const auto& l : lines) out += (l.number == line ? replacement : l.text) + "\n";
  return out;
}

TEST(RegionMap, BadInputIsLocated) {
  // Malformed JSON: nlohmann's byte offset mapped back to the file's line and column.
  auto w = error_of(with_line(kJson, 11, "  {\"name\": \"pillar\", \"type\": \"rect\",, \"size\": [1, 1]},"));
  EXPECT_EQ(w.line, 11);
  EXPECT_EQ(w.column, 37);  // the second comma
  w = error_of(with_line(kJson, 14, "  {\"name\": \"middle\", \"type\": \"circle\", \"position\": [10, 5], \"size\": [10, 5]}"));
  EXPECT_EQ(w.line, 14);
  EXPECT_EQ(w.column, 22);  // at "type"
  w = error_of(with_line(kJson, 13, "   \"points\": [[0, 0], [10, 0], [10, \"x\"], [0, 10]], \"holeList\": []},"));
  EXPECT_EQ(w.line, 13);  // at "points", a line below the region's name
  EXPECT_EQ(w.column, 4);
  w = error_of(with_line(kJson, 14, "  {\"name\": \"left\", \"type\": \"rect\", \"position\": [10, 5], \"size\": [10, 5]}"));
  EXPECT_EQ(w.line, 14);  // duplicate name
  w = error_of(with_line(kJson, 10, "   \"points\": [[0, 0], [10, 0]]},"));
  EXPECT_EQ(w.line, 9);  // a polygon of two points, located at its name
  w = error_of(with_line(kJson, 3, "pilar"));
  EXPECT_EQ(w.line, 3);  // unknown obstacle
  const std::string json(kJson);
  w = error_of(json + "\nTransitions:\nleft\tmiddle\t10\t5\t10\t10\nleft\tmidle\t1\t2\t3\t4\n");
  EXPECT_EQ(w.line, 22);
  EXPECT_EQ(w.column, 6);
  w = error_of(json + "\nTransitions:\nleft\tmiddle\t10\t5\t10\n");
  EXPECT_EQ(w.line, 21);
  // The row layout.
  w = error_of("Regions:\na\toval\t0\t0\t1\t1\t0\t0\t0\n");
  EXPECT_EQ(w.line, 2);
  EXPECT_EQ(w.column, 3);
  w = error_of("Regions:\na\trect\t0\tzero\t1\t1\t0\t0\t0\n");
  EXPECT_EQ(w.column, 10);
  w = error_of("Regions:\na\tpoly\t0\t0\t1\t1\t0\t0\t0\t0\t0\t1\t1\n");
  EXPECT_EQ(w.line, 2);
  w = error_of("Regions:\na\trect\t0\t0\n");
  EXPECT_EQ(w.line, 2);
  w = error_of("Regions:\na\trect\t0\t0\t1\t1\t0\t0\t0\na\trect\t0\t0\t1\t1\t0\t0\t0\n");
  EXPECT_EQ(w.line, 3);
  w = error_of("Background:\nNone\n");
  EXPECT_EQ(w.line, 0);  // no regions at all
  w = error_of("Regions:\n{\"name\": 1}\n");
  EXPECT_EQ(w.line, 2);
}

TEST(RegionMap, BadInputNeverCrashes) {
  // Every prefix of a valid file either reads or throws InputError.
  std::string text(kJson);
  text += "\nTransitions:\nleft\tmiddle\t10\t5\t10\t10\n";
  for (std::size_t n = 0; n <= text.size(); ++n) {
    try {
      parse_region_map(text.substr(0, n), "cut.regions");
    } catch (const InputError&) {
    }
  }
}

// Random differential test: a rectangle split recursively into rectangles (a guillotine
// partition), whose adjacency an interval oracle knows exactly.
struct Box {
  int x0, y0, x1, y1;
};

bool oracle_adjacent(const Box& a, const Box& b) {
  auto overlap = [](int lo0, int hi0, int lo1, int hi1) { return std::min(hi0, hi1) - std::max(lo0, lo1); };
  if ((a.x1 == b.x0 || b.x1 == a.x0) && overlap(a.y0, a.y1, b.y0, b.y1) > 0) return true;
  if ((a.y1 == b.y0 || b.y1 == a.y0) && overlap(a.x0, a.x1, b.x0, b.x1) > 0) return true;
  return false;
}

TEST(RegionMap, SharedEdgesMatchAnIntervalOracleOnRandomPartitions) {
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Box> boxes{{0, 0, 64, 64}};
    int splits = 1 + static_cast<int>(rng() % 12);
    for (int s = 0; s < splits; ++s) {
      std::size_t i = rng() % boxes.size();
      Box b = boxes[i];
      bool vertical = rng() % 2;
      int lo = vertical ? b.x0 : b.y0, hi = vertical ? b.x1 : b.y1;
      if (hi - lo < 2) continue;
      int cut = lo + 1 + static_cast<int>(rng() % (hi - lo - 1));
      Box first = b, second = b;
      if (vertical) {
        first.x1 = second.x0 = cut;
      } else {
        first.y1 = second.y0 = cut;
      }
      boxes[i] = first;
      boxes.push_back(second);
    }
    // Half the time as polygons with their corners in a random rotation, and a scale that makes
    // coordinates fractional: the geometry must not depend on how a rectangle is written.
    double scale = trial % 2 ? 0.37 : 1.0;
    std::string text = "Regions:\n";
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const Box& b = boxes[i];
      double w = (b.x1 - b.x0) * scale, h = (b.y1 - b.y0) * scale;
      std::ostringstream row;
      row.precision(17);
      row << 'r' << i;
      const char* type = rng() % 2 ? "rect" : "poly";
      row << '\t' << type << '\t' << b.x0 * scale << '\t' << b.y0 * scale << '\t' << w << '\t' << h << "\t0\t0\t0";
      if (type[0] == 'p') {
        std::vector<std::pair<double, double>> corners{{0, 0}, {w, 0}, {w, h}, {0, h}};
        std::rotate(corners.begin(), corners.begin() + rng() % 4, corners.end());
        if (rng() % 2) std::reverse(corners.begin(), corners.end());
        for (auto [x, y] : corners) row << '\t' << x << '\t' << y;
      }
      text += row.str();
      text += '\n';
    }
    RegionMap m = parse_region_map(text, "random.regions");
    ASSERT_EQ(m.regions.size(), boxes.size());
    for (std::size_t a = 0; a < boxes.size(); ++a) {
      for (std::size_t b = 0; b < boxes.size(); ++b) {
        if (a == b) continue;
        ASSERT_EQ(m.adjacent(static_cast<int>(a), static_cast<int>(b)), oracle_adjacent(boxes[a], boxes[b]))
            << "trial " << trial << ": r" << a << " r" << b << "\n" << text;
      }
    }
  }
}

TEST(RegionMap, EveryCorpusFileReads) {
  auto files = corpus_files(".regions");
  if (files.empty()) GTEST_SKIP() << "no LTLMoP corpus at " << corpus_dir();
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    RegionMap m = read_region_map(f);
    EXPECT_GE(m.regions.size(), 2u);
    EXPECT_GE(m.boundary, 0);
    EXPECT_FALSE(m.proposition_regions().empty());
    for (const auto& r : m.regions) EXPECT_GE(r.outline.size(), 3u) << r.name;
    for (const auto& a : m.adjacency) EXPECT_LT(a.first, a.second);
  }
}

// A real differential test: LTLMoP's region editor wrote the Transitions section from the same
// geometry, so the faces computed from shared edges must give the same adjacent pairs, and every
// face of one must lie on a face of the other.
TEST(RegionMap, ComputedAdjacencyEqualsLtlmopTransitions) {
  auto files = corpus_files(".regions");
  if (files.empty()) GTEST_SKIP() << "no LTLMoP corpus at " << corpus_dir();
  int compared = 0;
  for (const auto& f : files) {
    if (read_text_file(f).find("\nTransitions:") == std::string::npos) continue;
    SCOPED_TRACE(f);
    ++compared;
    RegionMap given = read_region_map(f);
    RegionMap computed = without_transitions(f);
    ASSERT_EQ(given.regions.size(), computed.regions.size());
    EXPECT_EQ(pairs(given, given.adjacency), pairs(computed, computed.adjacency));
    for (const auto& g : given.adjacency) {
      auto c = std::find_if(computed.adjacency.begin(), computed.adjacency.end(),
                            [&](const auto& a) { return a.first == g.first && a.second == g.second; });
      if (c == computed.adjacency.end()) continue;  // reported above
      auto covered = [](const Face& face, const std::vector<Face>& by) {
        Point mid{(face.a.x + face.b.x) / 2, (face.a.y + face.b.y) / 2};
        return std::any_of(by.begin(), by.end(), [&](const Face& b) { return on_face(mid, b, 1e-6); });
      };
      for (const auto& face : g.faces) EXPECT_TRUE(covered(face, c->faces)) << given.regions[g.first].name << "-" << given.regions[g.second].name;
      for (const auto& face : c->faces) EXPECT_TRUE(covered(face, g.faces)) << given.regions[g.first].name << "-" << given.regions[g.second].name;
    }
  }
  EXPECT_GT(compared, 0);
}

// Writing a map and reading it back gives the same regions, obstacles and adjacency.
TEST(RegionMap, WrittenMapsReadBack) {
  auto files = corpus_files(".regions");
  files.push_back(std::string(MNEMO_SOURCE_DIR) + "/examples/restaurant/restaurant.regions");
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    RegionMap m = read_region_map(f);
    RegionMap back = parse_region_map(write_region_map(m), "back.regions");
    ASSERT_EQ(back.regions.size(), m.regions.size());
    EXPECT_EQ(back.boundary, m.boundary);
    for (std::size_t i = 0; i < m.regions.size(); ++i) {
      const Region &a = m.regions[i], &b = back.regions[i];
      EXPECT_EQ(a.name, b.name);
      EXPECT_EQ(a.color, b.color);
      EXPECT_EQ(a.obstacle, b.obstacle);
      ASSERT_EQ(a.outline.size(), b.outline.size());
      for (std::size_t k = 0; k < a.outline.size(); ++k) {
        EXPECT_NEAR(a.outline[k].x, b.outline[k].x, 1e-9);
        EXPECT_NEAR(a.outline[k].y, b.outline[k].y, 1e-9);
      }
      EXPECT_EQ(a.holes.size(), b.holes.size());
    }
    EXPECT_EQ(pairs(m, m.adjacency), pairs(back, back.adjacency));
    ASSERT_EQ(back.adjacency.size(), m.adjacency.size());
    for (std::size_t i = 0; i < m.adjacency.size(); ++i) EXPECT_EQ(back.adjacency[i].faces.size(), m.adjacency[i].faces.size());
  }
}

// Whichever way the file winds an outline and its holes, the polygon Boost computes with is the
// region as drawn: a 10 x 10 square less a 2 x 2 hole (a wrongly wound ring would count negative).
TEST(RegionPolygon, IsTheRegionAsDrawnWhateverTheWinding) {
  Region clockwise, counter;
  clockwise.outline = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  clockwise.holes = {{{4, 4}, {6, 4}, {6, 6}, {4, 6}}};
  counter.outline = {{0, 0}, {0, 10}, {10, 10}, {10, 0}};
  counter.holes = {{{4, 4}, {4, 6}, {6, 6}, {6, 4}}};
  for (const Region* r : {&clockwise, &counter}) {
    BPolygon p = region_polygon(*r);
    EXPECT_DOUBLE_EQ(boost::geometry::area(p), 96.0);
    EXPECT_TRUE(boost::geometry::within(BPoint(1, 1), p));
    EXPECT_FALSE(boost::geometry::within(BPoint(5, 5), p));  // in the hole
  }
}

}  // namespace
}  // namespace mnemo::ltlmop
