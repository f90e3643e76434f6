// Bulk solid fraction against closed forms: a simple-cubic stack of rounded cubes fills
// V_rounded / e^3 of any box inside it, FCC spheres pi / (3 sqrt 2), one sphere its volume.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/bulk_solid_fraction.h"

namespace packsim {
namespace {

// Rounded cube of edge e, rounding r: inner box, six slabs, twelve quarter cylinders, eight
// sphere octants.
double rounded_cube_volume(double e, double r) {
  const double a = e - 2 * r;
  return a * a * a + 6 * a * a * r + 3 * M_PI * a * r * r + 4.0 / 3.0 * M_PI * r * r * r;
}

Snapshot cube_stack(double e, int n, const Eigen::Quaterniond& turn) {
  Snapshot s;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        ParticleRecord p;
        p.id = int(s.particles.size()) + 1;
        p.position_m = e * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
        p.orientation = turn;
        p.half_extents_m = Eigen::Vector3d::Constant(e / 2);
        s.particles.push_back(p);
      }
    }
  }
  return s;
}

TEST(BulkSolidFraction, SimpleCubicRoundedCubesFillTheirClosedFormShare) {
  const double e = 0.016, r = 0.0016;
  Aabb region;
  region.lo = Eigen::Vector3d::Constant(1.3 * e);  // not aligned with the cubes
  region.hi = Eigen::Vector3d::Constant(4.3 * e);
  const double expected = rounded_cube_volume(e, r) / (e * e * e);  // 0.9728
  for (const Eigen::Quaterniond& turn :
       {Eigen::Quaterniond::Identity(), Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))}) {
    EXPECT_NEAR(solid_fraction_in(cube_stack(e, 6, turn), region, r, e / 40), expected, 0.003 * expected);
    // The analysis' coarser grid.
    EXPECT_NEAR(solid_fraction_in(cube_stack(e, 6, turn), region, r, e / kBulkCellsPerSize), expected, 0.005 * expected);
  }
  // Sharp cubes tile space.
  EXPECT_NEAR(solid_fraction_in(cube_stack(e, 6, Eigen::Quaterniond::Identity()), region, 0.0, e / 40), 1.0, 1e-9);
}

TEST(BulkSolidFraction, FccSpheresFillPiOverThreeRootTwo) {
  const double d = 0.005, a = d * std::sqrt(2.0);  // cubic cell edge of touching spheres
  Snapshot s;
  const Eigen::Vector3d basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      for (int k = 0; k < 8; ++k) {
        for (const Eigen::Vector3d& b : basis) {
          ParticleRecord p;
          p.position_m = a * (Eigen::Vector3d(i, j, k) + b);
          p.radius_m = d / 2;
          s.particles.push_back(p);
        }
      }
    }
  }
  Aabb region;
  region.lo = Eigen::Vector3d::Constant(1.0 * a);
  region.hi = Eigen::Vector3d::Constant(6.0 * a);  // five whole cells
  EXPECT_NEAR(solid_fraction_in(s, region, 0.0, d / 40), M_PI / (3 * std::sqrt(2.0)), 0.003);
  EXPECT_NEAR(solid_fraction_in(s, region, 0.0, d / kBulkCellsPerSize), M_PI / (3 * std::sqrt(2.0)), 0.005);
}

TEST(BulkSolidFraction, OneSphereCoversItsVolume) {
  Snapshot s;
  ParticleRecord p;
  p.position_m = {0.013, 0.011, 0.012};
  p.radius_m = 0.004;
  s.particles.push_back(p);
  Aabb region;
  region.hi = Eigen::Vector3d::Constant(0.03);
  const double volume = solid_fraction_in(s, region, 0.0, 0.0002) * 0.03 * 0.03 * 0.03;
  EXPECT_NEAR(volume, 4.0 / 3.0 * M_PI * std::pow(0.004, 3), 0.005 * 4.0 / 3.0 * M_PI * std::pow(0.004, 3));
}

TEST(BulkSolidFraction, BulkRegionStaysASizeFromWallsFloorAndTop) {
  const double e = 0.016;
  const Snapshot s = cube_stack(e, 6, Eigen::Quaterniond::Identity());  // 6 layers of 6 x 6
  Aabb inner;
  inner.hi = Eigen::Vector3d(6 * e, 6 * e, 20 * e);
  const std::optional<Aabb> region = bulk_region(s, inner, e);
  ASSERT_TRUE(region.has_value());
  EXPECT_NEAR(region->lo.x(), e, 1e-12);
  EXPECT_NEAR(region->hi.y(), 5 * e, 1e-12);
  EXPECT_NEAR(region->lo.z(), e, 1e-12);
  EXPECT_NEAR(region->hi.z(), 5.5 * e - e, 1e-12) << "top layer centres at 5.5 e, one size below";
  Snapshot one_layer;
  for (const ParticleRecord& p : s.particles) {
    if (p.position_m.z() < e) one_layer.particles.push_back(p);
  }
  ASSERT_EQ(one_layer.particles.size(), 36u);
  EXPECT_FALSE(bulk_region(one_layer, inner, e).has_value());
}

}  // namespace
}  // namespace packsim
