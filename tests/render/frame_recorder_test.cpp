// The [render] section of a scenario: frames during packsim run, the movie, and no OpenGL
// without it.
#include "render/gnuplot.h"
#include "render/frame_recorder.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "render/image.h"
#include "scenario/scenario_reader.h"
#include "support/test_support.h"

namespace packsim::render {
namespace {

using packsim::test::CommandResult;
using packsim::test::file_exists;
using packsim::test::run_packsim;
using packsim::test::TempDir;

const std::string kSmall =
    "seed = 3\n"
    "[container]\nkind = \"tetra1\"\nedge = 0.06\n"
    "[particles]\ncount = 3\ndiameter = 0.005\n"
    "[feed]\ninterval = 0.2\n";

int count_frames(const std::string& folder) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(folder)) n += e.path().extension() == ".png";
  return n;
}

TEST(FrameRecorder, RunWritesAFrameEveryIntervalAndTheFinalState) {
  TempDir dir;
  packsim::test::write_text(dir.file("s.toml"), kSmall + "[render]\ninterval = 0.1\nwidth = 160\nheight = 120\nview = \"top\"\n");
  const CommandResult r = run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("run"));
  ASSERT_EQ(r.exit_status, 0) << r.output;
  const std::string frames = dir.file("run/frames");
  ASSERT_TRUE(file_exists(frames + "/000000.png")) << r.output;
  int w = 0, h = 0;
  png_size(frames + "/000000.png", w, h);
  EXPECT_EQ(w, 160);
  EXPECT_EQ(h, 120);
  // Frames at t = 0, 0.1, ... up to the end, and the final state when it falls between.
  const std::string summary = packsim::test::read_text(dir.file("run/summary.json"));
  const std::size_t at = summary.find("\"simulated_seconds\"");
  ASSERT_NE(at, std::string::npos);
  const double simulated = std::stod(summary.substr(summary.find(':', at) + 1));
  const int expected = static_cast<int>(std::floor(simulated / 0.1 + 1e-9)) + 1;
  const int n = count_frames(frames);
  EXPECT_GE(n, expected);
  EXPECT_LE(n, expected + 1);
  EXPECT_NE(r.output.find("frames/ (" + std::to_string(n) + ")"), std::string::npos) << r.output;
  // The first frame shows the empty container, the last the settled spheres: they differ.
  char last[32];
  std::snprintf(last, sizeof last, "/%06d.png", n - 1);
  EXPECT_NE(packsim::test::read_text(frames + "/000000.png"), packsim::test::read_text(frames + last));
  if (!find_program("ffmpeg").empty()) {
    ASSERT_TRUE(file_exists(dir.file("run/movie.mp4"))) << r.output;
    const std::string mp4 = packsim::test::read_text(dir.file("run/movie.mp4"));
    ASSERT_GT(mp4.size(), 100u);
    EXPECT_EQ(mp4.substr(4, 4), "ftyp");  // an ISO media file
    EXPECT_NE(r.output.find("movie.mp4"), std::string::npos) << r.output;
  }
}

TEST(FrameRecorder, NoRenderSectionMeansNoRecorderAndNoFrames) {
  TempDir dir;
  packsim::test::write_text(dir.file("s.toml"), kSmall);
  const PreparedRun run = prepare_run(read_scenario(dir.file("s.toml")));
  EXPECT_EQ(make_frame_recorder(run, dir.file("run")), nullptr);  // so no OpenGL context
  const CommandResult r = run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("run"));
  ASSERT_EQ(r.exit_status, 0) << r.output;
  EXPECT_FALSE(file_exists(dir.file("run/frames")));
  EXPECT_EQ(r.output.find("frames/"), std::string::npos) << r.output;
}

struct BadRenderKey {
  const char* name;
  const char* section;  // the [render] table
  const char* says;
};
std::ostream& operator<<(std::ostream& os, const BadRenderKey& b) { return os << b.name; }
class BadRenderKeys : public testing::TestWithParam<BadRenderKey> {};

TEST_P(BadRenderKeys, StopTheRunBeforeAnythingIsWritten) {
  TempDir dir;
  packsim::test::write_text(dir.file("s.toml"), kSmall + GetParam().section);
  const CommandResult r = run_packsim("run " + dir.file("s.toml") + " --out " + dir.file("run"));
  EXPECT_EQ(r.exit_status, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().says), std::string::npos) << r.output;
  EXPECT_FALSE(file_exists(dir.file("run")));
}

INSTANTIATE_TEST_SUITE_P(
    Table, BadRenderKeys,
    testing::Values(
        BadRenderKey{"View", "[render]\ninterval = 1\nview = \"front\"\n",
                     "s.toml:12:8: error: render.view must be top, side, iso or az=DEG,el=DEG"},
        BadRenderKey{"Structure", "[render]\ninterval = 1\ncolor_by = \"structure\"\n",
                     "s.toml:12:12: error: render.color_by must be auto, type, height or none during a run"},
        BadRenderKey{"Interval", "[render]\ninterval = 0\n", "render.interval must be > 0 s (got 0)"},
        BadRenderKey{"Width", "[render]\ninterval = 1\nwidth = 5\n", "render.width must be in [16, 8192] px (got 5)"},
        BadRenderKey{"Supersample", "[render]\ninterval = 1\nsupersample = 8\n", "render.supersample must be in [1, 4]"},
        BadRenderKey{"Fps", "[render]\ninterval = 1\nfps = 0\n", "render.fps must be > 0 1/s (got 0)"}),
    [](const testing::TestParamInfo<BadRenderKey>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace packsim::render
