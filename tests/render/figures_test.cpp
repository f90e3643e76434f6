// packsim figures: the data behind each plot, the PNGs' size, and bad input.
#include "render/gnuplot.h"
#include "render/figures.h"

#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "analysis/hsp_formulas.h"
#include "render/image.h"
#include "support/test_support.h"

namespace packsim::render {
namespace {

using packsim::test::CommandResult;
using packsim::test::file_exists;
using packsim::test::read_text;
using packsim::test::run_packsim;
using packsim::test::TempDir;
using packsim::test::write_text;

// A run directory as packsim run writes it, with made-up numbers: 3 particles fed one by
// one, the third still falling at the last-but-one row.
std::string make_run(const TempDir& dir, const std::string& name, int batch, int seed, double defects) {
  const std::string run = dir.file(name);
  std::filesystem::create_directories(run);
  write_text(run + "/summary.json",
             "{\"seed\": " + std::to_string(seed) +
                 ", \"settings\": {\"container\": {\"kind\": \"tetra1\", \"edge\": 0.15}, \"feed\": {\"batch\": " +
                 std::to_string(batch) + "}, \"particles\": {\"shape\": \"sphere\", \"diameter\": 0.005}}, " +
                 "\"analysis\": {\"defect_percent\": " + std::to_string(defects) + "}}");
  write_text(run + "/timeseries.csv",
             "t_s,particles,kinetic_energy_j,max_speed_m_per_s,eg,awake,steps\n"
             "0,1,0,0,20,1,0\n"
             "0.5,1,0,0,1.5,0,500\n"
             "0.55,2,0,0,21.4,1,550\n"
             "1,2,0,0,3.1,0,1000\n"
             "1.05,3,0,0,22.9,1,1050\n"
             "1.5,3,0,0,4.9,0,1500\n");
  write_text(run + "/fcc_vs_height.csv",
             "h_m,h_d,particles_below,fcc_below,fcc_fraction_below\n"
             "0.0025,0.5,0,0,0\n0.005,1,2,2,1\n0.0075,1.5,3,2,0.6666666666666666\n");
  write_text(run + "/efficiency.csv", "n,surface_height_m,rho,rho_ideal,e,e_deep\n1,0.0093,0.39,0.24,1.625,1.0027\n");
  return run;
}

// The rows of block `index` of a gnuplot data file, as numbers (non-numeric fields skipped).
std::vector<std::vector<double>> block(const std::string& data, int index) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(data);
  std::string line;
  int current = 0, blank = 0;
  while (std::getline(in, line)) {
    if (line.empty()) {
      if (++blank == 2) ++current;
      continue;
    }
    blank = 0;
    if (line[0] == '#' || current != index) continue;
    std::istringstream fields(line);
    std::vector<double> row;
    std::string f;
    while (fields >> f) {
      try {
        row.push_back(std::stod(f));
      } catch (const std::exception&) {
      }
    }
    rows.push_back(row);
  }
  return rows;
}

TEST(Figures, SettledEgIsTheLastRowOfEachParticleCount) {
  TempDir dir;
  const RunOutputs run = read_run_outputs(make_run(dir, "a", 1, 1, 0));
  const auto settled = settled_eg(*run.timeseries);
  ASSERT_EQ(settled.size(), 3u);
  EXPECT_EQ(settled[0], (std::pair<int, double>{1, 1.5}));
  EXPECT_EQ(settled[1], (std::pair<int, double>{2, 3.1}));
  EXPECT_EQ(settled[2], (std::pair<int, double>{3, 4.9}));
}

TEST(Figures, EgDataHoldsTheHspBoundsAndTheExcessOverTheGroundState) {
  TempDir dir;
  const RunOutputs run = read_run_outputs(make_run(dir, "a", 1, 1, 0));
  const std::optional<Figure> f = eg_figure({run}, FigureSize{});
  ASSERT_TRUE(f);
  const auto bounds = block(f->data, 0);
  ASSERT_EQ(bounds.size(), 3u);
  for (int n = 1; n <= 3; ++n) {
    EXPECT_EQ(bounds[n - 1][0], n);
    EXPECT_DOUBLE_EQ(bounds[n - 1][1], eg_lower(n));  // Eqs. 8-9
    EXPECT_DOUBLE_EQ(bounds[n - 1][2], eg_upper(n));  // Eq. 7
  }
  const auto settled = block(f->data, 1);
  ASSERT_EQ(settled.size(), 3u);
  EXPECT_DOUBLE_EQ(settled[2][1], 4.9);
  EXPECT_DOUBLE_EQ(settled[2][2], 4.9 - eg_lower(3));
  EXPECT_EQ(block(f->data, 2).size(), 6u);  // every row
  EXPECT_NE(f->script.find("eg_vs_n.dat"), std::string::npos);
  EXPECT_NE(f->script.find("set output 'eg_vs_n.png'"), std::string::npos);
}

TEST(Figures, EgOutsideTheHspHasNoBounds) {
  TempDir dir;
  RunOutputs run = read_run_outputs(make_run(dir, "a", 1, 1, 0));
  run.container_kind = "box";
  const std::optional<Figure> f = eg_figure({run}, FigureSize{});
  ASSERT_TRUE(f);
  EXPECT_EQ(block(f->data, 0).size(), 3u);  // block 0 is the run now
  EXPECT_NE(f->note.find("HSP"), std::string::npos);
}

TEST(Figures, FccAndEfficiencyDataCarryTheRunsTables) {
  TempDir dir;
  const RunOutputs run = read_run_outputs(make_run(dir, "a", 1, 1, 0));
  const auto fcc = block(fcc_height_figure({run}, FigureSize{})->data, 0);
  ASSERT_EQ(fcc.size(), 2u);  // heights with particles below only
  EXPECT_DOUBLE_EQ(fcc[0][1], 100);
  EXPECT_NEAR(fcc[1][1], 66.666666666666657, 1e-12);
  const auto e = block(efficiency_figure({run}, FigureSize{})->data, 0);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_DOUBLE_EQ(e[0][1], 1.625);
  EXPECT_DOUBLE_EQ(e[0][2], 1.0027);
}

TEST(Figures, DefectsHaveOnePointPerRunAndTheMeanPerBatch) {
  TempDir dir;
  std::vector<RunOutputs> runs;
  runs.push_back(read_run_outputs(make_run(dir, "nb1_s1", 1, 1, 0)));
  runs.push_back(read_run_outputs(make_run(dir, "nb5_s1", 5, 1, 0.1)));
  runs.push_back(read_run_outputs(make_run(dir, "nb5_s2", 5, 2, 0.3)));
  const std::optional<Figure> f = defects_figure(runs, FigureSize{});
  ASSERT_TRUE(f);
  const auto points = block(f->data, 0), means = block(f->data, 1);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[2][0], 5);
  EXPECT_DOUBLE_EQ(points[2][1], 0.3);
  EXPECT_EQ(points[2][2], 2);  // the seed
  ASSERT_EQ(means.size(), 2u);
  EXPECT_EQ(means[1][0], 5);
  EXPECT_NEAR(means[1][1], 0.2, 1e-15);
  EXPECT_EQ(means[1][2], 2);
}

TEST(FiguresCommand, WritesPngsOfTheAskedSizeNextToTheirDataAndScripts) {
  if (find_program("gnuplot").empty()) GTEST_SKIP() << "gnuplot is not installed";
  TempDir dir;
  const std::string a = make_run(dir, "a", 1, 1, 0), b = make_run(dir, "b", 5, 2, 0.2);
  const CommandResult r = run_packsim("figures " + a + " " + b + " -o " + dir.file("fig") + " --size 640x480");
  ASSERT_EQ(r.exit_status, 0) << r.output;
  for (const char* name : {"eg_vs_n", "fcc_vs_height", "efficiency", "defects_vs_nb"}) {
    const std::string stem = dir.file("fig/") + name;
    ASSERT_TRUE(file_exists(stem + ".png")) << name << "\n" << r.output;
    EXPECT_TRUE(file_exists(stem + ".dat")) << name;
    EXPECT_TRUE(file_exists(stem + ".gp")) << name;
    int w = 0, h = 0;
    png_size(stem + ".png", w, h);
    EXPECT_EQ(w, 640) << name;
    EXPECT_EQ(h, 480) << name;
  }
  // Not blank: a plot has dark lines and text on a white page.
  const Image png = read_png(dir.file("fig/eg_vs_n.png"));
  int dark = 0;
  for (std::size_t i = 0; i < png.rgb.size(); i += 3) dark += png.rgb[i] + png.rgb[i + 1] + png.rgb[i + 2] < 200;
  EXPECT_GT(dark, 1000);
}

TEST(FiguresCommand, OneRunGoesToItsFiguresFolderAndNothingIsReplacedWithoutForce) {
  if (find_program("gnuplot").empty()) GTEST_SKIP() << "gnuplot is not installed";
  TempDir dir;
  const std::string a = make_run(dir, "a", 1, 1, 0);
  ASSERT_EQ(run_packsim("figures " + a).exit_status, 0);
  EXPECT_TRUE(file_exists(a + "/figures/eg_vs_n.png"));
  const std::string before = read_text(a + "/figures/eg_vs_n.dat");
  const CommandResult again = run_packsim("figures " + a);
  EXPECT_EQ(again.exit_status, 2) << again.output;
  EXPECT_NE(again.output.find("exists; use --force"), std::string::npos) << again.output;
  EXPECT_EQ(run_packsim("figures " + a + " --force").exit_status, 0);
  EXPECT_EQ(read_text(a + "/figures/eg_vs_n.dat"), before);
}

TEST(FiguresCommand, BadInputSaysWhatIsWrong) {
  TempDir dir;
  const std::string a = make_run(dir, "a", 1, 1, 0), b = make_run(dir, "b", 1, 2, 0);
  std::filesystem::create_directories(dir.file("empty"));
  const std::pair<std::string, std::string> cases[] = {
      {"figures " + dir.file("nope"), "expected a run directory (written by packsim run); it does not exist"},
      {"figures " + dir.file("empty"), "expected a run directory with summary.json"},
      {"figures " + a + " " + b, "several run directories: give -o DIR"},
      {"figures " + a + " --size 5x5", "expected WIDTHxHEIGHT"},
      {"figures " + a + " -o /nonexistent/x", "folder '/nonexistent' does not exist"},
  };
  for (const auto& [args, says] : cases) {
    const CommandResult r = run_packsim(args);
    EXPECT_EQ(r.exit_status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << args << "\n" << r.output;
  }
  std::filesystem::create_directories(dir.file("bad"));
  write_text(dir.file("bad/summary.json"), "{not json");
  const CommandResult r = run_packsim("figures " + dir.file("bad"));
  EXPECT_EQ(r.exit_status, 2) << r.output;
  EXPECT_NE(r.output.find("summary.json: error: expected JSON"), std::string::npos) << r.output;
  EXPECT_FALSE(file_exists(a + "/figures"));
}

}  // namespace
}  // namespace packsim::render
