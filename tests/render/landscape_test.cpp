// The resting-height landscape (paper Fig. 3b): closed-form heights, and on the ideal HSP
// crystal its minima are the next layer's lattice nodes.
#include "render/gnuplot.h"
#include "render/landscape.h"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "render/image.h"
#include "render_fixtures.h"

namespace packsim::render {
namespace {

constexpr double kD = 0.005;

TEST(RestingHeight, OnOneSphereAndOnAFloor) {
  // A box floor at z = 0 and one sphere of radius R at the origin, resting on the floor.
  const Container box = test::box_container(0.1, 0.1, 0.05);
  Snapshot bed;
  ParticleRecord p;
  p.position_m = {0, 0, 0.004};
  p.radius_m = 0.004;
  bed.particles.push_back(p);
  const RestingHeight h(bed, box, 0.002);
  // Right above: on top, at 0.004 + 0.006.
  EXPECT_NEAR(*h.at(0, 0), 0.010, 1e-15);
  // At rho = 0.003: 0.004 + sqrt(0.006^2 - 0.003^2).
  EXPECT_NEAR(*h.at(0.003, 0), 0.004 + std::sqrt(0.006 * 0.006 - 0.003 * 0.003), 1e-15);
  // Far away: on the floor, at its radius.
  EXPECT_NEAR(*h.at(0.02, 0.02), 0.002, 1e-15);
  // Closer to a side wall than its radius: it cannot be there.
  EXPECT_FALSE(h.at(0.0495, 0));
}


class HspLandscape : public testing::TestWithParam<int> {};

// Paper Fig. 3b-1: on an FCC bed in the HSP every local minimum of the landscape is a node of
// the next layer (and every node of the next layer is a minimum), walls included.
TEST_P(HspLandscape, MinimaAreTheNextLayersNodes) {
  const int n = GetParam();
  const DumpFrame bed = test::hsp_crystal(kD, n);
  const Container hsp = test::container_of(ContainerKind::Tetra1, 0.15);
  const RestingHeight h(bed.snapshot, hsp, kD / 2);
  std::vector<Eigen::Vector3d> next;
  for (const LatticeNode& node : hsp_fcc_nodes(kD, n + 1)) {
    if (node.layer == n + 1) next.push_back(node.position_m);
  }
  // The bed's footprint and a diameter around it; a grid of d/20.
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const Eigen::Vector3d& p : next) {
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
  }
  lo -= Eigen::Vector2d::Constant(kD);
  hi += Eigen::Vector2d::Constant(kD);
  const LandscapeGrid grid = sample_landscape(h, lo, hi, kD / 20);
  const std::vector<Eigen::Vector3d> minima = landscape_minima(h, grid, 0.2 * kD);
  // The tolerance of the paper's claim as the issue states it: 0.02 d.
  for (const Eigen::Vector3d& m : minima) {
    double nearest = 1e9;
    for (const Eigen::Vector3d& node : next) nearest = std::min(nearest, (m - node).norm());
    EXPECT_LT(nearest, 0.02 * kD) << "minimum at " << m.transpose() / kD << " d is " << nearest / kD
                                  << " d from the nearest node";
  }
  for (const Eigen::Vector3d& node : next) {
    double nearest = 1e9;
    for (const Eigen::Vector3d& m : minima) nearest = std::min(nearest, (m - node).norm());
    EXPECT_LT(nearest, 0.02 * kD) << "node at " << node.transpose() / kD << " d has no minimum within 0.02 d";
  }
  EXPECT_EQ(minima.size(), next.size());  // (n+1)(n+2)/2, Eq. 1
}

INSTANTIATE_TEST_SUITE_P(Layers, HspLandscape, testing::Values(1, 3, 6, 10));

}  // namespace
}  // namespace packsim::render

namespace packsim::render {
namespace {

using packsim::test::CommandResult;
using packsim::test::file_exists;
using packsim::test::read_text;
using packsim::test::run_packsim;
using packsim::test::TempDir;

std::vector<std::vector<double>> csv_rows(const std::string& path) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(read_text(path));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(std::stod(f));
    rows.push_back(row);
  }
  return rows;
}

TEST(LandscapeCommand, IdealCrystalMinimaSitOnTheNextLayerInTheCsv) {
  TempDir dir;
  const int n = 4;
  test::write_dump(dir.file("bed.dump"), test::hsp_crystal(kD, n));
  packsim::test::write_text(dir.file("s.toml"), "[container]\nkind = \"tetra1\"\nedge = 0.1\n[particles]\ndiameter = 0.005\n");
  const CommandResult r = run_packsim("landscape " + dir.file("bed.dump") + " --scenario " + dir.file("s.toml") +
                                      " --size 500x400 -o " + dir.file("l.png"));
  // Without gnuplot the CSVs and the script are written and the command says it drew no PNG.
  const bool gnuplot = !find_program("gnuplot").empty();
  ASSERT_EQ(r.exit_status, gnuplot ? 0 : 1) << r.output;
  const int next = (n + 1) * (n + 2) / 2;  // Eq. 1
  EXPECT_NE(r.output.find(std::to_string(next) + " local minima, " + std::to_string(next) + " within 0.02 d of the " +
                          std::to_string(next) + " next-layer nodes"),
            std::string::npos)
      << r.output;
  const auto minima = csv_rows(dir.file("l_minima.csv"));
  ASSERT_EQ(static_cast<int>(minima.size()), next);
  for (const auto& m : minima) EXPECT_LE(m[3], 0.02);
  EXPECT_EQ(static_cast<int>(csv_rows(dir.file("l_nodes.csv")).size()), next);
  EXPECT_TRUE(file_exists(dir.file("l.gp")));
  // The grid: x, y and the resting height, never below the bed's top layer centres.
  const auto grid = csv_rows(dir.file("l.csv"));
  ASSERT_GT(grid.size(), 1000u);
  for (const auto& g : grid) {
    if (!std::isnan(g[2])) {
      EXPECT_GE(g[2], hsp_layer_centre_height_m(kD, n) - 1e-12);
    }
  }
  if (gnuplot) {
    int w = 0, h = 0;
    png_size(dir.file("l.png"), w, h);
    EXPECT_EQ(w, 500);
    EXPECT_EQ(h, 400);
  }
}

// A particle far outside the container (escaped, or a malformed dump) is left out of the
// bed: it once stretched the node set to 5 m of height, cubed, and the command ran out of memory.
TEST(LandscapeCommand, AParticleFarOutsideIsLeftOutAndTheSameMinimaFound) {
  TempDir dir;
  const int n = 4;
  DumpFrame bed = test::hsp_crystal(kD, n);
  ParticleRecord far = bed.snapshot.particles.back();
  far.id = 1000;
  far.position_m = {5, 5, 5};
  bed.snapshot.particles.push_back(far);
  for (auto& [name, values] : bed.extra) values.push_back(values.back());
  test::write_dump(dir.file("bed.dump"), bed);
  packsim::test::write_text(dir.file("s.toml"), "[container]\nkind = \"tetra1\"\nedge = 0.1\n[particles]\ndiameter = 0.005\n");
  const CommandResult r = run_packsim("landscape " + dir.file("bed.dump") + " --scenario " + dir.file("s.toml") +
                                      " --size 200x160 -o " + dir.file("l.png"));
  ASSERT_EQ(r.exit_status, find_program("gnuplot").empty() ? 1 : 0) << r.output;
  EXPECT_NE(r.output.find("left out 1 particle(s) whose centre lies outside the container's bounds"), std::string::npos)
      << r.output;
  const int next = (n + 1) * (n + 2) / 2;  // Eq. 1
  EXPECT_EQ(static_cast<int>(csv_rows(dir.file("l_minima.csv")).size()), next);
}

TEST(LandscapeCommand, BadInputSaysWhatIsWrong) {
  TempDir dir;
  test::write_dump(dir.file("bed.dump"), test::hsp_crystal(kD, 2));
  packsim::test::write_text(dir.file("s.toml"), "[container]\nkind = \"tetra1\"\nedge = 0.1\n");
  packsim::test::write_text(dir.file("cubes.toml"), "[container]\nkind = \"corner\"\nedge = 0.1\n[particles]\nshape = \"cube\"\n");
  packsim::test::write_text(dir.file("l.png"), "keep");
  const std::string bed = dir.file("bed.dump"), s = " --scenario " + dir.file("s.toml");
  const std::pair<std::string, std::string> cases[] = {
      {bed + " -o " + dir.file("x.png"), "needs the container: give --scenario"},
      {bed + s + " -o " + dir.file("x.jpg"), "expected a file name ending in .png"},
      {bed + s + " --step 2 -o " + dir.file("x.png"), "--step must be 0.002 ... 0.5 diameters"},
      {bed + " --scenario " + dir.file("cubes.toml") + " -o " + dir.file("x.png"), "the landscape is for spheres"},
      {bed + s + " -o " + dir.file("l.png"), "exists; use --force"},
      {dir.file("none.dump") + s + " -o " + dir.file("x.png"), "cannot read the packing"},
  };
  for (const auto& [args, says] : cases) {
    const CommandResult r = run_packsim("landscape " + args);
    EXPECT_EQ(r.exit_status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << args << "\n" << r.output;
  }
  EXPECT_FALSE(file_exists(dir.file("x.csv")));
  EXPECT_EQ(read_text(dir.file("l.png")), "keep");
}

}  // namespace
}  // namespace packsim::render
