// `mnemo compile` (src/cli/cmd_compile.cpp), driven through CLI11 as main() drives it: outputs are
// written on success, none at all on bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "diag/diagnostic.hpp"
#include "io/slugsin.hpp"
#include "ltlmop/jtlv.hpp"
#include "ltlmop/region_map.hpp"
#include "ltlmop/spec_file.hpp"
#include "english/compile.hpp"
#include "io/text_file.hpp"
#include "english/decomposed_files.hpp"
#include "compile_command.hpp"
#include "task_files.hpp"

namespace mnemo::english {
namespace {

using testing::run_compile;
using testing::TaskDir;

TEST(CompileCommand, WritesSlugsinAndTheJtlvPair) {
  TaskDir d;
  std::string spec = testing::restaurant_dir() + "/restaurant.spec";
  ASSERT_EQ(run_compile({spec, "--slugsin", d.path("r.slugsin"), "--ltl", d.path("r.ltl"), "--smv", d.path("r.smv")}), 0);
  Gr1Spec back = read_slugsin(d.path("r.slugsin"));
  EXPECT_NE(back.find("m_order_kitchen"), std::nullopt);
  EXPECT_EQ(back.inputs().size(), 3u);
  Gr1Spec jtlv = ltlmop::read_jtlv_files(d.path("r"));
  EXPECT_EQ(jtlv.num_vars(), back.num_vars());
}

TEST(CompileCommand, BadInputWritesNoOutputFile) {
  TaskDir d;
  for (const std::string& sentence : {std::string("Visit kichen."), std::string("Please fetch the coffee."),
                                      std::string("truck is set on order and reset on customer."),
                                      std::string("Visit all rooms.")}) {
    SCOPED_TRACE(sentence);
    std::string spec = d.write("bad.spec", {"Go to kitchen.", sentence});
    EXPECT_THROW(run_compile({spec, "--slugsin", d.path("o.slugsin"), "--ltl", d.path("o.ltl"), "--smv", d.path("o.smv")}),
                 InputError);
    EXPECT_FALSE(std::filesystem::exists(d.path("o.slugsin")));
    EXPECT_FALSE(std::filesystem::exists(d.path("o.ltl")));
    EXPECT_FALSE(std::filesystem::exists(d.path("o.smv")));
  }
  std::string missing = d.write("m.spec", {"Go to kitchen."}, "memory", "gone.regions");
  EXPECT_THROW(run_compile({missing, "--slugsin", d.path("o.slugsin")}), InputError);
  EXPECT_FALSE(std::filesystem::exists(d.path("o.slugsin")));
}

TEST(CompileCommand, LtlWithoutSmvIsBadUsage) {
  TaskDir d;
  EXPECT_THROW(run_compile({testing::restaurant_dir() + "/restaurant.spec", "--ltl", d.path("x.ltl")}), InputError);
  EXPECT_FALSE(std::filesystem::exists(d.path("x.ltl")));
}

TEST(CompileCommand, GrammarAndNoStayThereOptions) {
  TaskDir d;
  std::string spec = d.write("g.spec", {"After each time you have sensed order, go to kitchen."}, "structured");
  EXPECT_THROW(run_compile({spec}), InputError);
  ASSERT_EQ(run_compile({spec, "--grammar", "memory", "--slugsin", d.path("with.slugsin")}), 0);
  ASSERT_EQ(run_compile({spec, "--grammar", "memory", "--no-stay-there", "--slugsin", d.path("without.slugsin")}), 0);
  EXPECT_EQ(read_slugsin(d.path("with.slugsin"))[Part::SysTrans].size(),
            read_slugsin(d.path("without.slugsin"))[Part::SysTrans].size() + 1);
}

// Two overlapping rooms in free space, and a locative: LTLMoP's files of the decomposition.
std::string overlap_task(const TaskDir& d) {
  std::ofstream(d.path("two.regions"))
      << "Regions: # Name, Type, Pos X, Pos Y, Width, Height, Color R, Color G, Color B\n"
         "boundary\trect\t0\t0\t300\t100\t192\t192\t192\n"
         "a\trect\t10\t10\t60\t60\t255\t0\t0\n"
         "b\trect\t50\t30\t60\t60\t0\t0\t255\n"
         "c\trect\t220\t10\t60\t60\t0\t255\t0\n";
  return d.write("two.spec", {"Visit a.", "Visit between b and c.", "Always not near c."}, "structured", "two.regions");
}

TEST(CompileCommand, DecomposedWritesLtlmopsRegionMappingAndPiecesThatReadBack) {
  TaskDir d;
  std::string spec = overlap_task(d);
  std::filesystem::create_directories(d.path("out"));
  ASSERT_EQ(run_compile({spec, "--decomposed", d.path("out")}), 0);
  CompiledTask task = compile_task(spec);
  const auto& dec = task.decomposition;

  // the .spec: the task as it was, with the RegionMapping LTLMoP would write before Spec:
  ltlmop::SpecFile back = ltlmop::read_spec_file(d.path("out/two.spec"));
  ASSERT_EQ(back.region_mapping.size(), dec.names.size());
  for (std::size_t i = 0; i < dec.names.size(); ++i) {
    EXPECT_EQ(back.region_mapping[i].first, dec.names[i].name);
    std::string pieces;
    for (int k : dec.names[i].pieces) pieces += (pieces.empty() ? "" : ", ") + decompose::Decomposition::ltlmop_piece_name(k);
    EXPECT_EQ(back.region_mapping[i].second, pieces);
  }
  ASSERT_EQ(back.spec.size(), task.file.spec.size());
  for (std::size_t i = 0; i < back.spec.size(); ++i) EXPECT_EQ(back.spec[i].text, task.file.spec[i].text);
  EXPECT_EQ(back.sensors.size(), task.file.sensors.size());
  EXPECT_EQ(back.region_file, "two.regions");

  // the pieces, named p1 .. pN in code order
  ltlmop::RegionMap pieces = ltlmop::read_region_map(d.path("out/two_decomposed.regions"));
  std::vector<std::string> names;
  for (int r : pieces.proposition_regions()) names.push_back(pieces.regions[static_cast<std::size_t>(r)].name);
  ASSERT_EQ(names.size(), static_cast<std::size_t>(dec.piece_count()));
  for (int k = 0; k < dec.piece_count(); ++k) EXPECT_EQ(names[static_cast<std::size_t>(k)], "p" + std::to_string(k + 1));

  // a second run rewrites the section instead of adding one, and compiles to the same mapping
  std::filesystem::copy_file(d.path("two.regions"), d.path("out/two.regions"));
  ASSERT_EQ(run_compile({d.path("out/two.spec"), "--decomposed", d.path("out")}), 0);
  ltlmop::SpecFile again = ltlmop::read_spec_file(d.path("out/two.spec"));
  EXPECT_EQ(again.region_mapping, back.region_mapping);
  EXPECT_EQ(again.spec.size(), back.spec.size());
}

TEST(CompileCommand, DecomposedIntoAMissingFolderOrOnBadInputWritesNothing) {
  TaskDir d;
  std::string spec = overlap_task(d);
  EXPECT_THROW(run_compile({spec, "--decomposed", d.path("nowhere")}), InputError);
  std::filesystem::create_directories(d.path("out"));
  std::string bad = d.write("bad.spec", {"Visit between a and cc."}, "structured", "two.regions");
  EXPECT_THROW(run_compile({bad, "--decomposed", d.path("out"), "--slugsin", d.path("out/bad.slugsin")}), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(d.path("out")));
}

TEST(RegionMappingText, ReplacesTheSectionKeepingEverythingElse) {
  const std::string mapping = "r1 = p2\nothers = p1\n";
  EXPECT_EQ(with_region_mapping("A:\nx\n\nRegionMapping: # old\nr1 = p9\nr2 = p8\n\nSpec:\nvisit r1\n", mapping),
            "A:\nx\n\nRegionMapping: # old\nr1 = p2\nothers = p1\n\nSpec:\nvisit r1\n");
  EXPECT_EQ(with_region_mapping("A:\nx\n\nSpec:\nvisit r1", mapping),
            "A:\nx\n\nRegionMapping: # Mapping between region names and their decomposed counterparts\n"
            "r1 = p2\nothers = p1\n\nSpec:\nvisit r1");
  // Windows line ends stay Windows line ends
  EXPECT_EQ(with_region_mapping("RegionMapping:\r\nr1 = p9\r\n\r\nSpec:\r\n", mapping),
            "RegionMapping:\r\nr1 = p2\r\nothers = p1\r\n\r\nSpec:\r\n");
}

}  // namespace
}  // namespace mnemo::english
