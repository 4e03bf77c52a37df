// Decomposition of every map of the LTLMoP corpus, with and without locatives of its own names.
#include <gtest/gtest.h>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>

#include <filesystem>

#include "decompose/decomposition.hpp"
#include "ltlmop/corpus.hpp"
#include "oracle.hpp"

namespace mnemo::decompose {
namespace {

namespace bg = boost::geometry;
using P = bg::model::d2::point_xy<double>;
using Poly = bg::model::polygon<P>;

std::vector<std::string> corpus_maps() {
  auto maps = ltlmop::test::corpus_files(".regions");
  std::erase_if(maps, [](const std::string& m) { return m.find("_decomposed") != std::string::npos; });
  return maps;
}

Poly plain(const ltlmop::Region& r) {
  Poly p;
  for (const auto& q : r.outline) p.outer().push_back({q.x, q.y});
  bg::correct(p);
  return p;
}

// Whether two proposition regions of the map overlap in more than dust.
bool has_overlaps(const ltlmop::RegionMap& map) {
  auto props = map.proposition_regions();
  for (std::size_t i = 0; i < props.size(); ++i)
    for (std::size_t j = i + 1; j < props.size(); ++j) {
      bg::model::multi_polygon<Poly> common;
      Poly a = plain(map.regions[static_cast<std::size_t>(props[i])]);
      Poly b = plain(map.regions[static_cast<std::size_t>(props[j])]);
      bg::intersection(a, b, common);
      if (bg::area(common) > 1e-6 * std::min(bg::area(a), bg::area(b))) return true;
    }
  return false;
}

TEST(DecomposeCorpus, EveryMapAsDrawn) {
  auto maps = corpus_maps();
  if (maps.empty()) GTEST_SKIP() << "no LTLMoP corpus in " << MNEMO_SHARED_DIR;
  for (const auto& path : maps) {
    SCOPED_TRACE(path);
    auto map = ltlmop::read_region_map(path);
    Decomposition d = decompose(map, {});
    test::check_decomposition(map, {}, d);
    if (has_overlaps(map)) continue;
    // (d) The identity case: one piece per region, named and ordered as the map, same adjacency.
    auto props = map.proposition_regions();
    ASSERT_GE(d.piece_count(), static_cast<int>(props.size()));
    for (std::size_t k = 0; k < props.size(); ++k) {
      const auto& piece = d.pieces.regions[static_cast<std::size_t>(d.piece_region[k])];
      EXPECT_EQ(piece.name, map.regions[static_cast<std::size_t>(props[k])].name);
      EXPECT_EQ(d.names[k].pieces, std::vector<int>{static_cast<int>(k)});
    }
    for (int k = static_cast<int>(props.size()); k < d.piece_count(); ++k)
      EXPECT_EQ(d.covered_by[static_cast<std::size_t>(k)], std::vector<int>{d.find("others")});
    for (std::size_t i = 0; i < props.size(); ++i)
      for (std::size_t j = i + 1; j < props.size(); ++j)
        EXPECT_EQ(map.adjacent(props[i], props[j]), d.pieces.adjacent(d.piece_region[i], d.piece_region[j]))
            << map.regions[static_cast<std::size_t>(props[i])].name << " / "
            << map.regions[static_cast<std::size_t>(props[j])].name;
    // LTLMoP's mapping: one piece per region.
    std::string mapping = region_mapping_text(d);
    for (std::size_t k = 0; k < props.size(); ++k)
      EXPECT_NE(mapping.find(map.regions[static_cast<std::size_t>(props[k])].name + " = p" + std::to_string(k + 1) + "\n"),
                std::string::npos)
          << mapping;
  }
}

TEST(DecomposeCorpus, EveryMapWithLocativesOfItsOwnNames) {
  auto maps = corpus_maps();
  if (maps.empty()) GTEST_SKIP() << "no LTLMoP corpus in " << MNEMO_SHARED_DIR;
  for (const auto& path : maps) {
    SCOPED_TRACE(path);
    auto map = ltlmop::read_region_map(path);
    auto props = map.proposition_regions();
    auto name = [&](std::size_t i) { return map.regions[static_cast<std::size_t>(props[i % props.size()])].name; };
    std::vector<Locative> locatives;
    locatives.push_back({Locative::Kind::Near, name(0), "", kNearDistance, {}});
    locatives.push_back({Locative::Kind::Within, name(1), "", 30, {}});
    for (std::size_t i = 0; i + 2 < props.size() && i < 4; i += 2) {
      Locative between{Locative::Kind::Between, name(i), name(i + 2), 0, {}};
      try {
        decompose(map, {between});
        locatives.push_back(between);
      } catch (const InputError& e) {
        // Only an empty `between` for this pair (as test_random.cpp): any other error, a map Boost
        // could not cut say, is a failure and not a pair to leave out.
        EXPECT_NE(e.diagnostic().message.find("is empty"), std::string::npos) << e.diagnostic().message;
      }
    }
    Decomposition d = decompose(map, locatives);
    test::check_decomposition(map, locatives, d);
    for (const auto& l : locatives) EXPECT_GE(d.find(l.name()), 0) << l.name();
  }
}

TEST(DecomposeCorpus, GroceryAislesBetweenTheCorners) {
  auto path = ltlmop::test::corpus_dir() / "grocery" / "grocery.regions";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no grocery map in " << MNEMO_SHARED_DIR;
  auto map = ltlmop::read_region_map(path.string());
  std::vector<Locative> locatives{{Locative::Kind::Between, "r1", "r2", 0, {}},
                                  {Locative::Kind::Between, "r3", "r4", 0, {}}};
  Decomposition d = decompose(map, locatives);
  test::check_decomposition(map, locatives, d);
  for (const char* n : {"between$r1$and$r2$", "between$r3$and$r4$", "r1", "r2", "r3", "r4", "office", "others"}) {
    int i = d.find(n);
    ASSERT_GE(i, 0) << n;
    EXPECT_FALSE(d.names[static_cast<std::size_t>(i)].pieces.empty()) << n;
  }
  // The corners are apart from the aisles between them (LTLMoP: r1 = p12, between$r1$and$r2$ = p15).
  EXPECT_EQ(d.names[static_cast<std::size_t>(d.find("r1"))].pieces.size(), 1u);
  std::string mapping = region_mapping_text(d);
  EXPECT_NE(mapping.find("between$r1$and$r2$ = p"), std::string::npos) << mapping;
  EXPECT_NE(mapping.find("others = p"), std::string::npos) << mapping;
}

}  // namespace
}  // namespace mnemo::decompose
