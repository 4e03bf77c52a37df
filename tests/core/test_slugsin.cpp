// Reading slugs' input format: every file of the shared corpus reads, and bad input gets a located
// message.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/slugsin.hpp"

namespace fs = std::filesystem;
using namespace mnemo;

namespace {

Diagnostic error_of(const std::string& text) {
  try {
    parse_slugsin(text, "t.slugsin");
  } catch (const InputError& e) {
    return e.diagnostic();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

}  // namespace

TEST(Slugsin, ReadsEveryCorpusFile) {
  fs::path dir = fs::path(MNEMO_SHARED_DIR) / "bench" / "slugsin";
  if (!fs::exists(dir)) GTEST_SKIP() << "shared corpus not found at " << dir;
  int count = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().extension() != ".slugsin") continue;
    ++count;
    EXPECT_NO_THROW(read_slugsin(e.path().string())) << e.path();
  }
  EXPECT_EQ(count, 118);
}

TEST(Slugsin, SectionsAndBuffers) {
  Gr1Spec s = parse_slugsin(
      "[INPUT]\na\n# comment\n[OUTPUT]\nb\n[SYS_TRANS]\n$ 2 | a b' & ? 0 ! b\n[SYS_LIVENESS]\nb\n! b\n", "t");
  ASSERT_EQ(s.num_vars(), 2);
  EXPECT_EQ(s.variables[0].owner, Owner::Env);
  ASSERT_EQ(s[Part::SysTrans].size(), 1u);
  EXPECT_EQ(s[Part::SysTrans][0].where.line, 7);
  // $ 2 (a | b') (? 0 & !b)  ==  (a | b') & !b
  const Formula& f = s[Part::SysTrans][0].formula;
  for (int m = 0; m < 8; ++m) {
    bool a = m & 1, b = m & 2, bn = m & 4;
    EXPECT_EQ(evaluate(f, {a, b}, {false, bn}), (a || bn) && !b);
  }
  EXPECT_EQ(s[Part::SysLiveness].size(), 2u);
  EXPECT_EQ(s.livenesses(Part::EnvLiveness).size(), 1u);  // empty means one `true`
}

TEST(Slugsin, BadInputIsLocated) {
  auto d = error_of("[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n| a c\n");
  EXPECT_EQ(d.where.line, 6);
  EXPECT_EQ(d.where.column, 5);
  EXPECT_NE(d.message.find("unknown proposition 'c'"), std::string::npos);

  d = error_of("[INPUT]\na\n[OUTPUT]\nb\n[ENV_TRANS]\n| a b'\n");
  EXPECT_EQ(d.where.column, 5);
  EXPECT_NE(d.message.find("primed output 'b'"), std::string::npos);

  d = error_of("[INPUT]\na\n[OUTPUT]\nb\n[ENV_INIT]\nb\n");
  EXPECT_NE(d.message.find("may not appear in [ENV_INIT]"), std::string::npos);

  d = error_of("[INPUT]\na\n[OUTPUT]\nb\n[SYS_INIT]\n& a\n");
  EXPECT_NE(d.message.find("ends too early"), std::string::npos);

  d = error_of("[INPUT]\na\n[OUTPUT]\nb\n[SYS_INIT]\n& a b b\n");
  EXPECT_NE(d.message.find("stray token"), std::string::npos);
  EXPECT_EQ(d.where.column, 7);

  d = error_of("[INPUT]\na\n[SYS_INIT]\na\n");
  EXPECT_NE(d.message.find("missing section [OUTPUT]"), std::string::npos);

  d = error_of("[INPUT]\na\n[OUTPUT]\n[SYS_TRANZ]\n");
  EXPECT_NE(d.message.find("unknown section"), std::string::npos);

  d = error_of("a\n[INPUT]\n");
  EXPECT_EQ(d.where.line, 1);

  d = error_of("[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n$ 1 ? 0\n");
  EXPECT_NE(d.message.find("refers to buffer element"), std::string::npos);
}

TEST(Slugsin, WriteThenReadIsTheSameSpec) {
  std::string text = "[INPUT]\na\n\n[OUTPUT]\nb\nc\n\n[ENV_TRANS]\n| a ! a'\n\n[SYS_LIVENESS]\n^ b c'\n";
  Gr1Spec s = parse_slugsin(text, "t");
  Gr1Spec again = parse_slugsin(write_slugsin(s), "t2");
  EXPECT_EQ(again.names(), s.names());
  EXPECT_EQ(to_prefix(again[Part::SysLiveness][0].formula, again.names()), "^ b c'");
}
