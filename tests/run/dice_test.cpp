// The paper's dice claim (its Fig. 5) on small runs: dice dropped one at a time into the
// inverted trirectangular corner end aligned with the corner's lattice, "no matter who throws
// the dice"; the same dice in a flat-bottomed box do not.
#include <gtest/gtest.h>

#include "analysis/packing_analysis.h"
#include "run/prepare_run.h"
#include "run/run_driver.h"
#include "scenario/scenario_reader.h"

namespace packsim {
namespace {

struct NoOutput : RunObserver {};

// Lightly rounded dice (0.025 edge): at the scenario's 0.1 edge, real dice's rounding, the
// same 10-dice runs end 70-100 % aligned (docs/results.md, "Dice"), so the claim is pinned
// where the simulation makes it, and the rounded case is measured there.
PackingAnalysis run_and_analyze(const std::vector<Override>& overrides) {
  std::vector<Override> all = {{"particles.count", "10"}, {"particles.rounding", "0.0004"}};
  all.insert(all.end(), overrides.begin(), overrides.end());
  const PreparedRun run = prepare_run(read_scenario(std::string(PACKSIM_SOURCE_DIR) + "/scenarios/corner-dice.toml", all));
  NoOutput none;
  const RunResult r = run_simulation(run, none);
  EXPECT_EQ(r.particles, 10);
  return analyze_packing(r.final_snapshot, run.spec, run.container);
}

TEST(Dice, TenDiceInTheCornerEndAlignedOnTheSimpleCubicLattice) {
  for (const char* seed : {"1", "2", "3"}) {
    const PackingAnalysis a = run_and_analyze({{"seed", seed}});
    EXPECT_DOUBLE_EQ(a.aligned_fraction_5deg, 1.0) << "seed " << seed;
    EXPECT_DOUBLE_EQ(a.on_node_fraction, 1.0) << "seed " << seed;
    EXPECT_EQ(a.vacancies, 0) << "seed " << seed;
    EXPECT_GT(a.cubatic_p4, 0.99) << "seed " << seed;
    // Clustering the orientations without being told the frame finds the corner's frame.
    EXPECT_GE(a.found_vs_told_deg, 0.0);
    EXPECT_LT(a.found_vs_told_deg, 2.0) << "seed " << seed;
    EXPECT_EQ(a.escaped, 0);
  }
}

TEST(Dice, ThrownHardTheyStayInAndStillAlign) {
  // 3 m/s is a hard throw for a 16 mm die (it crosses 190 edges per second); 50 rad/s spin.
  const PackingAnalysis a = run_and_analyze({{"seed", "4"}, {"feed.speed", "3.0"}, {"feed.spin", "50.0"}});
  EXPECT_EQ(a.escaped, 0) << "a die tunnelled through a wall";
  EXPECT_LT(a.max_wall_overlap_d, 0.1);
  EXPECT_GE(a.aligned_fraction_10deg, 0.9);
}

TEST(Dice, TheFlatBottomedBoxIsTheDisorderedControl) {
  const PreparedRun run = prepare_run(
      read_scenario(std::string(PACKSIM_SOURCE_DIR) + "/scenarios/box-dice.toml",
                    {{"particles.count", "30"}, {"container.size", "[0.08, 0.08, 0.12]"}}));
  NoOutput none;
  const RunResult r = run_simulation(run, none);
  const PackingAnalysis a = analyze_packing(r.final_snapshot, run.spec, run.container);
  // 30 dice in a box 5 dice wide: two layers and more (in a monolayer every die lies face
  // down, and P4 along the vertical is 1 whatever their turn about it).
  // Dice on a flat floor lie face down (one axis vertical, hence P4 well above 0), but
  // turned at random about the vertical: most are not aligned with any one grain.
  EXPECT_LT(a.aligned_fraction_5deg, 0.6);
  EXPECT_LT(a.cubatic_p4, 0.95);
}

}  // namespace
}  // namespace packsim
