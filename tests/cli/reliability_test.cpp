// What a run and a sweep do when things go wrong around them: seeds named every way, two
// writers for one folder, a sweep killed hard, Ctrl-C at any time, a full disk, an unusable
// output folder (docs/reliability: scenarios/README.md, "Interrupted runs").
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace packsim::test {
namespace {

const std::string kScenario = std::string(PACKSIM_SOURCE_DIR) + "/scenarios/hsp-spheres.toml";

// Starts `packsim ARGS...` in the background; returns its pid.
pid_t start_packsim(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(PACKSIM_BIN)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    execv(PACKSIM_BIN, argv.data());
    _exit(127);
  }
  return pid;
}

int wait_status(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Waits (up to 60 s) until `path` has at least `lines` lines.
bool wait_for_lines(const std::string& path, int lines) {
  for (int i = 0; i < 6000; ++i) {
    if (file_exists(path)) {
      const std::string text = read_text(path);
      if (std::count(text.begin(), text.end(), '\n') >= lines) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

nlohmann::json summary_of(const std::string& dir) { return nlohmann::json::parse(read_text(dir + "/summary.json")); }

TEST(Seeds, EveryWayOfNamingThemGivesTheSeedTheTableRecords) {
  TempDir dir;
  const std::string common = " --set particles.count=6 --jobs 2 --out ";
  ASSERT_EQ(run_packsim("sweep " + kScenario + " --vary seed=3,4" + common + dir.file("vary")).exit_status, 0);
  const auto rows = csv_rows(read_text(dir.file("vary/table.csv")));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][1], "3");
  EXPECT_EQ(rows[2][1], "4");
  EXPECT_EQ(summary_of(dir.file("vary/points/0000"))["seed"], 3);
  EXPECT_EQ(summary_of(dir.file("vary/points/0001"))["seed"], 4);
  EXPECT_NE(read_text(dir.file("vary/points/0000/packing.dump")), read_text(dir.file("vary/points/0001/packing.dump")));

  write_text(dir.file("c.toml"), "scenario = \"" + kScenario + "\"\n[vary]\nseed = [5, 6]\n[set]\n\"particles.count\" = 6\n");
  ASSERT_EQ(run_packsim("sweep " + dir.file("c.toml") + " --out " + dir.file("file")).exit_status, 0);
  EXPECT_EQ(summary_of(dir.file("file/points/0001"))["seed"], 6);

  ASSERT_EQ(run_packsim("sweep " + kScenario + " --vary feed.batch=1,2 --set seed=7" + common + dir.file("set")).exit_status, 0);
  EXPECT_EQ(summary_of(dir.file("set/points/0000"))["seed"], 7);
  EXPECT_EQ(csv_rows(read_text(dir.file("set/table.csv")))[1][2], "7");

  const CommandResult twice = run_packsim("sweep " + kScenario + " --seeds 2 --set seed=7" + common + dir.file("twice"));
  EXPECT_EQ(twice.exit_status, 2) << twice.output;
  EXPECT_NE(twice.output.find("give one"), std::string::npos) << twice.output;
  EXPECT_FALSE(file_exists(dir.file("twice")));
}

TEST(Lock, AFolderBeingWrittenIsNeitherReplacedNorResumed) {
  TempDir dir;
  const std::string out = dir.file("r");
  const pid_t writer = start_packsim({"run", kScenario, "--set", "particles.count=400", "--out", out});
  ASSERT_TRUE(wait_for_lines(out + "/timeseries.csv", 3));
  for (const std::string& args : {"run " + kScenario + " --force --out " + out, "run --resume " + out}) {
    const CommandResult second = run_packsim(args);
    EXPECT_EQ(second.exit_status, 2) << second.output;
    EXPECT_NE(second.output.find("is being written by another packsim run (process " + std::to_string(writer) + ")"),
              std::string::npos)
        << second.output;
  }
  kill(writer, SIGINT);
  EXPECT_EQ(wait_status(writer), 130);
  EXPECT_FALSE(file_exists(out + "/.packsim.lock"));
}

TEST(Interrupt, CtrlCAtAnyTimeLeavesARunThatResumesToTheSameEnd) {
  TempDir dir;
  // Before the first checkpoint pass (the default is every 100 batches), and after one that
  // was kept in memory only (checkpoint_interval 600 s of wall time has not passed).
  for (const std::string& every : {"100", "5"}) {
    const std::string set = " --set particles.count=60 --set output.checkpoint_every=" + every;
    const std::string whole = dir.file("whole" + every), stopped = dir.file("stopped" + every);
    ASSERT_EQ(run_packsim("run " + kScenario + set + " --out " + whole).exit_status, 0);
    const pid_t pid = start_packsim({"run", kScenario, "--set", "particles.count=60", "--set",
                                     "output.checkpoint_every=" + every, "--out", stopped});
    ASSERT_TRUE(wait_for_lines(stopped + "/timeseries.csv", 400));  // 20 s simulated: 40 batches in
    kill(pid, SIGINT);
    ASSERT_EQ(wait_status(pid), 130) << "the run ended before it could be stopped: nothing was tested";
    ASSERT_TRUE(file_exists(stopped + "/checkpoint.txt")) << "every " << every;
    const CommandResult resumed = run_packsim("run --resume " + stopped);
    ASSERT_EQ(resumed.exit_status, 0) << resumed.output;
    for (const char* f : {"packing.dump", "timeseries.csv"}) {
      EXPECT_EQ(read_text(stopped + "/" + f), read_text(whole + "/" + f)) << f << ", checkpoint every " << every;
    }
  }
}

TEST(Interrupt, ASweepKilledHardTakesItsRunsWithItAndResumesEveryPoint) {
  TempDir dir;
  const std::string out = dir.file("c");
  const pid_t sweep = start_packsim({"sweep", kScenario, "--seeds", "2", "--set", "particles.count=300", "--jobs", "2",
                                     "--out", out});
  ASSERT_TRUE(wait_for_lines(out + "/points/0000/timeseries.csv", 3));
  ASSERT_TRUE(wait_for_lines(out + "/points/0001/timeseries.csv", 3));
  kill(sweep, SIGKILL);
  wait_status(sweep);
  // The runs got SIGTERM with their sweep and stop within a second, resumable.
  for (int i = 0; i < 500 && (file_exists(out + "/points/0000/.packsim.lock") || file_exists(out + "/points/0001/.packsim.lock")); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_FALSE(file_exists(out + "/points/0000/.packsim.lock")) << "an orphan run goes on";
  for (const char* p : {"0000", "0001"}) EXPECT_EQ(summary_of(out + "/points/" + p)["status"], "interrupted") << p;
  const CommandResult again = run_packsim("sweep " + kScenario + " --seeds 2 --set particles.count=300 --jobs 2 --out " + out);
  ASSERT_EQ(again.exit_status, 0) << again.output;
  for (const char* p : {"0000", "0001"}) EXPECT_EQ(summary_of(out + "/points/" + p)["status"], "settled") << p;
  // Resumed, a point ends as its run left alone.
  ASSERT_EQ(run_packsim("run " + kScenario + " --set particles.count=300 --set seed=2 --out " + dir.file("alone")).exit_status, 0);
  EXPECT_EQ(read_text(out + "/points/0001/packing.dump"), read_text(dir.file("alone/packing.dump")));
}

TEST(Interrupt, ASweepStoppedWithCtrlCResumesEveryPointAndRerunsNoneThatFinished) {
  TempDir dir;
  const std::string out = dir.file("c");
  // Three points, two at a time: the first two are stopped mid-run, the third never starts.
  const std::vector<std::string> args = {"sweep", kScenario, "--seeds", "3", "--set", "particles.count=300", "--jobs", "2",
                                         "--out", out};
  const pid_t sweep = start_packsim(args);
  ASSERT_TRUE(wait_for_lines(out + "/points/0000/timeseries.csv", 3));
  ASSERT_TRUE(wait_for_lines(out + "/points/0001/timeseries.csv", 3));
  kill(sweep, SIGINT);
  EXPECT_EQ(wait_status(sweep), 130);
  for (const char* p : {"0000", "0001"}) {
    EXPECT_EQ(summary_of(out + "/points/" + p)["status"], "interrupted") << p;
    EXPECT_TRUE(file_exists(out + "/points/" + std::string(p) + "/checkpoint.txt")) << p;
  }
  EXPECT_FALSE(file_exists(out + "/points/0002/summary.json"));
  const CommandResult again = run_packsim("sweep " + kScenario + " --seeds 3 --set particles.count=300 --jobs 2 --out " + out);
  ASSERT_EQ(again.exit_status, 0) << again.output;
  const auto rows = csv_rows(read_text(out + "/table.csv"));
  ASSERT_EQ(rows.size(), 4u);
  for (size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(rows[i][2], "settled") << i;
  // Run a third time: nothing is run again.
  const CommandResult third = run_packsim("sweep " + kScenario + " --seeds 3 --set particles.count=300 --jobs 2 --out " + out);
  EXPECT_NE(third.output.find("3 point(s) already finished, not run again"), std::string::npos) << third.output;
}

TEST(FullDisk, AWriteThatFailsEndsTheRunSayingSoAndKeepsWhatWasWritten) {
  TempDir dir;
  const std::string out = dir.file("r");
  // 40 KiB per file: the time series (about 60 bytes a row) fills it within the run.
  const std::string command = "sh -c 'ulimit -f 40; exec " + std::string(PACKSIM_BIN) + " run " + kScenario +
                              " --set particles.count=300 --out " + out + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  char buffer[4096];
  for (size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
  const int status = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 1) << output;
  EXPECT_NE(output.find("cannot write '" + out + "/timeseries.csv'"), std::string::npos) << output;
  EXPECT_TRUE(file_exists(out + "/scenario.resolved.toml"));
  const std::string rows = read_text(out + "/timeseries.csv");
  EXPECT_EQ(rows.rfind("t_s,", 0), 0u);
}

TEST(BadOutput, AnUnusableFolderIsBadInputBeforeAnythingRuns) {
  TempDir dir;
  write_text(dir.file("file"), "x");
  for (const std::string& out : {std::string("/proc/packsim-run"), dir.file("file/run")}) {
    const CommandResult r = run_packsim("run " + kScenario + " --set particles.count=3 --out " + out);
    EXPECT_EQ(r.exit_status, 2) << r.output;
    EXPECT_NE(r.output.find("cannot create '" + out + "'"), std::string::npos) << r.output;
  }
  ASSERT_EQ(run_packsim("run " + kScenario + " --set particles.count=3 --out " + dir.file("ok")).exit_status, 0);
  const CommandResult json = run_packsim("analyze " + dir.file("ok/packing.dump") + " --scenario " + kScenario +
                                         " --json " + dir.file("missing/a.json"));
  EXPECT_EQ(json.exit_status, 2) << json.output;
  EXPECT_NE(json.output.find("folder '" + dir.file("missing") + "' does not exist"), std::string::npos) << json.output;
  EXPECT_EQ(json.output.find("\"interior_fcc_fraction\""), std::string::npos) << "it printed before failing";
}

TEST(Validate, SaysWhatARunWillCostAndWarnsOfALongOne) {
  const CommandResult quick = run_packsim("validate " + kScenario);
  ASSERT_EQ(quick.exit_status, 0) << quick.output;
  EXPECT_NE(quick.output.find("cost: at most 139500 steps"), std::string::npos) << quick.output;
  EXPECT_EQ(quick.output.find("warning"), std::string::npos) << quick.output;
  // 10^6 s simulated with the walls shaking: every step is taken, with the whole bed awake.
  const CommandResult long_run = run_packsim("validate " + kScenario + " --set stop.time=1e6 --set vibration.amplitude=0.001");
  ASSERT_EQ(long_run.exit_status, 0) << long_run.output;
  EXPECT_NE(long_run.output.find("warning: this run is likely to take more than an hour"), std::string::npos)
      << long_run.output;
}

}  // namespace
}  // namespace packsim::test
