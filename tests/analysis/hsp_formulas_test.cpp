// The HSP closed forms of paper Appendix 3 and 5 (Eqs. 1-9) against packings generated from
// the ideal lattice (geometry/hsp_lattice.h) and against their definitions.
#include "analysis/hsp_formulas.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/container_factory.h"
#include "geometry/hsp_lattice.h"

namespace packsim {
namespace {

using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
const double kS2 = std::sqrt(2.0), kS3 = std::sqrt(3.0);
const double kFccFraction = kPi / (3 * kS2);  // FCC packing fraction, 0.74048

std::vector<Vector3d> centres(const std::vector<LatticeNode>& nodes) {
  std::vector<Vector3d> out;
  for (const LatticeNode& n : nodes) out.push_back(n.position_m);
  return out;
}

class HspFormulas : public ::testing::TestWithParam<double> {};

TEST_P(HspFormulas, CountsOfEquations1And2MatchTheGeneratedPacking) {
  const double d = GetParam();
  for (int n = 1; n <= 30; ++n) {
    const auto nodes = hsp_fcc_nodes(d, n);
    EXPECT_EQ(static_cast<long long>(nodes.size()), hsp_total_count(n));
    int in_top = 0;
    for (const LatticeNode& node : nodes) in_top += node.layer == n;
    EXPECT_EQ(in_top, hsp_layer_count(n));
  }
  EXPECT_EQ(hsp_total_count(1000), 1000LL * 1001 * 1002 / 6);  // no int overflow
}

TEST_P(HspFormulas, RhoIdealOfEquation4IsTheSolidFractionOfTheGeneratedPacking) {
  const double d = GetParam();
  for (int n = 1; n <= 30; ++n) {
    const double h = hsp_surface_height_d(n) * d;
    EXPECT_NEAR(h, hsp_layer_centre_height_m(d, n) + d / 2, 1e-14 * h);
    const double rho = hsp_solid_fraction_below(centres(hsp_fcc_nodes(d, n)), d, h);
    // 1e-9 relative: the sum of ~5000 sphere volumes in double is good to ~1e-13.
    EXPECT_NEAR(rho, hsp_rho_ideal(n), 1e-9 * hsp_rho_ideal(n)) << "n = " << n;
  }
}

TEST_P(HspFormulas, EfficiencyIsOneForExactlyNLayers) {
  const double d = GetParam();
  for (int n = 1; n <= 30; ++n) {
    const std::vector<double> e = hsp_packing_efficiency(centres(hsp_fcc_nodes(d, n)), d, n);
    ASSERT_EQ(e.size(), static_cast<size_t>(n));
    EXPECT_NEAR(e.back(), 1.0, 1e-9) << "n = " << n;
  }
}

TEST_P(HspFormulas, EfficiencyBelowTheTopCountsTheCapsOfTheNextLayer) {
  // In a 30-layer packing, H(m) for m < 30 cuts layer m + 1 at (1 - 1/sqrt 2) d above its
  // bottom: each of its k(m+1) spheres adds a cap of (sqrt 2 - 1)/2 of a sphere, layer m + 2
  // starts (sqrt 2 - 1) d above H(m). With k(m+1) / N(m) = 3/m:
  // e(m) = 1 + 3 (sqrt 2 - 1) / (2 m), e.g. 1.0621 at m = 10 and 1.0311 at m = 20.
  const double d = GetParam();
  const std::vector<double> e = hsp_packing_efficiency(centres(hsp_fcc_nodes(d, 30)), d, 30);
  for (int m = 1; m < 30; ++m)
    EXPECT_NEAR(e[m - 1], 1 + 3 * (kS2 - 1) / (2 * m), 1e-9) << "m = " << m;
  EXPECT_NEAR(e[29], 1.0, 1e-9);
  EXPECT_NEAR(e[9], 1.062132, 1e-6);
  EXPECT_NEAR(e[19], 1.031066, 1e-6);
}

TEST_P(HspFormulas, RemovedSpheresLowerTheEfficiencyByTheirShare) {
  // The ideal 20-layer packing less 20 % of its interior spheres (not touching a wall, not
  // in the top layer): every remaining sphere lies below H(20), so e(20) = 1 - K / N(20).
  const double d = GetParam();
  const int n = 20;
  ContainerSpec spec;
  spec.edge_m = kS2 * (hsp_surface_height_d(n) + 1) * d;
  const Container hsp = build_container(spec, "");
  std::vector<Vector3d> kept, interior;
  for (const LatticeNode& node : hsp_fcc_nodes(d, n)) {
    if (node.layer < n && hsp.wall_distance_m(node.position_m) > d * (0.5 + 1e-6))
      interior.push_back(node.position_m);
    else
      kept.push_back(node.position_m);
  }
  std::mt19937 rng(3);
  std::shuffle(interior.begin(), interior.end(), rng);
  const size_t removed = interior.size() / 5;
  ASSERT_GE(removed, 5u);
  kept.insert(kept.end(), interior.begin() + static_cast<long>(removed), interior.end());
  const double e = hsp_packing_efficiency(kept, d, n).back();
  EXPECT_NEAR(e, 1.0 - static_cast<double>(removed) / hsp_total_count(n), 1e-12);
  EXPECT_LT(e, 0.95);
}

TEST_P(HspFormulas, RandomSequentialAdditionIsFarFromTheCrystal) {
  // Random sequential addition into the HSP below H(10): a disordered packing, whose solid
  // fraction near the RSA jamming limit (~0.38) is about half the crystal's.
  const double d = GetParam();
  const int n = 10;
  const double h = hsp_surface_height_d(n) * d;
  ContainerSpec spec;
  spec.edge_m = kS2 * (h + d);
  const Container hsp = build_container(spec, "");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0), uz(0.0, 1.0);
  std::vector<Vector3d> packing;
  for (int attempt = 0; attempt < 20000; ++attempt) {
    // The HSP section at height z lies in |x|, |y| <= z / sqrt 2.
    const double z = h * std::cbrt(uz(rng));  // uniform in volume: section area ~ z^2
    const Vector3d p(u(rng) * z / kS2, u(rng) * z / kS2, z);
    if (z > h - d / 2 || !hsp.contains(p, d / 2)) continue;
    bool free = true;
    for (const Vector3d& q : packing) free = free && (p - q).squaredNorm() >= d * d;
    if (free) packing.push_back(p);
  }
  const double e = hsp_packing_efficiency(packing, d, n).back();
  EXPECT_GT(e, 0.2);
  EXPECT_LT(e, 0.75);
}

INSTANTIATE_TEST_SUITE_P(Diameters, HspFormulas, ::testing::Values(0.005, 1.0));

TEST(HspRhoIdeal, TendsToTheFccPackingFraction) {
  // rho_ideal(n) = pi/(3 sqrt 2) n(n+1)(n+2) / (n + c)^3 with c = (2 + sqrt 3)/sqrt 2 - 1:
  // it rises towards the FCC value as 1 - 3(c - 1)/n = 1 - 1.92/n.
  double previous = 0;
  for (int n = 1; n <= 1000; ++n) {
    const double rho = hsp_rho_ideal(n);
    EXPECT_GT(rho, previous);
    EXPECT_LT(rho, kFccFraction);
    previous = rho;
  }
  for (int n : {1000, 1000000}) EXPECT_NEAR(hsp_rho_ideal(n) / kFccFraction, 1.0, 2.0 / n);
  // A value to read off: one layer, a single sphere in V(H(1)) = ((2 + sqrt 3)/2)^3 d^3 / 3.
  EXPECT_NEAR(hsp_rho_ideal(1), (kPi / 6) / (std::pow((2 + kS3) / 2, 3) / 3), 1e-15);
}

TEST(HspSphereVolumeBelow, CapMatchesANumericIntegralOfTheSections) {
  // Volume below z = h of a sphere: the integral of its disc areas pi (r^2 - (z - zc)^2) up to
  // h. Composite Simpson is exact for this quadratic integrand, so the tolerance is round-off.
  const double r = 0.7, zc = 2.0;
  for (double t = -1.2; t <= 1.2001; t += 0.05) {
    const double h = zc + t * r;
    const double top = std::min(h, zc + r), bottom = zc - r;
    double numeric = 0;
    if (top > bottom) {
      const int steps = 64;
      const double step = (top - bottom) / steps;
      auto area = [&](double z) { return kPi * (r * r - (z - zc) * (z - zc)); };
      for (int i = 0; i < steps; i += 2) {
        const double z0 = bottom + i * step;
        numeric += step / 3 * (area(z0) + 4 * area(z0 + step) + area(z0 + 2 * step));
      }
    }
    EXPECT_NEAR(sphere_volume_below_m3(zc, r, h), numeric, 1e-12) << "t = " << t;
  }
  const double whole = 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_DOUBLE_EQ(sphere_volume_below_m3(zc, r, zc), whole / 2);
  EXPECT_DOUBLE_EQ(sphere_volume_below_m3(zc, r, zc + r), whole);
  EXPECT_DOUBLE_EQ(sphere_volume_below_m3(zc, r, zc + 5 * r), whole);
  EXPECT_DOUBLE_EQ(sphere_volume_below_m3(zc, r, zc - r), 0.0);
  EXPECT_DOUBLE_EQ(sphere_volume_below_m3(zc, r, zc - 5 * r), 0.0);
}

TEST(HspSolidFraction, NothingBelowTheApex) {
  EXPECT_DOUBLE_EQ(hsp_solid_fraction_below({Vector3d(0, 0, 1)}, 1.0, 0.0), 0.0);
  EXPECT_TRUE(hsp_packing_efficiency({}, 1.0, 3) == std::vector<double>(3, 0.0));
}

TEST(HspEnergyBounds, UpperBoundOfEquation7IsTheSumOfLayerHeights) {
  // Eq. 7 by its definition: N spheres in a row along an edge, one per layer, at Hc(i).
  double sum = 0;
  for (int n = 1; n <= 100; ++n) {
    sum += hsp_layer_centre_height_m(1.0, n);
    EXPECT_NEAR(eg_upper(n), sum, 1e-12 * sum) << "N = " << n;
  }
  EXPECT_DOUBLE_EQ(eg_upper(0), 0.0);
}

TEST_P(HspFormulas, LowerBoundIsTheIdealPackingWithItsTopLayerFilledInOrder) {
  // Eq. 8 at N(n): E_g = sum z/d of the ideal n-layer packing. Eq. 9 between N(n) and
  // N(n+1): the n layers plus N - N(n) spheres at layer n + 1's height, i.e. the first N
  // nodes of hsp_fcc_nodes (which lists them layer by layer).
  const double d = GetParam();
  for (int n = 1; n <= 20; ++n) {
    double eg = 0;
    for (const LatticeNode& node : hsp_fcc_nodes(d, n)) eg += node.position_m.z() / d;
    EXPECT_NEAR(eg_lower(hsp_total_count(n)), eg, 1e-12 * eg) << "n = " << n;
  }
  for (int n = 0; n <= 12; ++n) {
    const auto nodes = hsp_fcc_nodes(d, n + 1);
    double eg = 0;
    for (long long count = 0; count < hsp_total_count(n + 1); ++count) {
      // eg holds the first `count` nodes here.
      if (count > 0) {
        EXPECT_NEAR(eg_lower(count), eg, 1e-12 * eg) << "N = " << count;
      }
      eg += nodes[static_cast<size_t>(count)].position_m.z() / d;
    }
  }
  EXPECT_DOUBLE_EQ(eg_lower(0), 0.0);
}

TEST(HspEnergyBounds, LowerNeverExceedsUpperAndTheyMeetForOneAndTwo) {
  // One sphere has one place; two spheres fill layer 1 and start layer 2 either way.
  EXPECT_NEAR(eg_lower(1), eg_upper(1), 1e-12);
  EXPECT_NEAR(eg_lower(2), eg_upper(2), 1e-12);
  EXPECT_NEAR(eg_lower(1), (1 + kS3) / 2, 1e-15);  // Hc(1) / d
  for (long long n = 3; n <= 5000; ++n) EXPECT_LT(eg_lower(n), eg_upper(n)) << "N = " << n;
  // Large N: the cube-root guess of n must still land on N(n) <= N < N(n+1).
  for (int n : {100, 500, 1000}) {
    const long long big = hsp_total_count(n);
    EXPECT_NEAR(eg_lower(big) - eg_lower(big - 1), hsp_layer_centre_height_m(1.0, n), 1e-6 * n);
    EXPECT_NEAR(eg_lower(big + 1) - eg_lower(big), hsp_layer_centre_height_m(1.0, n + 1), 1e-6 * n);
  }
}

}  // namespace
}  // namespace packsim
