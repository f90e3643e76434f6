// packsim run with [vibration]: the container shakes (the effect is named in the summary),
// every body stays awake and no time is skipped while it does, the particles stay inside,
// the positions are written in the container's frame; without the section nothing of it
// exists; bad settings exit 2.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace packsim::test {
namespace {

// 12 spheres into the HSP, shaken at the paper's 30 Hz and A = 0.2 d from 2 s to 5 s.
const std::string kShaken =
    "seed = 2\n"
    "[container]\nkind = \"tetra1\"\nedge = 0.06\n"
    "[particles]\ncount = 12\ndiameter = 0.005\n"
    "[feed]\ninterval = 0.25\n"
    "[vibration]\namplitude = 0.001\nfrequency = 30\nstart = 2.0\nstop = 5.0\n";

nlohmann::json summary_of(const std::string& dir) { return nlohmann::json::parse(read_text(dir + "/summary.json")); }

TEST(VibrationRun, ShakesKeepsEverythingAwakeAndStaysInside) {
  TempDir dir;
  write_text(dir.file("s.toml"), kShaken);
  const CommandResult r = run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("run"));
  ASSERT_EQ(r.exit_status, 0) << r.output;
  const nlohmann::json s = summary_of(dir.file("run"));
  const auto effects = s["effects"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(effects.begin(), effects.end(), "vibration"), effects.end());
  EXPECT_EQ(s["status"], "settled") << "bodies sleep again once the shaking is over";
  EXPECT_GE(s["simulated_seconds"].get<double>(), 5.0) << "the run rests only after the shaking stops";
  // While the walls shake every body is awake (Bullet would not wake one resting on them).
  // timeseries.csv: t_s,particles,kinetic_energy_j,max_speed_m_per_s,eg,awake,steps
  const auto rows = csv_rows(read_text(dir.file("run/timeseries.csv")));
  int shaking_rows = 0;
  for (size_t i = 1; i < rows.size(); ++i) {
    const std::vector<std::string>& f = rows[i];
    if (std::stod(f[0]) >= 2.0 && std::stod(f[0]) < 5.0) {
      ++shaking_rows;
      EXPECT_EQ(f[5], f[1]) << "asleep on a shaken floor at t = " << f[0];
    }
  }
  EXPECT_GT(shaking_rows, 50);
  EXPECT_EQ(s["analysis"]["escaped"], 0);
  EXPECT_LT(s["analysis"]["max_wall_overlap_d"].get<double>(), 0.05) << "positions are in the container's frame";
  const std::string resolved = read_text(dir.file("run/scenario.resolved.toml"));
  // Freezing is on (the spheres' default) and waits for the shaking to stop, as the resolved
  // scenario and the summary say; then it runs.
  EXPECT_NE(resolved.find("freeze = true"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("# rule: solver.freeze: nothing freezes until the walls stop shaking"), std::string::npos) << resolved;
  ASSERT_EQ(s["rules"].size(), 2u) << s["rules"];
  EXPECT_EQ(s["rules"][0].get<std::string>().rfind("solver.freeze: ", 0), 0u) << s["rules"];
  EXPECT_NE(resolved.find("[vibration]"), std::string::npos) << resolved;
}

// Shaken for the first second of a 3 s feed: nothing freezes while the walls move (a frozen
// body could not ride them), and the freezer runs once they have stopped.
TEST(VibrationRun, FreezingWaitsForTheShakingToStopAndThenResumes) {
  TempDir dir;
  write_text(dir.file("s.toml"), "seed = 2\n[container]\nkind = \"tetra1\"\nedge = 0.06\n"
                                 "[particles]\ncount = 12\ndiameter = 0.005\n[feed]\ninterval = 0.25\n"
                                 "[vibration]\namplitude = 0.001\nfrequency = 30\nstop = 1.0\n"
                                 "[output]\ntimeseries_interval = 0.01\n");
  const CommandResult r = run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("run"));
  ASSERT_EQ(r.exit_status, 0) << r.output;
  const nlohmann::json s = summary_of(dir.file("run"));
  EXPECT_GT(s["freezes"].get<int>(), 0) << "freezing did not resume after the shaking";
  // timeseries.csv: t_s, particles, ..., awake (dynamic and not asleep): every body is awake
  // while the walls shake, so none is frozen.
  const auto rows = csv_rows(read_text(dir.file("run/timeseries.csv")));
  ASSERT_GT(rows.size(), 2u);
  int shaking_rows = 0;
  for (size_t i = 1; i < rows.size(); ++i) {
    if (std::stod(rows[i][0]) >= 1.0) break;
    ++shaking_rows;
    EXPECT_EQ(rows[i][5], rows[i][1]) << "frozen or asleep while shaking, t = " << rows[i][0];
  }
  EXPECT_GT(shaking_rows, 50);
}

TEST(VibrationRun, AbsentSectionMeansStaticWalls) {
  TempDir dir;
  write_text(dir.file("s.toml"), kShaken.substr(0, kShaken.find("[vibration]")));
  // A feed interval long enough for the bed to fall asleep between drops.
  ASSERT_EQ(run_packsim("run " + dir.file("s.toml") + " --set feed.interval=1.0 --out " + dir.file("run")).exit_status, 0);
  const nlohmann::json s = summary_of(dir.file("run"));
  const auto effects = s["effects"].get<std::vector<std::string>>();
  EXPECT_EQ(std::find(effects.begin(), effects.end(), "vibration"), effects.end());
  EXPECT_GT(s["skipped_seconds"].get<double>(), 0.0) << "idle time is skipped again";
  EXPECT_NE(read_text(dir.file("run/scenario.resolved.toml")).find("# amplitude not set: no vibration"), std::string::npos);
}

TEST(VibrationRun, BadSettingsExitTwoAndWriteNothing) {
  const std::pair<std::string, std::string> cases[] = {
      {"vibration.frequency=0", "vibration.frequency"},
      {"vibration.amplitude=-0.001", "vibration.amplitude"},
      {"vibration.direction=[0,0,0]", "vibration.direction"},
      {"vibration.stop=1.0", "vibration.stop"},  // before its start of 2 s
  };
  for (const auto& [set, key] : cases) {
    TempDir dir;
    write_text(dir.file("s.toml"), kShaken);
    const CommandResult r = run_packsim("run " + dir.file("s.toml") + " --set '" + set + "' --out " + dir.file("run"));
    EXPECT_EQ(r.exit_status, 2) << set << "\n" << r.output;
    EXPECT_NE(r.output.find(key), std::string::npos) << r.output;
    EXPECT_FALSE(file_exists(dir.file("run"))) << set;
  }
}

}  // namespace
}  // namespace packsim::test
