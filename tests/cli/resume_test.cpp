// packsim run --resume: a run killed with SIGKILL continues from its last checkpoint and
// ends byte for byte as the same run left alone (docs/performance.md, "Checkpoints").
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace packsim::test {
namespace {

// 60 spheres into the HSP with freezing, a checkpoint pass every 5 batches, each one written
// (interval 0), a trajectory frame every simulated second, and balanced spheres kicked: every
// kind of output and state a resume must continue.
const std::string kCheckpointed =
    "seed = 9\n"  // a seed whose balanced spheres are kicked (once) with the default devices
    "[container]\nkind = \"tetra1\"\nedge = 0.1\n"
    "[particles]\ncount = 60\ndiameter = 0.005\n"
    "[feed]\ninterval = 0.3\n"
    "[output]\ntrajectory_interval = 1.0\ncheckpoint_every = 5\ncheckpoint_interval = 0\n";

nlohmann::json read_json(const std::string& path) { return nlohmann::json::parse(read_text(path)); }

// Starts `packsim run SCENARIO --out OUT` and kills it hard a little after its first
// checkpoint, so that rows and frames written after the checkpoint exist and the resume must
// cut them back.
void kill_after_first_checkpoint(const std::string& scenario, const std::string& killed) {
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(PACKSIM_BIN, PACKSIM_BIN, "run", scenario.c_str(), "--out", killed.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 3000 && !file_exists(killed + "/checkpoint.txt"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed: nothing was tested";
  ASSERT_FALSE(file_exists(killed + "/summary.json"));
}

// Runs `scenario` whole into DIR/whole, and again into DIR/killed killed after its first
// checkpoint and resumed; the `files` of the two must be byte-identical.
void expect_resumed_run_as_whole(const TempDir& dir, const std::string& scenario, const std::vector<std::string>& files) {
  write_text(dir.file("s.toml"), scenario);
  const CommandResult whole = run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("whole"));
  ASSERT_EQ(whole.exit_status, 0) << whole.output;
  EXPECT_FALSE(file_exists(dir.file("whole/checkpoint.txt"))) << "a finished run keeps no checkpoint";
  const std::string killed = dir.file("killed");
  kill_after_first_checkpoint(dir.file("s.toml"), killed);
  if (::testing::Test::HasFatalFailure()) return;
  const CommandResult resumed = run_packsim("run --resume " + killed);
  ASSERT_EQ(resumed.exit_status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resuming"), std::string::npos);
  for (const std::string& file : files) {
    EXPECT_EQ(read_text(killed + "/" + file), read_text(dir.file("whole/") + file)) << file << " differs";
  }
}

TEST(Resume, KilledRunEndsExactlyAsTheUninterruptedOne) {
  TempDir dir;
  expect_resumed_run_as_whole(dir, kCheckpointed, {"packing.dump", "timeseries.csv", "trajectory.dump", "scenario.resolved.toml"});
  if (HasFatalFailure()) return;
  const std::string killed = dir.file("killed");
  const nlohmann::json a = read_json(dir.file("whole/summary.json")), b = read_json(killed + "/summary.json");
  EXPECT_EQ(a["analysis"], b["analysis"]);
  EXPECT_EQ(a["steps"], b["steps"]);
  EXPECT_EQ(a["solver_rows"], b["solver_rows"]);
  EXPECT_EQ(a["freezes"], b["freezes"]);
  EXPECT_EQ(a["balanced_holds"], b["balanced_holds"]);
  EXPECT_EQ(a["balance_kicks"], b["balance_kicks"]);
  EXPECT_GT(a["balance_kicks"].get<int>(), 0) << "no sphere was kicked: the kicks' checkpoint state was not tested";
}

TEST(Resume, KilledDiceRunEndsWithTheSameAlignmentHistory) {
  // Dice log their alignment every batch (alignment.csv, dice_alignment.csv, healing.csv):
  // the resume cuts those back to the checkpoint as well and replays their events.
  TempDir dir;
  expect_resumed_run_as_whole(dir,
                              "seed = 3\n"
                              "[container]\nkind = \"corner\"\nedge = 0.15\n"
                              "[particles]\nshape = \"cube\"\ncount = 16\nedge = 0.016\nrounding = 0.0016\n"
                              "[feed]\ninterval = 0.5\nspeed = 1.0\nspin = 20.0\n"
                              "[solver]\ntimestep = 0.0005\niterations = 20\n"
                              "[output]\ncheckpoint_every = 4\ncheckpoint_interval = 0\n",
                              {"packing.dump", "timeseries.csv", "alignment.csv", "dice_alignment.csv", "healing.csv"});
  if (HasFatalFailure()) return;
  const std::string killed = dir.file("killed");
  EXPECT_EQ(read_json(dir.file("whole/summary.json"))["alignment_over_time"],
            read_json(killed + "/summary.json")["alignment_over_time"]);
}

TEST(Resume, KilledShakenRunEndsExactlyAsTheUninterruptedOne) {
  // The walls of a vibrated container are placed where the clock says on resume, both while
  // they still shake (stop 5 s) and after they stopped and the bodies may sleep (stop 0.2 s,
  // before the first checkpoint at 0.5 s).
  for (const char* stop : {"5.0", "0.2"}) {
    TempDir dir;
    const std::string scenario = std::string("seed = 5\n"
                                             "[container]\nkind = \"tetra1\"\nedge = 0.06\n"
                                             "[particles]\ncount = 40\ndiameter = 0.005\n"
                                             "[feed]\ninterval = 0.1\n"
                                             "[output]\ncheckpoint_every = 5\ncheckpoint_interval = 0\n"
                                             "[vibration]\namplitude = 0.001\nfrequency = 30\nstop = ") +
                                 stop + "\n";
    SCOPED_TRACE(std::string("stop ") + stop);
    expect_resumed_run_as_whole(dir, scenario, {"packing.dump", "timeseries.csv"});
    if (HasFatalFailure()) return;
  }
}

TEST(Resume, RefusesWhatItCannotContinue) {
  TempDir dir;
  write_text(dir.file("s.toml"), kCheckpointed);
  ASSERT_EQ(run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("done")).exit_status, 0);
  const CommandResult finished = run_packsim("run --resume " + dir.file("done"));
  EXPECT_EQ(finished.exit_status, 2);
  EXPECT_NE(finished.output.find("finished run"), std::string::npos) << finished.output;

  const CommandResult nothing = run_packsim("run --resume " + dir.path());
  EXPECT_EQ(nothing.exit_status, 2) << nothing.output;

  // A checkpoint of an older format is refused with its reason, not misread.
  std::filesystem::create_directory(dir.file("old"));
  std::filesystem::copy_file(dir.file("done") + "/scenario.resolved.toml", dir.file("old") + "/scenario.resolved.toml");
  write_text(dir.file("old") + "/checkpoint.txt", "packsim-checkpoint 1\nprogram 0.1.0\n");
  const CommandResult old_format = run_packsim("run --resume " + dir.file("old"));
  EXPECT_EQ(old_format.exit_status, 2) << old_format.output;
  EXPECT_NE(old_format.output.find("checkpoint format 1, but this packsim reads format 2"), std::string::npos)
      << old_format.output;

  const CommandResult with_set = run_packsim("run --resume " + dir.file("done") + " --set seed=2");
  EXPECT_EQ(with_set.exit_status, 2) << with_set.output;
  const CommandResult neither = run_packsim("run");
  EXPECT_EQ(neither.exit_status, 2) << neither.output;
}

}  // namespace
}  // namespace packsim::test
