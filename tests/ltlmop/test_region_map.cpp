#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "corpus.hpp"
#include "io/text_file.hpp"
#include "ltlmop/region_map.hpp"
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

}  // namespace
}  // namespace mnemo::ltlmop
