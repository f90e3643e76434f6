// Voronoi local packing fractions against closed forms: the FCC Voronoi cell is the rhombic
// dodecahedron of volume d^3/sqrt 2, so an interior sphere fills pi/(3 sqrt 2) = 0.74048 of
// it (e.g. Conway & Sloane, Sphere Packings, Lattices and Groups, ch. 1); the cells of a
// packing tile the cut container exactly.
#include "analysis/voronoi_packing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "analysis/sphere_lattices.h"
#include "geometry/container_factory.h"
#include "geometry/convex_hull.h"
#include "geometry/hsp_lattice.h"

namespace packsim {
namespace {

using Eigen::Vector3d;

constexpr double kD = 0.005;  // m
const double kFcc = M_PI / (3 * std::sqrt(2.0));

Snapshot spheres(const std::vector<Vector3d>& centres, double r = kD / 2) {
  Snapshot s;
  for (size_t i = 0; i < centres.size(); ++i) {
    ParticleRecord p;
    p.id = static_cast<int>(i) + 1;
    p.position_m = centres[i];
    p.radius_m = r;
    s.particles.push_back(p);
  }
  return s;
}

Container box(double sx, double sy, double h) {
  ContainerSpec spec;
  spec.kind = ContainerKind::Box;
  spec.size_m = {sx, sy, h};
  return build_container(spec, "");
}

// Sum of cell volumes, recovered from the fractions.
double cell_volume_sum(const Snapshot& s, const std::vector<double>& f) {
  double sum = 0;
  for (size_t i = 0; i < f.size(); ++i) {
    const double r = s.particles[i].radius_m;
    if (!std::isnan(f[i])) sum += 4.0 / 3.0 * M_PI * r * r * r / f[i];
  }
  return sum;
}

TEST(VoronoiPacking, IdealFccInteriorCellsAreRhombicDodecahedra) {
  // A 5-cell FCC block centred in a box; interior = full 12-neighbour shell.
  const double side = 5 * std::sqrt(2.0) * kD;
  const Vector3d origin(-side / 2, -side / 2, kD);
  const auto centres = test::fcc_block(kD, 5, origin);
  const Snapshot s = spheres(centres);
  const std::vector<double> f = voronoi_local_packing_fraction(s, box(0.1, 0.1, 0.1));
  ASSERT_EQ(f.size(), centres.size());
  int interior = 0;
  for (size_t i = 0; i < centres.size(); ++i) {
    ASSERT_FALSE(std::isnan(f[i])) << i;
    if (test::neighbours_within(centres, i, 1.01 * kD) != 12) continue;
    ++interior;
    // Voro++ works to ~1e-11 in units of d; cell volume round-off ~1e-14.
    EXPECT_NEAR(f[i], kFcc, 1e-9) << "site " << i;
  }
  EXPECT_GT(interior, 300);
}

TEST(VoronoiPacking, IdealHspInteriorIsTheFccFraction) {
  // 10 layers of the ideal HSP packing (paper Appendix 3) in its container. Interior: not
  // touching a wall (gap > 0.05 d), not in the top layer. The paper measured 0.740 +- 0.005
  // on its simulated crystal; the ideal one gives the FCC value.
  const int layers = 10;
  ContainerSpec spec;
  spec.kind = ContainerKind::Tetra1;
  spec.edge_m = std::sqrt(2.0) * (hsp_layer_centre_height_m(kD, layers) + 2 * kD);
  const Container hsp = build_container(spec, "");
  std::vector<Vector3d> centres;
  std::vector<int> layer;
  for (const LatticeNode& node : hsp_fcc_nodes(kD, layers)) {
    centres.push_back(node.position_m);
    layer.push_back(node.layer);
  }
  const Snapshot s = spheres(centres);
  const std::vector<double> f = voronoi_local_packing_fraction(s, hsp);
  int interior = 0;
  for (size_t i = 0; i < centres.size(); ++i) {
    ASSERT_FALSE(std::isnan(f[i])) << i;
    EXPECT_GT(f[i], 0.3);
    EXPECT_LE(f[i], kFcc + 1e-9);  // wall and top cells are larger, never smaller
    double gap = INFINITY;
    for (const Plane& w : hsp.wall_planes()) gap = std::min(gap, w.distance_m(centres[i]) - kD / 2);
    if (gap < 0.05 * kD || layer[i] == layers) continue;
    ++interior;
    EXPECT_NEAR(f[i], 0.7405, 1e-4);
    EXPECT_NEAR(f[i], kFcc, 1e-6) << "node " << i << " layer " << layer[i];
  }
  // Off the walls, layer i keeps (i - 2)(i - 3)/2 of its i(i + 1)/2 nodes (3 (i - 1) lie on
  // its triangle's edges): layers 4..9 hold 1 + 3 + ... + 21 = N(6) = 56.
  EXPECT_EQ(interior, 56);
  // The cells tile the container below the top plane z_top = H_c(10) + d/2: V = z_top^3 / 3.
  const double z_top = hsp_layer_centre_height_m(kD, layers) + kD / 2;
  EXPECT_NEAR(cell_volume_sum(s, f), hsp.volume_below_m3(z_top), 1e-9 * hsp.volume_below_m3(z_top));
  EXPECT_NEAR(hsp.volume_below_m3(z_top), z_top * z_top * z_top / 3, 1e-12 * z_top * z_top * z_top);
}

TEST(VoronoiPacking, CellsTileTheCutBox) {
  // A random packing in a convex box and in the same box as a mesh: the cells fill the box
  // up to the top plane at the highest sphere top.
  const double side = 0.05;
  auto centres = test::random_sequential_addition(kD, side - kD, 0.3, 100'000, 8);
  for (Vector3d& c : centres) c += Vector3d(-side / 2 + kD / 2, -side / 2 + kD / 2, kD / 2);
  const Snapshot s = spheres(centres);
  double z_top = 0;
  for (const Vector3d& c : centres) z_top = std::max(z_top, c.z() + kD / 2);
  const double expected = side * side * z_top;

  const std::vector<double> f = voronoi_local_packing_fraction(s, box(side, side, side));
  for (double v : f) ASSERT_FALSE(std::isnan(v));
  EXPECT_NEAR(cell_volume_sum(s, f), expected, 1e-10 * expected);

  std::vector<Vector3d> corners;
  for (double x : {-side / 2, side / 2})
    for (double y : {-side / 2, side / 2})
      for (double z : {0.0, side}) corners.emplace_back(x, y, z);
  const Container mesh = Container::from_mesh("mesh", convex_hull_mesh(corners));
  const std::vector<double> fm = voronoi_local_packing_fraction(s, mesh);
  // The mesh box is the bounding box, 1e-9 d wider on each side: 1e-7 relative is ample.
  EXPECT_NEAR(cell_volume_sum(s, fm), expected, 1e-7 * expected);
  for (size_t i = 0; i < f.size(); ++i) EXPECT_NEAR(fm[i], f[i], 1e-6 * f[i]);
}

TEST(VoronoiPacking, CellsTileACylinderOfMoreWallsThanVoroppTakes) {
  // 3 000 sides, the floor and the top plane: more than Voro++'s 2 048 walls, so the cells
  // are cut by the walls after Voro++ computes them. They still fill the prism below the top
  // plane, area n r^2 tan(pi/n) (1e-10 relative, as for the box), and every sphere has a cell.
  const double r = 0.02, kPi = 3.14159265358979323846;
  ContainerSpec spec;
  spec.kind = ContainerKind::Cylinder;
  spec.radius_m = r;
  spec.height_m = 0.04;
  spec.sides = 3000;
  const Container c = build_container(spec, "");
  ASSERT_GT(c.wall_planes().size() + 1, 2048u);
  std::vector<Vector3d> centres;
  for (const Vector3d& q : test::random_sequential_addition(kD, 2 * r, 0.3, 100'000, 5)) {
    const Vector3d p = q - Vector3d(r, r, 0) + Vector3d(0, 0, kD / 2);
    if (p.head<2>().norm() < r - kD / 2 && p.z() < 2 * r - kD / 2) centres.push_back(p);
  }
  ASSERT_GT(centres.size(), 50u);
  const Snapshot s = spheres(centres);
  double z_top = 0;
  for (const Vector3d& p : centres) z_top = std::max(z_top, p.z() + kD / 2);
  const double expected = spec.sides * r * r * std::tan(kPi / spec.sides) * z_top;
  const std::vector<double> f = voronoi_local_packing_fraction(s, c);
  for (double v : f) ASSERT_FALSE(std::isnan(v));
  EXPECT_NEAR(cell_volume_sum(s, f), expected, 1e-10 * expected);
}

TEST(VoronoiPacking, ResultsFollowSnapshotOrderNotIds) {
  const Vector3d origin(-0.01, -0.01, kD);
  const auto centres = test::with_noise(test::fcc_block(kD, 3, origin), 0.05 * kD, 2);
  const Snapshot s = spheres(centres);
  const Container c = box(0.1, 0.1, 0.1);
  const std::vector<double> f = voronoi_local_packing_fraction(s, c);
  // Shuffle the particles and give them unrelated ids: each value follows its particle.
  std::vector<size_t> perm(centres.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(5));
  Snapshot shuffled;
  for (size_t k = 0; k < perm.size(); ++k) {
    ParticleRecord p = s.particles[perm[k]];
    p.id = 1000 - static_cast<int>(k) * 3;
    shuffled.particles.push_back(p);
  }
  const std::vector<double> g = voronoi_local_packing_fraction(shuffled, c);
  for (size_t k = 0; k < perm.size(); ++k) EXPECT_NEAR(g[k], f[perm[k]], 1e-12) << k;
}

TEST(VoronoiPacking, ParticlesOutsideTheWallsAreNaNAndIgnored) {
  const double side = 0.02;
  std::vector<Vector3d> centres{{0, 0, kD}, {2 * kD, 0, kD}, {0, 2 * kD, 1.5 * kD}};
  centres.emplace_back(side / 2 + 0.1 * kD, 0, kD);  // centre just outside the wall x = side/2
  const Snapshot s = spheres(centres);
  const std::vector<double> f = voronoi_local_packing_fraction(s, box(side, side, side));
  EXPECT_TRUE(std::isnan(f[3]));
  // The other three still tile the box up to the top plane.
  const double z_top = 1.5 * kD + kD / 2;
  EXPECT_NEAR(cell_volume_sum(s, f), side * side * z_top, 1e-10 * side * side * z_top);
}

TEST(VoronoiPacking, CubesOnASimpleCubicLatticeFillTheirCells) {
  // Cubes of edge 0.9 a on a simple cubic lattice of spacing a that exactly fills a box of
  // 4 x 4 cells in plan: every cell below the top layer is a cube a^3, fraction 0.9^3.
  const double a = kD, e = 0.9 * kD;
  Snapshot s;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) {
        ParticleRecord p;
        p.position_m = Vector3d((i - 1.5) * a, (j - 1.5) * a, (k + 0.5) * a);
        p.half_extents_m = Vector3d::Constant(e / 2);
        s.particles.push_back(p);
      }
  const std::vector<double> f = voronoi_local_packing_fraction(s, box(4 * a, 4 * a, 10 * a));
  for (size_t i = 0; i < f.size(); ++i) {
    const bool top = s.particles[i].position_m.z() > 3 * a;
    // Top layer: cut at the highest cube top, 0.5 a + 0.45 a above its centres.
    EXPECT_NEAR(f[i], top ? 0.729 / 0.95 : 0.729, 1e-9) << i;
  }
}

TEST(VoronoiPacking, EmptySnapshot) {
  EXPECT_TRUE(voronoi_local_packing_fraction(Snapshot{}, box(0.1, 0.1, 0.1)).empty());
}

// Found by fuzz_dump: point particles (no radius column) on one level make a box as thin as
// the padding, 2e-9, and the blocks were shared out as if it were a cube: 4 641 x 4 641 x 1 for
// 1 000 particles, gigabytes. About 5 particles a block, whatever the shape.
TEST(VoronoiPacking, BlocksHoldAboutFiveParticlesWhateverTheBoxShape) {
  auto total = [](const std::array<int, 3>& b) { return double(b[0]) * b[1] * b[2]; };
  EXPECT_EQ(voronoi_blocks({1, 1, 1}, 5000), (std::array<int, 3>{10, 10, 10}));
  const std::array<int, 3> flat = voronoi_blocks({1, 1, 2e-9}, 1000);
  EXPECT_EQ(flat[2], 1);
  EXPECT_NEAR(total(flat), 200, 30);  // round-off of 14.1 blocks a side
  const std::array<int, 3> thread = voronoi_blocks({2e-9, 3e-9, 1}, 1000);
  EXPECT_EQ(thread, (std::array<int, 3>{1, 1, 200}));
  EXPECT_EQ(voronoi_blocks({1, 1, 1}, 2), (std::array<int, 3>{1, 1, 1}));
  EXPECT_EQ(voronoi_blocks({1e300, 1e300, 1e300}, 1000), (std::array<int, 3>{1, 1, 1}));  // volume overflows
}

}  // namespace
}  // namespace packsim
