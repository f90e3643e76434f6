// packsim run of dice logs their alignment over time: one alignment.csv row per batch plus
// the final packing, whose numbers are those of the final analysis; sphere runs and
// output.alignment_every = 0 write none of it.
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace packsim::test {
namespace {

const std::string kScenario = std::string(PACKSIM_SOURCE_DIR) + "/scenarios/corner-dice.toml";

TEST(DiceOverTime, OneRowPerBatchAndTheLastIsTheFinalAnalysis) {
  TempDir dir;
  const CommandResult r = run_packsim("run " + kScenario + " --set particles.count=12 --out " + dir.file("run"));
  ASSERT_EQ(r.exit_status, 0) << r.output;
  EXPECT_NE(r.output.find("alignment.csv dice_alignment.csv healing.csv"), std::string::npos) << r.output;
  const auto rows = csv_rows(read_text(dir.file("run/alignment.csv")));
  ASSERT_EQ(rows.size(), 1u + 12u) << "header, 11 samples before the feeds of dice 2..12, the final packing";
  EXPECT_EQ(rows[0][0], "t_s");
  for (size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(std::stoi(rows[i][1]), int(i)) << "dice at sample " << i;
  EXPECT_NEAR(std::stod(rows[1][0]), 0.5, 1e-6) << "the first sample is the feed interval after the first die";

  const nlohmann::json s = nlohmann::json::parse(read_text(dir.file("run/summary.json")));
  const std::vector<std::string>& last = rows.back();
  EXPECT_NEAR(std::stod(last[2]), s["analysis"]["aligned_fraction_5deg"].get<double>(), 1e-6);
  EXPECT_NEAR(std::stod(last[4]), s["analysis"]["on_node_fraction"].get<double>(), 1e-6);
  EXPECT_EQ(std::stoi(last[5]), s["analysis"]["vacancies"].get<int>());
  EXPECT_EQ(s["alignment_over_time"]["samples"], 12);
  // Every die at every sample: 1 + 2 + ... + 11 before the feeds, 12 at the end.
  EXPECT_EQ(csv_rows(read_text(dir.file("run/dice_alignment.csv"))).size(), 1u + 66u + 12u);
  EXPECT_TRUE(file_exists(dir.file("run/healing.csv")));
}

TEST(DiceOverTime, NothingWhenNotAskedOrNotDice) {
  TempDir dir;
  ASSERT_EQ(run_packsim("run " + kScenario + " --set particles.count=3 --set output.alignment_every=0 --out " +
                        dir.file("off")).exit_status, 0);
  EXPECT_FALSE(file_exists(dir.file("off/alignment.csv")));
  EXPECT_FALSE(file_exists(dir.file("off/healing.csv")));
  const nlohmann::json s = nlohmann::json::parse(read_text(dir.file("off/summary.json")));
  EXPECT_FALSE(s.contains("alignment_over_time"));

  const std::string spheres = std::string(PACKSIM_SOURCE_DIR) + "/scenarios/hsp-spheres.toml";
  ASSERT_EQ(run_packsim("run " + spheres + " --set particles.count=3 --out " + dir.file("spheres")).exit_status, 0);
  EXPECT_FALSE(file_exists(dir.file("spheres/alignment.csv")));
}

TEST(DiceOverTime, ANegativeIntervalIsBadInput) {
  TempDir dir;
  const CommandResult r = run_packsim("run " + kScenario + " --set output.alignment_every=-1 --out " + dir.file("bad"));
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.output.find("output.alignment_every"), std::string::npos) << r.output;
  EXPECT_FALSE(file_exists(dir.file("bad")));
}

}  // namespace
}  // namespace packsim::test
