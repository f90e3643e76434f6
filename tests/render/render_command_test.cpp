// `packsim render` as a user meets it: files written, determinism, and bad input.
#include <gtest/gtest.h>

#include "render/image.h"
#include "render_fixtures.h"

namespace packsim::render {
namespace {

using packsim::test::CommandResult;
using packsim::test::file_exists;
using packsim::test::run_packsim;
using packsim::test::TempDir;

const char* kScenario =
    "[container]\nkind = \"tetra1\"\nedge = 0.06\n"
    "[particles]\ncount = 35\ndiameter = 0.005\n";

struct Files {
  TempDir dir;
  std::string dump, scenario;
  Files() {
    dump = test::write_dump(dir.file("packing.dump"), test::hsp_crystal(0.005, 5));
    scenario = dir.file("s.toml");
    packsim::test::write_text(scenario, kScenario);
  }
};

TEST(RenderCommand, WritesAPngOfTheAskedSizeAndSaysWhatItDrew) {
  Files f;
  const CommandResult r =
      run_packsim("render " + f.dump + " --scenario " + f.scenario + " --size 320x240 -o " + f.dir.file("a.png"));
  ASSERT_EQ(r.exit_status, 0) << r.output;
  int w = 0, h = 0;
  png_size(f.dir.file("a.png"), w, h);
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 240);
  EXPECT_NE(r.output.find("35 spheres"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fcc 35 green"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("container: tetra1"), std::string::npos) << r.output;
}

TEST(RenderCommand, AClippedLegendCountsOnlyTheParticlesDrawn) {
  Files f;
  const CommandResult r = run_packsim("render " + f.dump + " --scenario " + f.scenario +
                                      " --size 64x48 --clip 'z<0.012' -o " + f.dir.file("a.png"));
  ASSERT_EQ(r.exit_status, 0) << r.output;
  const std::size_t at = r.output.find(" spheres");
  ASSERT_NE(at, std::string::npos) << r.output;
  const std::size_t from = r.output.rfind(' ', at - 1) + 1;
  const std::string drawn = r.output.substr(from, at - from);
  ASSERT_LT(std::stoi(drawn), 35) << r.output;
  ASSERT_GT(std::stoi(drawn), 0) << r.output;
  EXPECT_NE(r.output.find("fcc " + drawn + " green"), std::string::npos) << r.output;
}

TEST(RenderCommand, TwoRunsWriteIdenticalBytes) {
  Files f;
  for (const char* name : {"a.png", "b.png"}) {
    const CommandResult r = run_packsim("render " + f.dump + " --scenario " + f.scenario +
                                        " --view top --size 200x150 -o " + f.dir.file(name));
    ASSERT_EQ(r.exit_status, 0) << r.output;
  }
  EXPECT_EQ(packsim::test::read_text(f.dir.file("a.png")), packsim::test::read_text(f.dir.file("b.png")));
}

TEST(RenderCommand, UsesTheResolvedScenarioBesideTheDump) {
  Files f;
  packsim::test::write_text(f.dir.file("scenario.resolved.toml"), kScenario);
  const CommandResult r = run_packsim("render " + f.dump + " --size 64x48 -o " + f.dir.file("a.png"));
  ASSERT_EQ(r.exit_status, 0) << r.output;
  EXPECT_NE(r.output.find("scenario.resolved.toml"), std::string::npos) << r.output;
}

TEST(RenderCommand, NeverOverwritesWithoutForce) {
  Files f;
  packsim::test::write_text(f.dir.file("a.png"), "keep me");
  const CommandResult r = run_packsim("render " + f.dump + " --size 64x48 -o " + f.dir.file("a.png"));
  EXPECT_EQ(r.exit_status, 2) << r.output;
  EXPECT_NE(r.output.find("exists; use --force"), std::string::npos) << r.output;
  EXPECT_EQ(packsim::test::read_text(f.dir.file("a.png")), "keep me");
  EXPECT_EQ(run_packsim("render " + f.dump + " --size 64x48 --force -o " + f.dir.file("a.png")).exit_status, 0);
}

TEST(RenderCommand, ComputesTheStructureOfADumpWithoutItFromTheScenario) {
  Files f;
  DumpFrame plain = test::hsp_crystal(0.005, 5);
  plain.extra.clear();
  test::write_dump(f.dir.file("plain.dump"), plain);
  ASSERT_EQ(run_packsim("analyze " + f.dir.file("plain.dump") + " --scenario " + f.scenario + " --dump " +
                        f.dir.file("labelled.dump")).exit_status, 0);
  for (const char* name : {"plain", "labelled"}) {
    const CommandResult r = run_packsim("render " + f.dir.file(std::string(name) + ".dump") + " --scenario " +
                                        f.scenario + " --color-by structure --size 96x72 -o " +
                                        f.dir.file(std::string(name) + ".png"));
    ASSERT_EQ(r.exit_status, 0) << r.output;
    EXPECT_NE(r.output.find("colour by structure: other"), std::string::npos) << r.output;
  }
  // The labels computed on the fly are those of packsim analyze.
  EXPECT_EQ(packsim::test::read_text(f.dir.file("plain.png")), packsim::test::read_text(f.dir.file("labelled.png")));
}

struct BadRender {
  const char* name;
  const char* args;  // after "render"; DUMP, SCENARIO, DIR stand for the fixture's paths
  const char* says;
};
std::ostream& operator<<(std::ostream& os, const BadRender& b) { return os << b.name; }

class BadRenders : public testing::TestWithParam<BadRender> {};

TEST_P(BadRenders, ExitTwoWithOneClearMessageAndWriteNothing) {
  Files f;
  packsim::test::write_text(f.dir.file("junk.dump"), "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\nmany\n");
  DumpFrame plain = test::hsp_crystal(0.005, 2);
  plain.extra.clear();
  test::write_dump(f.dir.file("plain.dump"), plain);
  std::string args = GetParam().args;
  for (const auto& [token, value] : {std::pair<std::string, std::string>{"DUMP", f.dump}, {"SCENARIO", f.scenario},
                                     {"DIR", f.dir.path()}}) {
    for (std::size_t at; (at = args.find(token)) != std::string::npos;) args.replace(at, token.size(), value);
  }
  const CommandResult r = run_packsim("render " + args);
  EXPECT_EQ(r.exit_status, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().says), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("error"), std::string::npos) << r.output;
  EXPECT_FALSE(file_exists(f.dir.file("out.png")));
}

INSTANTIATE_TEST_SUITE_P(
    Table, BadRenders,
    testing::Values(
        BadRender{"MissingDump", "DIR/nope.dump -o DIR/out.png", "nope.dump: error: cannot read the packing"},
        BadRender{"MalformedDump", "DIR/junk.dump -o DIR/out.png", "junk.dump:4"},
        BadRender{"BadCamera", "DUMP --view front -o DIR/out.png", "--view: expected top, side, iso or az=DEG,el=DEG"},
        BadRender{"UnwritableOutput", "DUMP -o /nonexistent/folder/out.png", "folder '/nonexistent/folder' does not exist"},
        BadRender{"OutputIsAFolder", "DUMP -o DIR", "is a directory"},
        BadRender{"OutputIsNotAPng", "DUMP -o DIR/out.jpg", "expected a file name ending in .png (got '"},
        // /proc refuses new files even to root, for whom access(W_OK) says yes.
        BadRender{"FolderRefusesFiles", "DUMP -o /proc/out.png", "folder '/proc' is not writable"},
        BadRender{"BadSize", "DUMP --size 10x10 -o DIR/out.png", "expected WIDTHxHEIGHT in pixels, each 16 ... 8192"},
        BadRender{"UnknownColumn", "DUMP --color-by nosuch -o DIR/out.png", "(got 'nosuch'; the dump has: id type x"},
        // Without a scenario there is no container to compute the labels against.
        BadRender{"NoStructureColumn", "DIR/plain.dump --color-by structure -o DIR/out.png",
                  "needs the dump column 'structure'"},
        BadRender{"BadClip", "DUMP --clip 'q<1' -o DIR/out.png", "--clip: expected x<V"},
        BadRender{"FrameOutOfRange", "DUMP --frame 3 -o DIR/out.png", "--frame 3 is out of range: the dump has 1 frame"},
        BadRender{"BadScenario", "DUMP --scenario DIR/none.toml -o DIR/out.png", "none.toml"},
        BadRender{"BadSupersample", "DUMP --supersample 9 -o DIR/out.png", "--supersample must be 1 ... 4"}),
    [](const testing::TestParamInfo<BadRender>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace packsim::render
