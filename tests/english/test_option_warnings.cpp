// Every CompileOption is honoured or warned about (english/option_warnings.hpp): each unimplemented
// option is a warning at its own line, the accepted-but-unused ones a note, an unknown one a warning
// with "did you mean"; LTLMoP's defaults say nothing; and `mnemo compile` prints them through the
// one renderer while still succeeding (exit 0, outputs written).
#include <gtest/gtest.h>

#include <filesystem>

#include "english/compile.hpp"
#include "english/option_warnings.hpp"
#include "compile_command.hpp"
#include "task_files.hpp"

namespace mnemo::english {
namespace {

using testing::run_compile;
using testing::TaskDir;

constexpr int kParserLine = 10;  // TaskDir's `parser:` line; the options given follow it

// A task whose CompileOptions are `parser: structured` and then `options`, one a line.
std::string task_with(const TaskDir& dir, const std::vector<std::string>& options) {
  std::string parser = "structured";
  for (const auto& o : options) parser += "\n" + o;
  return dir.write("options.spec", {"visit kitchen"}, parser);
}

TEST(OptionWarnings, LtlmopsDefaultsSayNothing) {
  TaskDir dir;
  CompiledTask t = compile_task(task_with(dir, {"use_region_bit_encoding: True", "decompose: True", "fastslow: False",
                                                "convexify: False"}));
  EXPECT_TRUE(t.warnings.empty()) << render(t.warnings.at(0));
  // The shipped examples are quiet too, so that a newcomer's first warning means something.
  for (const char* example : {"/examples/restaurant/restaurant.spec", "/examples/restaurant/restaurant_ltl.spec",
                              "/examples/locatives/locatives.spec", "/examples/tutorial/house.spec"}) {
    std::string path = std::string(MNEMO_SOURCE_DIR) + example;
    if (!std::filesystem::exists(path)) continue;
    EXPECT_TRUE(compile_task(path).warnings.empty()) << example;
  }
}

struct Expected {
  std::string option;
  Severity severity;
  std::string message;  // a piece of it
  std::string note;     // a piece of a note
};

TEST(OptionWarnings, EachOptionIsWarnedAtItsLine) {
  const std::vector<Expected> cases = {
      {"synthesizer: jtlv", Severity::Note, "'synthesizer: jtlv' is accepted and not used", "BuDDy"},
      {"symbolic: True", Severity::Note, "'symbolic: True' is accepted and not used", "--symbolic"},
      {"decompse: False", Severity::Warning, "unknown compile option 'decompse' is ignored", "did you mean 'decompose'?"},
      {"fastslow: maybe", Severity::Warning, "'fastslow: maybe' is not True or False", "fastslow: True"},
  };
  for (const auto& c : cases) {
    TaskDir dir;
    CompiledTask t = compile_task(task_with(dir, {"decompose: True", c.option}));
    ASSERT_EQ(t.warnings.size(), 1u) << c.option;
    const Diagnostic& d = t.warnings[0];
    EXPECT_EQ(d.severity, c.severity) << c.option;
    EXPECT_EQ(d.where.line, kParserLine + 2) << c.option;
    EXPECT_EQ(d.where.column, 1) << c.option;
    EXPECT_EQ(d.where.length, static_cast<int>(c.option.find(':'))) << c.option;  // the key underlined
    EXPECT_NE(d.message.find(c.message), std::string::npos) << d.message;
    EXPECT_TRUE(testing::has_note(d, c.note)) << c.option << ": " << render(d);
  }
}

// Honoured all: no word about them (the encoding is tested in test_region_coding.cpp, the convex
// pieces in tests/decompose/test_convex.cpp, fast-slow in test_fast_slow.cpp).
TEST(OptionWarnings, RegionBitEncodingFalseConvexifyAndFastSlowTrueAreHonouredInSilence) {
  TaskDir dir;
  CompiledTask t =
      compile_task(task_with(dir, {"use_region_bit_encoding: False", "convexify: True", "fastslow: True"}));
  EXPECT_TRUE(t.warnings.empty()) << render(t.warnings.at(0));
  EXPECT_FALSE(t.region_props.empty());
  EXPECT_TRUE(t.fast_slow.on());
}

TEST(OptionWarnings, WarningsComeInFileOrder) {
  TaskDir dir;
  CompiledTask t = compile_task(task_with(dir, {"symbolic: True", "fastslow: maybe", "synthesizer: jtlv"}));
  ASSERT_EQ(t.warnings.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(t.warnings[i].where.line, kParserLine + 1 + static_cast<int>(i));
}

TEST(OptionWarnings, AnUnknownParserIsAnErrorAtItsLine) {
  TaskDir dir;
  Diagnostic d = testing::error_of(dir.write("p.spec", {"visit kitchen"}, "ltll"));
  EXPECT_EQ(d.where.line, kParserLine);
  EXPECT_NE(d.message.find("unsupported parser 'ltll'"), std::string::npos);
  EXPECT_TRUE(testing::has_note(d, "did you mean 'ltl'?"));
}

TEST(OptionWarnings, CompilePrintsThemAndStillSucceeds) {
  TaskDir dir;
  std::string spec = task_with(dir, {"fastslow: maybe"});
  std::string err;
  EXPECT_EQ(run_compile({spec, "--slugsin", dir.path("out.slugsin")}, &err), 0);
  EXPECT_TRUE(std::filesystem::exists(dir.path("out.slugsin")));
  EXPECT_NE(err.find(spec + ":" + std::to_string(kParserLine + 1) + ":1: warning: 'fastslow: maybe' is not True or False"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("    fastslow: maybe\n    ^~~~~~~~\n"), std::string::npos) << err;  // the caret under the key
}

}  // namespace
}  // namespace mnemo::english
