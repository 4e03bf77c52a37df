// Random differential tests of the whole command: on random small specifications `mnemo synth`
// agrees with the explicit-state oracle under both semantics, and every controller it writes is one
// `mnemo verify` accepts; mangled specification files never crash it.
#include <random>

#include "cli_runner.hpp"
#include "explicit/explicit.hpp"
#include "io/slugsin.hpp"

using mnemo::testing::CliRun;
using mnemo::testing::CliTest;

namespace {

// Each run starts the binary afresh, which AddressSanitizer makes ~15 times slower: fewer rounds
// there keep `make sanitize` quick while the plain build runs the full count.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kRounds = 10;
#else
constexpr int kRounds = 40;
#endif

}  // namespace

TEST_F(CliTest, AgreesWithTheOracleAndItsControllersVerify) {
  std::mt19937_64 rng(2026);
  int realizable = 0, unrealizable = 0;
  for (int round = 0; round < kRounds; ++round) {
    mnemo::RandomSpecShape shape;
    shape.inputs = 1 + static_cast<int>(rng() % 2);
    shape.outputs = 1 + static_cast<int>(rng() % 3);
    mnemo::Gr1Spec spec = mnemo::random_spec(rng, shape);
    std::string text = mnemo::write_slugsin(spec);
    write("r.slugsin", text);
    for (const char* semantics : {"standard", "robotics"}) {
      bool expected = mnemo::explicit_realizable(
          spec, std::string(semantics) == "robotics" ? mnemo::InitSemantics::Robotics : mnemo::InitSemantics::Standard);
      std::string opt = std::string(" --semantics ") + semantics;
      CliRun r = mnemo("synth r.slugsin --aut r.aut" + opt);
      ASSERT_EQ(r.exit_code, expected ? 0 : 1) << semantics << "\n" << text << r.err;
      ASSERT_EQ(r.out.rfind(expected ? "RESULT: realizable\n" : "RESULT: unrealizable\n", 0), 0u) << r.out;
      ASSERT_EQ(exists("r.aut"), expected);
      (expected ? realizable : unrealizable)++;
      if (!expected) continue;
      CliRun v = mnemo("verify r.slugsin r.aut" + opt);
      EXPECT_EQ(v.exit_code, 0) << semantics << "\n" << text << v.out << v.err;
      std::filesystem::remove(path("r.aut"));
    }
  }
  // The generator is meant to give both verdicts often; a test seeing only one would prove little.
  EXPECT_GT(realizable, kRounds / 4);
  EXPECT_GT(unrealizable, kRounds / 4);
}

TEST_F(CliTest, MangledSpecificationsNeverCrash) {
  const std::string good = mnemo::testing::slurp(std::string(MNEMO_SOURCE_DIR) + "/examples/alarm_memory.slugsin");
  std::mt19937_64 rng(11);
  const std::string alphabet = "[]!&|^$?01' \nabkhI_NPUTOSYLVE#";
  for (int round = 0; round < kRounds * 3 / 2; ++round) {
    std::string t = good;
    int edits = 1 + static_cast<int>(rng() % 5);
    for (int e = 0; e < edits; ++e) {
      std::size_t at = rng() % (t.size() + 1);
      switch (rng() % 3) {
        case 0: if (at < t.size()) t.erase(at, 1 + rng() % 8); break;
        case 1: t.insert(t.begin() + static_cast<long>(at), alphabet[rng() % alphabet.size()]); break;
        default: t = t.substr(0, at);
      }
    }
    write("m.slugsin", t);
    CliRun r = mnemo("synth m.slugsin --aut m.aut");
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1 || r.exit_code == 2) << r.exit_code << "\n" << t << r.err;
    if (r.exit_code == 2) {
      EXPECT_EQ(r.err.rfind("m.slugsin:", 0), 0u) << r.err;
      EXPECT_FALSE(exists("m.aut"));
    }
    std::filesystem::remove(path("m.aut"));
  }
}
