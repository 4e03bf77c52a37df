// `mnemo compile` (src/cli/cmd_compile.cpp), driven through CLI11 as main() drives it: outputs are
// written on success, none at all on bad input.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli/commands.hpp"
#include "diag/diagnostic.hpp"
#include "io/slugsin.hpp"
#include "ltlmop/jtlv.hpp"
#include "task_files.hpp"

namespace mnemo::cli {
Command add_compile_command(CLI::App& parent);
}

namespace mnemo::english {
namespace {

using testing::TaskDir;

int run(std::vector<std::string> args) {
  CLI::App app{"mnemo"};
  cli::Command c = cli::add_compile_command(app);
  args.insert(args.begin(), "compile");
  std::reverse(args.begin(), args.end());  // CLI11 takes a vector in reverse order
  app.parse(args);
  return c.run();
}

TEST(CompileCommand, WritesSlugsinAndTheJtlvPair) {
  TaskDir d;
  std::string spec = testing::restaurant_dir() + "/restaurant.spec";
  ASSERT_EQ(run({spec, "--slugsin", d.path("r.slugsin"), "--ltl", d.path("r.ltl"), "--smv", d.path("r.smv")}), 0);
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
    EXPECT_THROW(run({spec, "--slugsin", d.path("o.slugsin"), "--ltl", d.path("o.ltl"), "--smv", d.path("o.smv")}),
                 InputError);
    EXPECT_FALSE(std::filesystem::exists(d.path("o.slugsin")));
    EXPECT_FALSE(std::filesystem::exists(d.path("o.ltl")));
    EXPECT_FALSE(std::filesystem::exists(d.path("o.smv")));
  }
  std::string missing = d.write("m.spec", {"Go to kitchen."}, "memory", "gone.regions");
  EXPECT_THROW(run({missing, "--slugsin", d.path("o.slugsin")}), InputError);
  EXPECT_FALSE(std::filesystem::exists(d.path("o.slugsin")));
}

TEST(CompileCommand, LtlWithoutSmvIsBadUsage) {
  TaskDir d;
  EXPECT_THROW(run({testing::restaurant_dir() + "/restaurant.spec", "--ltl", d.path("x.ltl")}), InputError);
  EXPECT_FALSE(std::filesystem::exists(d.path("x.ltl")));
}

TEST(CompileCommand, GrammarAndNoStayThereOptions) {
  TaskDir d;
  std::string spec = d.write("g.spec", {"After each time you have sensed order, go to kitchen."}, "structured");
  EXPECT_THROW(run({spec}), InputError);
  ASSERT_EQ(run({spec, "--grammar", "memory", "--slugsin", d.path("with.slugsin")}), 0);
  ASSERT_EQ(run({spec, "--grammar", "memory", "--no-stay-there", "--slugsin", d.path("without.slugsin")}), 0);
  EXPECT_EQ(read_slugsin(d.path("with.slugsin"))[Part::SysTrans].size(),
            read_slugsin(d.path("without.slugsin"))[Part::SysTrans].size() + 1);
}

}  // namespace
}  // namespace mnemo::english
