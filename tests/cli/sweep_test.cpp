// packsim sweep: a grid of runs in parallel into one table; finished points are skipped on
// a second sweep; the Slurm array script's per-task command, executed here, gives the same
// table after --collect; bad campaigns exit 2 before anything runs.
#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace packsim::test {
namespace {

const std::string kScenario = std::string(PACKSIM_SOURCE_DIR) + "/scenarios/hsp-spheres.toml";

std::string campaign(const std::string& out) {
  return "scenario = \"" + kScenario + "\"\nout = \"" + out + "\"\nseeds = [1, 2]\n"
         "[vary]\n\"feed.batch\" = [1, 3]\n[set]\n\"particles.count\" = 15\n";
}

// The table without the columns that legitimately differ between two sweeps (wall time, dir).
std::string outcome_columns(const std::string& csv) {
  std::string out;
  for (const auto& r : csv_rows(csv)) {
    for (size_t i = 0; i + 1 < r.size(); ++i) {
      if (i != 8) out += r[i] + ",";  // 8: wall_s
    }
    out += "\n";
  }
  return out;
}

TEST(Sweep, RunsTheGridInParallelIntoOneTableAndSkipsFinishedPoints) {
  TempDir dir;
  write_text(dir.file("c.toml"), campaign(dir.file("out")));
  const CommandResult r = run_packsim("sweep " + dir.file("c.toml") + " --jobs 2");
  ASSERT_EQ(r.exit_status, 0) << r.output;
  const auto rows = csv_rows(read_text(dir.file("out/table.csv")));
  ASSERT_EQ(rows.size(), 1u + 4u);
  EXPECT_EQ(rows[0][1], "feed.batch");
  EXPECT_EQ(rows[0][2], "seed");
  // Point i: feed.batch slowest, seed fastest.
  const char* expected[4][2] = {{"1", "1"}, {"1", "2"}, {"3", "1"}, {"3", "2"}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(rows[size_t(i + 1)][1], expected[i][0]);
    EXPECT_EQ(rows[size_t(i + 1)][2], expected[i][1]);
    EXPECT_EQ(rows[size_t(i + 1)][3], "settled");
    EXPECT_EQ(rows[size_t(i + 1)][5], "15");
  }
  // Again: nothing runs. A point whose run was lost (no summary, no checkpoint) runs again.
  const CommandResult again = run_packsim("sweep " + dir.file("c.toml"));
  EXPECT_NE(again.output.find("4 point(s) already finished"), std::string::npos) << again.output;
  std::remove(dir.file("out/points/0002/summary.json").c_str());
  const std::string before = outcome_columns(read_text(dir.file("out/table.csv")));
  const CommandResult third = run_packsim("sweep " + dir.file("c.toml"));
  EXPECT_NE(third.output.find("3 point(s) already finished"), std::string::npos) << third.output;
  EXPECT_NE(third.output.find("[1/1] point 0002"), std::string::npos) << third.output;
  EXPECT_EQ(outcome_columns(read_text(dir.file("out/table.csv"))), before) << "the run again is the same run";
}

TEST(Sweep, TheSlurmArrayTasksRunLocallyAndCollectIntoTheSameTable) {
  TempDir dir;
  write_text(dir.file("c.toml"), campaign(dir.file("local")));
  ASSERT_EQ(run_packsim("sweep " + dir.file("c.toml") + " --jobs 2").exit_status, 0);
  const CommandResult emit = run_packsim("sweep " + dir.file("c.toml") + " --out " + dir.file("cluster") +
                                         " --emit-slurm " + dir.file("array.sh"));
  ASSERT_EQ(emit.exit_status, 0) << emit.output;
  const std::string script = read_text(dir.file("array.sh"));
  EXPECT_NE(script.find("#SBATCH --array=0-3"), std::string::npos) << script;
  EXPECT_NE(script.find("--point \"${SLURM_ARRAY_TASK_ID"), std::string::npos) << script;
  for (int task = 0; task < 4; ++task) {
    const std::string command = "SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " bash " + dir.file("array.sh") +
                                " > /dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << "task " << task;
  }
  EXPECT_FALSE(file_exists(dir.file("cluster/table.csv"))) << "array tasks write no table";
  const CommandResult collect = run_packsim("sweep " + dir.file("c.toml") + " --out " + dir.file("cluster") + " --collect");
  ASSERT_EQ(collect.exit_status, 0) << collect.output;
  EXPECT_EQ(outcome_columns(read_text(dir.file("cluster/table.csv"))),
            outcome_columns(read_text(dir.file("local/table.csv"))));
}

TEST(Sweep, AScenarioWithVaryAndSeeds) {
  TempDir dir;
  const CommandResult r = run_packsim("sweep " + kScenario + " --vary particles.count=4,6 --seeds 1 --set feed.batch=2 --out " +
                                      dir.file("v"));
  ASSERT_EQ(r.exit_status, 0) << r.output;
  const auto rows = csv_rows(read_text(dir.file("v/table.csv")));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][5], "4");
  EXPECT_EQ(rows[2][5], "6");
  const std::string resolved = read_text(dir.file("v/points/0001/scenario.resolved.toml"));
  EXPECT_NE(resolved.find("batch = 2"), std::string::npos) << "--set reaches every point";
}

TEST(Sweep, BadCampaignsExitTwoBeforeAnythingRuns) {
  TempDir dir;
  write_text(dir.file("typo.toml"), "scenario = \"" + kScenario + "\"\nseed = [1]\n");
  CommandResult r = run_packsim("sweep " + dir.file("typo.toml") + " --out " + dir.file("a"));
  EXPECT_EQ(r.exit_status, 2) << r.output;
  EXPECT_NE(r.output.find("typo.toml:2:1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("unknown campaign key 'seed'"), std::string::npos) << r.output;

  r = run_packsim("sweep " + kScenario + " --vary particles.count=4,-1 --out " + dir.file("b"));
  EXPECT_EQ(r.exit_status, 2) << r.output;
  EXPECT_NE(r.output.find("campaign point 1 (particles.count=-1, seed=1) cannot run"), std::string::npos) << r.output;
  EXPECT_FALSE(file_exists(dir.file("b")));

  ASSERT_EQ(run_packsim("sweep " + kScenario + " --vary particles.count=3 --out " + dir.file("c")).exit_status, 0);
  r = run_packsim("sweep " + kScenario + " --vary particles.count=5 --out " + dir.file("c"));
  EXPECT_EQ(r.exit_status, 2) << r.output;
  EXPECT_NE(r.output.find("holds another campaign"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace packsim::test
