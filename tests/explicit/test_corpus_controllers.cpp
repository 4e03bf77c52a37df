// Every corpus specification slugs solves quickly: synthesize() gives slugs' verdict, and when
// realizable its controller passes the explicit verifier (standard semantics, as slugs' reference).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "explicit/explicit.hpp"
#include "io/slugsin.hpp"
#include "synth/synthesis.hpp"

namespace fs = std::filesystem;
using namespace mnemo;

namespace {

// The specifications slugs decides in at most 1.5 s whose controllers are small enough to extract
// and verify in a unit test (at most about 10 000 states). Left out, measured: amba_02 (54 065
// states), genbuf_07 and up (16 385 states, doubling per size), the realizable cinderella
// instances (13 608 states with hundreds of successors each, 38 s to extract), factory_assembly_7x3
// (89 521 states), moving_obstacle_16x16, gr1c's arbiter10+, lift10+ and 2trolls (exponential in
// the number of clients). Their verdicts are tested in tests/synth.
bool small_controller(const std::string& spec) {
  if (spec.rfind("examples/", 0) == 0) return true;
  for (const char* name :
       {"amba/amba_01", "genbuf/genbuf_02", "genbuf/genbuf_03", "genbuf/genbuf_04", "genbuf/genbuf_05",
        "genbuf/genbuf_06", "generators/cinderella_stepmother_n5c2_6_by_4", "generators/factory_assembly_3x3_1_1errors",
        "generators/factory_assembly_4x3_1_1errors", "generators/factory_assembly_5x3_1_0errors",
        "generators/factory_assembly_5x3_1_4errors", "generators/factory_assembly_5x3_1_5errors",
        "generators/factory_assembly_5x4_1_0errors", "generators/moving_obstacle_8x8_0glitches",
        "generators/moving_obstacle_8x8_1glitches", "gr1c/arbiter05", "gr1c/gr1c_1troll", "gr1c/gr1c_adv",
        "gr1c/gr1c_counter.", "gr1c/gr1c_counter3", "gr1c/gr1c_gridworld_bool", "gr1c/gr1c_gridworld_env.",
        "gr1c/gr1c_gridworld_env_bool", "gr1c/gr1c_gw2goals1obs.", "gr1c/gr1c_trivial.",
        "gr1c/gr1c_trivial_partwin", "gr1c/gr1c_tunnel", "gr1c/lift05"})
    if (spec.rfind(name, 0) == 0) return true;
  return false;
}

}  // namespace

TEST(CorpusControllers, SlugsVerdictAndAVerifiedController) {
  const fs::path bench = fs::path(MNEMO_SHARED_DIR) / "bench";
  const fs::path tsv = bench / "slugs-reference.tsv";
  if (!fs::exists(tsv)) GTEST_SKIP() << "slugs reference verdicts not found at " << tsv;
  std::ifstream in(tsv);
  std::string line;
  std::getline(in, line);  // header
  int verified = 0, unrealizable = 0;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string spec_path, verdict, seconds;
    fields >> spec_path >> verdict >> seconds;
    if (verdict != "realizable" && verdict != "unrealizable") continue;
    if (std::stod(seconds) > 1.5 || !small_controller(spec_path)) continue;
    const auto start = std::chrono::steady_clock::now();
    const Gr1Spec spec = read_slugsin((bench / "slugsin" / spec_path).string());
    const SynthesisResult r = synthesize(spec);
    ASSERT_EQ(r.realizable, verdict == "realizable") << spec_path;
    std::size_t states = 0;
    const double synth_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (r.realizable) {
      ASSERT_TRUE(r.controller.has_value()) << spec_path;
      states = r.controller->states.size();
      const VerifyResult v = verify_controller(spec, *r.controller, InitSemantics::Standard);
      EXPECT_TRUE(v.ok) << spec_path << ": " << v.violation;
      ++verified;
    } else {
      ++unrealizable;
    }
    std::printf("%-55s %-12s %7zu states, synthesis %6.2f s, total %6.2f s\n", spec_path.c_str(), verdict.c_str(), states,
                synth_seconds, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    std::fflush(stdout);
  }
  EXPECT_GE(verified, 40);
  EXPECT_GE(unrealizable, 5);
}
