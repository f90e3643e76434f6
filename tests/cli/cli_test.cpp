// The packsim program as a user meets it: commands, --set, bad input, run directories,
// interrupts, precision hand-off.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "geometry/hsp_lattice.h"
#include "io/lammps_dump.h"
#include "support/test_support.h"

namespace packsim::test {
namespace {

const std::string kSmall =
    "seed = 3\n"
    "[container]\nkind = \"tetra1\"\nedge = 0.06\n"
    "[particles]\ncount = 4\ndiameter = 0.005\n"
    "[feed]\ninterval = 0.5\n";

nlohmann::json read_json(const std::string& path) { return nlohmann::json::parse(read_text(path)); }

TEST(Cli, HelpNamesEveryCommandAndOption) {
  const CommandResult top = run_packsim("--help");
  EXPECT_EQ(top.exit_status, 0);
  EXPECT_NE(top.output.find("run"), std::string::npos);
  EXPECT_NE(top.output.find("validate"), std::string::npos);
  const CommandResult run = run_packsim("run --help");
  EXPECT_EQ(run.exit_status, 0);
  for (const char* option : {"--out", "--set", "--force"}) {
    EXPECT_NE(run.output.find(option), std::string::npos) << option;
  }
}

TEST(Cli, UnknownCommandIsBadInput) { EXPECT_EQ(run_packsim("frobnicate").exit_status, 2); }

TEST(Cli, ValidateChecksWithoutWriting) {
  TempDir dir;
  write_text(dir.file("s.toml"), kSmall);
  const CommandResult r = run_packsim("validate " + dir.file("s.toml"));
  EXPECT_EQ(r.exit_status, 0) << r.output;
  EXPECT_NE(r.output.find("ok"), std::string::npos);
  EXPECT_FALSE(file_exists(dir.file("runs")));
}

TEST(Cli, RunWritesTheRunDirectory) {
  TempDir dir;
  write_text(dir.file("s.toml"), kSmall);
  const CommandResult r = run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("out"));
  ASSERT_EQ(r.exit_status, 0) << r.output;
  EXPECT_NE(r.output.find("placed 4 of 4"), std::string::npos) << r.output;
  for (const char* f : {"scenario.resolved.toml", "packing.dump", "timeseries.csv", "summary.json"}) {
    EXPECT_TRUE(file_exists(dir.file(std::string("out/") + f))) << f;
  }
  const nlohmann::json s = read_json(dir.file("out/summary.json"));
  for (const char* key : {"particles", "wall_seconds", "simulated_seconds", "steps", "skipped_seconds",
                          "bullet_precision", "seed", "scenario", "version", "bullet_version", "settings",
                          "status", "exit_status"}) {
    EXPECT_TRUE(s.contains(key)) << key;
  }
  EXPECT_EQ(s["particles"], 4);
  EXPECT_EQ(s["bullet_precision"], "float");
  EXPECT_EQ(s["status"], "settled");
  EXPECT_EQ(s["settings"]["particles"]["count"], 4);
  std::ifstream dump(dir.file("out/packing.dump"));
  const auto frames = read_lammps_dump(dump, "packing.dump");
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].snapshot.particles.size(), 4u);
  // The header starts with exactly the columns other tools rely on; the analysis labels follow.
  EXPECT_NE(read_text(dir.file("out/packing.dump"))
                .find("ITEM: ATOMS id type x y z quatw quati quatj quatk radius shapex shapey shapez structure "),
            std::string::npos);
  EXPECT_EQ(frames[0].extra.count("structure"), 1u);
  EXPECT_TRUE(s.contains("analysis"));
  EXPECT_EQ(s["analysis"]["particles"], 4);
}

TEST(Cli, ResolvedScenarioReproducesTheRun) {
  TempDir dir;
  write_text(dir.file("s.toml"), kSmall);
  ASSERT_EQ(run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("a")).exit_status, 0);
  ASSERT_EQ(run_packsim("run " + dir.file("a/scenario.resolved.toml") + " --out " + dir.file("b")).exit_status, 0);
  EXPECT_EQ(read_text(dir.file("a/packing.dump")), read_text(dir.file("b/packing.dump")));
}

TEST(Cli, SetOverridesAnyKey) {
  TempDir dir;
  write_text(dir.file("s.toml"), kSmall);
  const CommandResult r = run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("out") +
                                      " --set feed.batch=2 --set seed=7 --set particles.count=6");
  ASSERT_EQ(r.exit_status, 0) << r.output;
  const nlohmann::json s = read_json(dir.file("out/summary.json"));
  EXPECT_EQ(s["seed"], 7);
  EXPECT_EQ(s["particles"], 6);
  EXPECT_EQ(s["batches"], 3);
  EXPECT_EQ(s["settings"]["feed"]["batch"], 2);
}

TEST(Cli, ExistingOutputNeedsForceAndForceSparesForeignFolders) {
  TempDir dir;
  write_text(dir.file("s.toml"), kSmall);
  const std::string run = "run " + dir.file("s.toml") + " --out " + dir.file("out");
  ASSERT_EQ(run_packsim(run).exit_status, 0);
  const std::string before = read_text(dir.file("out/packing.dump"));
  const CommandResult again = run_packsim(run);
  EXPECT_EQ(again.exit_status, 2);
  EXPECT_NE(again.output.find("--force"), std::string::npos) << again.output;
  EXPECT_EQ(read_text(dir.file("out/packing.dump")), before);
  EXPECT_EQ(run_packsim(run + " --force").exit_status, 0);

  // A folder packsim did not write is never deleted.
  std::filesystem::create_directory(dir.file("mine"));
  write_text(dir.file("mine/thesis.tex"), "precious");
  const CommandResult foreign = run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("mine") + " --force");
  EXPECT_EQ(foreign.exit_status, 2);
  EXPECT_EQ(read_text(dir.file("mine/thesis.tex")), "precious");
}

TEST(Cli, DoublePrecisionIsHandedToTheDoubleBuild) {
  TempDir dir;
  write_text(dir.file("s.toml"), kSmall);
  const CommandResult r =
      run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("out") + " --set solver.precision=double");
  ASSERT_EQ(r.exit_status, 0) << r.output;
  EXPECT_EQ(read_json(dir.file("out/summary.json"))["bullet_precision"], "double");
}

TEST(Cli, InterruptLeavesAConsistentDump) {
  TempDir dir;
  // Awake bodies and many of them: a run that lasts long enough to be interrupted.
  write_text(dir.file("s.toml"), kSmall);
  const std::string out = dir.file("out");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(PACKSIM_BIN, PACKSIM_BIN, "run", dir.file("s.toml").c_str(), "--out", out.c_str(), "--set",
          "particles.count=200", "--set", "solver.sleeping=false", "--set", "feed.interval=0.05",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the run is under way (its time series has rows), then press Ctrl-C.
  for (int i = 0; i < 200; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (file_exists(out + "/timeseries.csv") && read_text(out + "/timeseries.csv").size() > 400) break;
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const nlohmann::json s = read_json(out + "/summary.json");
  EXPECT_EQ(s["status"], "interrupted");
  std::ifstream dump(out + "/packing.dump");
  const auto frames = read_lammps_dump(dump, "packing.dump");
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(int(frames[0].snapshot.particles.size()), s["particles"].get<int>());
  EXPECT_LT(s["particles"].get<int>(), 200);
  EXPECT_FALSE(file_exists(out + "/packing.dump.partial"));
}

// Bad input: one clear message with file:line:column and the key, exit 2, nothing written.
struct BadInput {
  std::string name;
  std::string scenario;
  std::string where;  // expected "file:line:col" suffix, or "" when there is no position
  std::string key;
  std::string says;
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, ClearMessageExitTwoNothingWritten) {
  const BadInput& c = GetParam();
  TempDir dir;
  write_text(dir.file("bad.toml"), c.scenario);
  write_text(dir.file("garbage.stl"), "this is not a mesh\n\x01\x02\x03");
  // An open tetrahedron: three of its four faces.
  write_text(dir.file("open.stl"),
             "solid open\n"
             "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
             "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
             "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
             "endsolid open\n");
  const CommandResult r = run_packsim("run " + dir.file("bad.toml") + " --out " + dir.file("out"));
  EXPECT_EQ(r.exit_status, 2) << r.output;
  if (!c.where.empty()) {
    EXPECT_NE(r.output.find("bad.toml:" + c.where), std::string::npos) << r.output;
  }
  EXPECT_NE(r.output.find(c.key), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(c.says), std::string::npos) << r.output;
  EXPECT_FALSE(file_exists(dir.file("out"))) << "a bad run must write nothing";
}

const std::string kBase = "[container]\nkind = \"tetra1\"\nedge = 0.06\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, BadInputTest,
    ::testing::Values(
        BadInput{"syntax", "seed = = 1\n", "1:", "", "error"},
        BadInput{"unknown_key", kBase + "[feed]\nbach = 2\n", "5:1", "feed.bach", "feed.batch"},
        BadInput{"wrong_type", kBase + "[feed]\nbatch = \"five\"\n", "5:9", "feed.batch", "integer"},
        BadInput{"negative_size", kBase + "[particles]\ndiameter = -0.005\n", "5:12", "particles.diameter", "-0.005"},
        BadInput{"zero_size", kBase + "[particles]\ndiameter = 0\n", "5:12", "particles.diameter", "> 0"},
        BadInput{"particle_larger_than_container", "[container]\nedge = 0.01\n[particles]\ndiameter = 0.02\n",
                 "4:12", "particles.diameter", "does not fit"},
        BadInput{"batch_does_not_fit", kBase + "[feed]\nbatch = 500\n", "5:9", "feed.batch", "cross-section"},
        BadInput{"mesh_missing", "[container]\nkind = \"mesh\"\nfile = \"nope.stl\"\n", "3:8", "container.file",
                 "does not exist"},
        BadInput{"mesh_unreadable", "[container]\nkind = \"mesh\"\nfile = \"garbage.stl\"\n", "3:8",
                 "container.file", "garbage.stl"},
        BadInput{"mesh_not_closed", "[container]\nkind = \"mesh\"\nfile = \"open.stl\"\n", "3:8", "container.file",
                 "not closed"},
        BadInput{"flat_hull", "[container]\nkind = \"hull\"\nvertices = [[0,0,0],[1,0,0],[0,1,0],[1,1,0]]\n", "3:12",
                 "container.vertices", "volume"},
        BadInput{"nan", kBase + "[feed]\ninterval = nan\n", "5:12", "feed.interval", "finite"},
        // Well formed but meaningless (scenarios/README.md, "Settings that mean nothing").
        BadInput{"more_than_fit", kBase + "[particles]\ncount = 1000\n", "5:9", "particles.count",
                 "the particles that fit below the rim at the densest packing"},
        BadInput{"step_longer_than_the_feed", kBase + "[solver]\ntimestep = 0.004\n[feed]\ninterval = 0.003\n", "5:12",
                 "solver.timestep", "must be <= feed.interval = 0.003 s"},
        BadInput{"shaking_wider_than_the_container", kBase + "[vibration]\namplitude = 0.2\nfrequency = 0.5\n", "5:13",
                 "vibration.amplitude", "the container's largest extent"},
        BadInput{"steps_past_a_century", kBase + "[solver]\ntimestep = 1e-12\n", "5:12", "stop.time",
                 "1e12 steps of solver.timestep = 1e-12 s"},
        BadInput{"count_near_int_max", kBase + "[particles]\ncount = 2147483000\n[feed]\nbatch = 2\n", "5:9",
                 "particles.count", "must be in [1, 100000000]"}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

TEST(Cli, BadOverrideIsBadInput) {
  TempDir dir;
  write_text(dir.file("s.toml"), kSmall);
  const CommandResult r = run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("out") + " --set feed.bach=3");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.output.find("--set feed.bach=3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("feed.batch"), std::string::npos) << r.output;
  EXPECT_FALSE(file_exists(dir.file("out")));
}

TEST(Cli, MissingScenarioFileIsBadInput) {
  TempDir dir;
  const CommandResult r = run_packsim("run " + dir.file("absent.toml") + " --out " + dir.file("out"));
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.output.find("absent.toml"), std::string::npos);
  EXPECT_FALSE(file_exists(dir.file("out")));
}

}  // namespace
}  // namespace packsim::test

namespace packsim::test {
namespace {

TEST(Cli, TrajectoryHasOneFramePerIntervalOfSimulatedTime) {
  TempDir dir;
  write_text(dir.file("s.toml"), kSmall + "[output]\ntrajectory_interval = 0.5\n");
  ASSERT_EQ(run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("out")).exit_status, 0);
  const nlohmann::json s = read_json(dir.file("out/summary.json"));
  std::ifstream in(dir.file("out/trajectory.dump"));
  const auto frames = read_lammps_dump(in, "trajectory.dump");
  const double t_end = s["simulated_seconds"].get<double>();
  // Frames at t = 0, 0.5, 1.0, ... up to the end of the run.
  EXPECT_EQ(int(frames.size()), int(std::floor(t_end / 0.5 + 1e-9)) + 1);
  // Feeding is one sphere per 0.5 s: frame k shows k + 1 spheres until all 4 are in.
  for (size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(frames[k].snapshot.particles.size(), std::min<size_t>(k + 1, 4)) << "frame " << k;
  }
}

TEST(Cli, TrajectoryStartsAtTrajectoryStart) {
  TempDir dir;
  write_text(dir.file("s.toml"), kSmall + "[output]\ntrajectory_interval = 0.5\ntrajectory_start = 1.0\n");
  ASSERT_EQ(run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("out")).exit_status, 0);
  const nlohmann::json s = read_json(dir.file("out/summary.json"));
  std::ifstream in(dir.file("out/trajectory.dump"));
  const auto frames = read_lammps_dump(in, "trajectory.dump");
  const double t_end = s["simulated_seconds"].get<double>();
  // Frames at t = 1.0, 1.5, ...: the first shows the 3 spheres fed at 0, 0.5 and 1.0 s.
  ASSERT_EQ(int(frames.size()), int(std::floor((t_end - 1.0) / 0.5 + 1e-9)) + 1);
  for (size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(frames[k].snapshot.particles.size(), std::min<size_t>(k + 3, 4)) << "frame " << k;
  }
}

TEST(Cli, MixedMaterialsAreDrawnByFraction) {
  TempDir dir;
  write_text(dir.file("s.toml"),
             "seed = 5\n[container]\nkind = \"box\"\nsize = [0.05, 0.05, 0.05]\n"
             "[particles]\ncount = 40\ndiameter = 0.005\n[feed]\nbatch = 10\ninterval = 0.2\n"
             "[materials.glass]\nfraction = 3\n[materials.steel]\ndensity = 7800\nfriction = 0.1\nfraction = 1\n");
  ASSERT_EQ(run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("out")).exit_status, 0);
  std::ifstream in(dir.file("out/packing.dump"));
  const auto frames = read_lammps_dump(in, "packing.dump");
  int glass = 0, steel = 0;
  for (const auto& p : frames[0].snapshot.particles) (p.type == 1 ? glass : steel) += 1;
  EXPECT_EQ(glass + steel, 40);
  // Binomial(40, 3/4): mean 30, sd 2.7; 4 sd either way.
  EXPECT_GT(glass, 19);
  EXPECT_LT(glass, 40);
  EXPECT_GT(steel, 0);
  const nlohmann::json s = read_json(dir.file("out/summary.json"));
  EXPECT_EQ(s["types"][0]["material"], "glass");
  EXPECT_EQ(s["types"][1]["material"], "steel");
}

TEST(Cli, MeshContainerHoldsSpheresLikeTheConvexOne) {
  TempDir dir;
  // assets/hsp.stl is Table 1 No. 1 with a = 0.15 m.
  write_text(dir.file("s.toml"), "[container]\nkind = \"mesh\"\nfile = \"" + std::string(PACKSIM_SOURCE_DIR) +
                                     "/assets/hsp.stl\"\n[particles]\ncount = 1\ndiameter = 0.005\n");
  ASSERT_EQ(run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("out")).exit_status, 0);
  std::ifstream in(dir.file("out/packing.dump"));
  const auto p = read_lammps_dump(in, "packing.dump")[0].snapshot.particles.at(0).position_m;
  // The apex node of paper Appendix 3: touching all three walls at ((R/sqrt2, -R/sqrt2, (1+sqrt3)R).
  const double r = 0.0025;
  const Eigen::Vector3d apex(r / std::sqrt(2.0), -r / std::sqrt(2.0), (1 + std::sqrt(3.0)) * r);
  EXPECT_LT((p - apex).norm(), 0.05 * 2 * r);
}

}  // namespace
}  // namespace packsim::test

namespace packsim::test {
namespace {

const std::string kDumpHeader =
    "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%N%\nITEM: BOX BOUNDS ff ff ff\n-0.1 0.1\n-0.1 0.1\n0 0.2\n";

std::string dump_with(const std::string& count, const std::string& columns_and_rows) {
  std::string h = kDumpHeader;
  h.replace(h.find("%N%"), 3, count);
  return h + columns_and_rows;
}

TEST(CliAnalyze, PrintsTheAnalysisObjectOfARun) {
  TempDir dir;
  write_text(dir.file("s.toml"), kSmall);
  ASSERT_EQ(run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("out")).exit_status, 0);
  const CommandResult r = run_packsim("analyze " + dir.file("out/packing.dump") + " --scenario " + dir.file("s.toml") +
                                      " --json " + dir.file("a.json") + " --dump " + dir.file("labelled.dump"));
  ASSERT_EQ(r.exit_status, 0) << r.output;
  const nlohmann::json printed = nlohmann::json::parse(r.output);
  const nlohmann::json in_summary = read_json(dir.file("out/summary.json"))["analysis"];
  EXPECT_EQ(printed, in_summary);  // the same object, the same numbers
  EXPECT_EQ(read_json(dir.file("a.json")), printed);
  std::ifstream labelled(dir.file("labelled.dump"));
  EXPECT_EQ(read_lammps_dump(labelled, "labelled.dump")[0].extra.count("structure"), 1u);
  // An existing output is not overwritten without --force.
  EXPECT_EQ(run_packsim("analyze " + dir.file("out/packing.dump") + " --scenario " + dir.file("s.toml") + " --json " +
                        dir.file("a.json"))
                .exit_status,
            2);
}

struct BadDump {
  std::string name;
  std::string dump;
  std::string says;
};

void PrintTo(const BadDump& c, std::ostream* os) { *os << c.name; }

class BadDumpTest : public ::testing::TestWithParam<BadDump> {};

TEST_P(BadDumpTest, ClearErrorExitTwo) {
  TempDir dir;
  write_text(dir.file("s.toml"), kSmall);
  write_text(dir.file("bad.dump"), GetParam().dump);
  const CommandResult r = run_packsim("analyze " + dir.file("bad.dump") + " --scenario " + dir.file("s.toml"));
  EXPECT_EQ(r.exit_status, 2) << r.output;
  EXPECT_NE(r.output.find("bad.dump"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(GetParam().says), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadDumpTest,
    ::testing::Values(BadDump{"missing_column", dump_with("1", "ITEM: ATOMS id type x y\n1 1 0 0\n"), "missing column 'z'"},
                      BadDump{"nan", dump_with("1", "ITEM: ATOMS id type x y z radius\n1 1 0 0 nan 0.0025\n"),
                              "not finite"},
                      BadDump{"zero_particles", dump_with("0", "ITEM: ATOMS id type x y z radius\n"), "zero particles"},
                      BadDump{"short_row", dump_with("2", "ITEM: ATOMS id type x y z radius\n1 1 0 0 0.01 0.0025\n"),
                              "unexpected end of file"},
                      BadDump{"not_a_dump", "hello\n", "ITEM: TIMESTEP"}),
    [](const ::testing::TestParamInfo<BadDump>& info) { return info.param.name; });

// A crystal of 5 HSP layers as a dump; with a hole, the third node of layer 3 is left out
// (nodes are by layer: 1, 3, 6, ...) and *hole_m is where it was.
std::string crystal_dump(Eigen::Vector3d* hole_m = nullptr) {
  const int hole = 1 + 3 + 2;
  Snapshot s;
  const std::vector<LatticeNode> nodes = hsp_fcc_nodes(0.005, 5);
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (hole_m && int(i) == hole) {
      *hole_m = nodes[i].position_m;
      continue;
    }
    ParticleRecord p;
    p.id = int(i) + 1;
    p.position_m = nodes[i].position_m;
    p.radius_m = 0.0025;
    s.particles.push_back(p);
  }
  std::ostringstream out;
  write_lammps_frame(out, s);
  return out.str();
}

// The fields of the one data row of a CSV text, after checking its header; empty (with a
// failure) when there is not exactly one row.
std::vector<std::string> only_csv_row(const std::string& text, const std::string& expected_header) {
  std::istringstream csv(text);
  std::string header, row, extra;
  std::getline(csv, header);
  EXPECT_EQ(header, expected_header);
  if (!std::getline(csv, row) || std::getline(csv, extra)) {
    ADD_FAILURE() << "expected exactly one row:\n" << text;
    return {};
  }
  std::vector<std::string> fields;
  std::stringstream split(row);
  for (std::string f; std::getline(split, f, ',');) fields.push_back(f);
  return fields;
}

TEST(CliAnalyze, VacanciesListsEachHoleOnceAndRefusesWhatItCannotDo) {
  TempDir dir;
  write_text(dir.file("s.toml"), kSmall);
  Eigen::Vector3d hole_m;
  write_text(dir.file("holed.dump"), crystal_dump(&hole_m));
  const std::string analyze = "analyze " + dir.file("holed.dump") + " --scenario " + dir.file("s.toml");
  const CommandResult r = run_packsim(analyze + " --vacancies " + dir.file("v.csv"));
  ASSERT_EQ(r.exit_status, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(r.output)["vacancies"], 1);
  const std::vector<std::string> fields =
      only_csv_row(read_text(dir.file("v.csv")),
                   "node,layer,x_m,y_m,z_m,covering_ids,nearest_id,nearest_distance_d,shell_ids");
  ASSERT_EQ(fields.size(), 9u);
  EXPECT_EQ(fields[1], "3");
  const Eigen::Vector3d node_m(std::stod(fields[2]), std::stod(fields[3]), std::stod(fields[4]));
  EXPECT_LT((node_m - hole_m).norm(), 1e-9);
  EXPECT_NEAR(std::stod(fields[7]), 1.0, 1e-6);  // the nearest spheres are its neighbours, at 1 d
  // An existing file is kept without --force, and replaced with it.
  const std::string before = read_text(dir.file("v.csv"));
  write_text(dir.file("v.csv"), "mine\n");
  EXPECT_EQ(run_packsim(analyze + " --vacancies " + dir.file("v.csv")).exit_status, 2);
  EXPECT_EQ(read_text(dir.file("v.csv")), "mine\n");
  EXPECT_EQ(run_packsim(analyze + " --vacancies " + dir.file("v.csv") + " --force").exit_status, 0);
  EXPECT_EQ(read_text(dir.file("v.csv")), before);
  // A box has no ideal lattice: one clear message, exit 2, nothing written.
  const CommandResult box = run_packsim(analyze + " --set container.kind=box --set container.size=[0.06,0.06,0.06]" +
                                        " --vacancies " + dir.file("box.csv"));
  EXPECT_EQ(box.exit_status, 2) << box.output;
  EXPECT_NE(box.output.find("no ideal lattice"), std::string::npos) << box.output;
  EXPECT_FALSE(file_exists(dir.file("box.csv")));
}

TEST(CliAnalyze, FrameChoosesWhichFrameOfADumpIsAnalysed) {
  // A trajectory whose frame 0 is the whole crystal and frame 1 the crystal with a hole.
  TempDir dir;
  write_text(dir.file("s.toml"), kSmall);
  Eigen::Vector3d hole_m;
  write_text(dir.file("trajectory.dump"), crystal_dump() + crystal_dump(&hole_m));
  const std::string analyze = "analyze " + dir.file("trajectory.dump") + " --scenario " + dir.file("s.toml");
  auto vacancies = [&](const std::string& extra) {
    const CommandResult r = run_packsim(analyze + extra);
    EXPECT_EQ(r.exit_status, 0) << r.output;
    return nlohmann::json::parse(r.output)["vacancies"].get<int>();
  };
  EXPECT_EQ(vacancies(""), 1);  // the last frame by default
  EXPECT_EQ(vacancies(" --frame 1"), 1);
  EXPECT_EQ(vacancies(" --frame 0"), 0);
  const CommandResult beyond = run_packsim(analyze + " --frame 2");
  EXPECT_EQ(beyond.exit_status, 2);
  EXPECT_NE(beyond.output.find("has 2 frames, numbered 0 to 1"), std::string::npos) << beyond.output;
}

TEST(CliAnalyze, MovesListsASphereThatChangedNodesBetweenFrames) {
  // Frame 0: the 5-layer crystal with node 6 (layer 3) empty; frame 1: the sphere of a
  // neighbouring node of layer 3, covered by layer 4, has moved into it.
  TempDir dir;
  write_text(dir.file("s.toml"), kSmall);
  const std::vector<LatticeNode> nodes = hsp_fcc_nodes(0.005, 5);
  const int hole = 1 + 3 + 2;
  int neighbour = -1;
  for (size_t i = 0; i < nodes.size() && neighbour < 0; ++i) {
    if (nodes[i].layer == 3 && std::abs((nodes[i].position_m - nodes[hole].position_m).norm() - 0.005) < 1e-9) {
      neighbour = int(i);
    }
  }
  ASSERT_GE(neighbour, 0);
  std::string trajectory;
  for (int frame = 0; frame < 2; ++frame) {
    Snapshot s;
    s.step = 1000 * frame;
    for (size_t i = 0; i < nodes.size(); ++i) {
      if (int(i) == hole) continue;
      ParticleRecord p;
      p.id = int(i) + 1;
      p.position_m = frame == 1 && int(i) == neighbour ? nodes[hole].position_m : nodes[i].position_m;
      p.radius_m = 0.0025;
      s.particles.push_back(p);
    }
    std::ostringstream out;
    write_lammps_frame(out, s);
    trajectory += out.str();
  }
  write_text(dir.file("trajectory.dump"), trajectory);
  const std::string analyze = "analyze " + dir.file("trajectory.dump") + " --scenario " + dir.file("s.toml");
  const CommandResult r = run_packsim(analyze + " --moves " + dir.file("moves.csv"));
  ASSERT_EQ(r.exit_status, 0) << r.output;
  const std::vector<std::string> f =
      only_csv_row(read_text(dir.file("moves.csv")),
                   "frame,step,id,from_node,from_layer,to_node,to_layer,covered,refilled_frame,refilled_id");
  ASSERT_EQ(f.size(), 10u);
  // Node numbers are the ideal lattice's (by layer, then x, then y), not the generator's.
  EXPECT_EQ(std::vector<std::string>({f[0], f[1], f[2], f[4], f[6], f[7], f[8], f[9]}),
            std::vector<std::string>({"1", "1000", std::to_string(neighbour + 1), "3", "3",
                                      "4",  // an interior node of layer 3 has 4 spheres above it
                                      "-1", "0"}));
  EXPECT_NE(f[3], f[5]);
  // As for --vacancies: no overwrite without --force, and a box has no lattice to move on.
  write_text(dir.file("moves.csv"), "mine\n");
  EXPECT_EQ(run_packsim(analyze + " --moves " + dir.file("moves.csv")).exit_status, 2);
  EXPECT_EQ(read_text(dir.file("moves.csv")), "mine\n");
  const CommandResult box = run_packsim(analyze + " --set container.kind=box --set container.size=[0.06,0.06,0.06]" +
                                        " --moves " + dir.file("box.csv"));
  EXPECT_EQ(box.exit_status, 2) << box.output;
  EXPECT_NE(box.output.find("no ideal lattice"), std::string::npos) << box.output;
  EXPECT_FALSE(file_exists(dir.file("box.csv")));
}

TEST(CliAnalyze, MissingDumpIsBadInput) {
  TempDir dir;
  write_text(dir.file("s.toml"), kSmall);
  const CommandResult r = run_packsim("analyze " + dir.file("none.dump") + " --scenario " + dir.file("s.toml"));
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.output.find("none.dump"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace packsim::test

namespace packsim::test {
namespace {

// Every example scenario is valid (the long ones run in full only as benchmarks).
TEST(Cli, EveryExampleScenarioValidates) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(PACKSIM_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".toml") continue;
    const CommandResult r = run_packsim("validate " + entry.path().string());
    EXPECT_EQ(r.exit_status, 0) << entry.path() << "\n" << r.output;
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

}  // namespace
}  // namespace packsim::test
