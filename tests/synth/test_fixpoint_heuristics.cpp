// The fixpoint's heuristics (recycling, X within Z, partitioned relations) change how fast, never what: the same winning
// region, on every quick corpus specification, for all four combinations; and the same strategy
// layers in the last round.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/slugsin.hpp"
#include "synth/gr1_fixpoint.hpp"
#include "synth/symbolic_game.hpp"

namespace fs = std::filesystem;
using namespace mnemo;

TEST(FixpointHeuristics, SameWinningRegionAndLayers) {
  fs::path dir = fs::path(MNEMO_SHARED_DIR) / "bench" / "slugsin";
  if (!fs::exists(dir)) GTEST_SKIP() << "shared bench not found at " << dir;
  const char* specs[] = {"examples/firefighting.slugsin",     "examples/multi_robot_scenario.slugsin",
                         "examples/unrealizable1.slugsin",    "examples/water_reservoir.slugsin",
                         "genbuf/genbuf_04.slugsin",          "amba/amba_01.slugsin",
                         "gr1c/lift10.slugsin",               "gr1c/gr1c_tunnel.slugsin",
                         "generators/moving_obstacle_8x8_1glitches.slugsin",
                         "generators/cinderella_stepmother_n5c2_6_by_4.slugsin",
                         "generators/factory_assembly_4x3_1_1errors.slugsin"};
  for (const char* name : specs) {
    Gr1Spec spec = read_slugsin((dir / name).string());
    BddManager manager(spec.num_vars());
    SymbolicGame game(spec);
    FixpointOptions plain;
    plain.keep_strategy = true;
    plain.recycle = false;
    plain.x_within_z = false;
    const WinningRegion reference = winning_region(game, plain);
    for (int variant = 1; variant < 4; ++variant) {
      FixpointOptions o = plain;
      o.recycle = variant & 1;
      o.x_within_z = variant & 2;
      const WinningRegion w = winning_region(game, o);
      EXPECT_EQ(w.z, reference.z) << name << " variant " << variant;
      EXPECT_LE(w.x_iterations, reference.x_iterations) << name << " variant " << variant;
      ASSERT_EQ(w.goals.size(), reference.goals.size()) << name;
      for (std::size_t j = 0; j < w.goals.size(); ++j) {
        // In the last round every layer consists of winning states, so the heuristics keep them.
        EXPECT_EQ(w.goals[j].y, reference.goals[j].y) << name << " goal " << j;
        EXPECT_EQ(w.goals[j].x, reference.goals[j].x) << name << " goal " << j;
      }
    }
    // Partitioned transition relations, from one conjunct per cluster to large clusters.
    for (int budget : {1, 2000}) {
      game.partition_transitions(budget);
      FixpointOptions o = plain;
      o.recycle = o.x_within_z = true;
      const WinningRegion w = winning_region(game, o);
      EXPECT_EQ(w.z, reference.z) << name << " partitioned " << budget;
      ASSERT_EQ(w.goals.size(), reference.goals.size()) << name;
      for (std::size_t j = 0; j < w.goals.size(); ++j) {
        EXPECT_EQ(w.goals[j].y, reference.goals[j].y) << name << " goal " << j << " partitioned " << budget;
        EXPECT_EQ(w.goals[j].x, reference.goals[j].x) << name << " goal " << j << " partitioned " << budget;
      }
    }
  }
}
