// a-CNA (Stukowski 2012, OVITO's adaptive mode) on perfect and perturbed lattices. Reference
// signatures: FCC 12 x 421, HCP 6 x 421 + 6 x 422, ICO 12 x 555, BCC 6 x 444 + 8 x 666
// (Stukowski, Modelling Simul. Mater. Sci. Eng. 20, 045021 (2012), Table 1). A particle counts
// as "interior" here when its complete first shell (12 at d, or 8 + 6 for BCC) is present, found
// by brute force: only those neighbours enter its signatures, so they must be classified.
#include "analysis/adaptive_cna.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numeric>
#include <random>

#include <Eigen/Geometry>

#include "analysis/sphere_lattices.h"

namespace packsim {
namespace {

using Eigen::Vector3d;
using test::neighbours_within;

constexpr double kD = 0.005;  // particle diameter, m (paper Table A1)

// Indices whose first shell is complete: `shell` neighbours within 1.01 x the shell radius
// (perfect lattices: the next shell is >= 15 % farther).
std::vector<size_t> interior(const std::vector<Vector3d>& points, double shell_radius, int shell) {
  std::vector<size_t> out;
  for (size_t i = 0; i < points.size(); ++i)
    if (neighbours_within(points, i, 1.01 * shell_radius) == shell) out.push_back(i);
  return out;
}

// The a-CNA written out plainly from the paper and OVITO's determineStructureAdaptive, as
// the reference the fast kernel must match exactly: all other particles sorted by (distance,
// index), bond matrices, common-neighbour lists, chains by union-find over bonds.
StructureType reference_cna(const std::vector<Vector3d>& points, size_t i) {
  std::vector<std::pair<double, size_t>> others;
  for (size_t j = 0; j < points.size(); ++j)
    if (j != i) others.emplace_back((points[j] - points[i]).squaredNorm(), j);
  std::sort(others.begin(), others.end());
  auto signatures = [&](int nn, double cutoff) {
    std::vector<Vector3d> v(nn);
    for (int a = 0; a < nn; ++a) v[a] = points[others[a].second] - points[i];
    auto bonded = [&](int a, int b) {
      return a != b && (v[a] - v[b]).squaredNorm() <= cutoff * cutoff;
    };
    std::vector<std::array<int, 3>> out;
    for (int j = 0; j < nn; ++j) {
      std::vector<int> common;
      for (int a = 0; a < nn; ++a)
        if (bonded(j, a)) common.push_back(a);
      std::vector<std::pair<int, int>> bonds;
      for (size_t a = 0; a < common.size(); ++a)
        for (size_t b = a + 1; b < common.size(); ++b)
          if (bonded(common[a], common[b])) bonds.emplace_back(common[a], common[b]);
      std::vector<int> parent(nn);
      std::iota(parent.begin(), parent.end(), 0);
      std::function<int(int)> root = [&](int a) {
        return parent[a] == a ? a : parent[a] = root(parent[a]);
      };
      for (auto [a, b] : bonds) parent[root(a)] = root(b);
      std::vector<int> bonds_in(nn, 0);
      for (auto [a, b] : bonds) ++bonds_in[root(a)];
      out.push_back({static_cast<int>(common.size()), static_cast<int>(bonds.size()),
                     *std::max_element(bonds_in.begin(), bonds_in.end())});
    }
    return out;
  };
  auto count = [](const std::vector<std::array<int, 3>>& sigs, std::array<int, 3> s) {
    return static_cast<int>(std::count(sigs.begin(), sigs.end(), s));
  };
  if (others.size() < 12) return StructureType::Other;
  double sum = 0;
  for (int a = 0; a < 12; ++a) sum += std::sqrt(others[a].first);
  const auto s12 = signatures(12, sum / 12 * (1 + std::sqrt(2.0)) / 2);
  if (count(s12, {4, 2, 1}) == 12) return StructureType::FCC;
  if (count(s12, {4, 2, 1}) == 6 && count(s12, {4, 2, 2}) == 6) return StructureType::HCP;
  if (count(s12, {5, 5, 5}) == 12) return StructureType::ICO;
  if (others.size() < 14) return StructureType::Other;
  sum = 0;
  for (int a = 0; a < 8; ++a) sum += std::sqrt(others[a].first / 0.75);
  for (int a = 8; a < 14; ++a) sum += std::sqrt(others[a].first);
  const auto s14 = signatures(14, sum / 14 * 1.207);
  if (count(s14, {4, 4, 4}) == 6 && count(s14, {6, 6, 6}) == 8) return StructureType::BCC;
  return StructureType::Other;
}

bool on_bounding_box(const Vector3d& p, const Vector3d& lo, const Vector3d& hi) {
  const double eps = 1e-9 * kD;
  for (int a = 0; a < 3; ++a)
    if (std::abs(p[a] - lo[a]) < eps || std::abs(p[a] - hi[a]) < eps) return true;
  return false;
}

TEST(AdaptiveCna, PerfectFccInteriorIsFccSurfaceIsOther) {
  const auto points = test::fcc_block(kD, 6);  // 1099 sites
  const CnaResult r = adaptive_cna(points, 1);
  ASSERT_EQ(r.types.size(), points.size());
  const Vector3d lo = Vector3d::Zero(), hi = Vector3d::Constant(6 * std::sqrt(2.0) * kD);
  int surface = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    // Every site off the block's faces has its full 12-neighbour shell.
    const bool on_surface = on_bounding_box(points[i], lo, hi);
    surface += on_surface;
    EXPECT_EQ(r.types[i], on_surface ? StructureType::Other : StructureType::FCC) << "site " << i;
  }
  EXPECT_EQ(r.counts[static_cast<int>(StructureType::FCC)],
            static_cast<int>(points.size()) - surface);
  EXPECT_EQ(r.counts[static_cast<int>(StructureType::Other)], surface);
}

TEST(AdaptiveCna, PerfectHcpInteriorIsHcp) {
  const auto points = test::hcp_block(kD, 10, 8);
  const CnaResult r = adaptive_cna(points, 1);
  const auto inner = interior(points, kD, 12);
  ASSERT_GT(inner.size(), 200u);
  for (size_t i : inner) EXPECT_EQ(r.types[i], StructureType::HCP) << "site " << i;
  EXPECT_EQ(r.counts[static_cast<int>(StructureType::FCC)], 0);
  EXPECT_EQ(r.counts[static_cast<int>(StructureType::HCP)], static_cast<int>(inner.size()));
}

TEST(AdaptiveCna, PerfectBccInteriorIsBcc) {
  const double a = 2 / std::sqrt(3.0) * kD;  // first shell at d
  const auto points = test::bcc_block(a, 7);
  const CnaResult r = adaptive_cna(points, 1);
  // 8 neighbours at sqrt(3)/2 a, 6 at a: all 14 within 1.01 a.
  const auto inner = interior(points, a, 14);
  ASSERT_GT(inner.size(), 300u);
  for (size_t i : inner) EXPECT_EQ(r.types[i], StructureType::BCC) << "site " << i;
  EXPECT_EQ(r.counts[static_cast<int>(StructureType::BCC)], static_cast<int>(inner.size()));
  EXPECT_EQ(r.counts[static_cast<int>(StructureType::FCC)], 0);
}

TEST(AdaptiveCna, IcosahedronCentreIsIco) {
  const auto points = test::icosahedral_cluster(kD);
  const CnaResult r = adaptive_cna(points, 1);
  EXPECT_EQ(r.types[0], StructureType::ICO);
  for (size_t i = 1; i < points.size(); ++i) EXPECT_EQ(r.types[i], StructureType::Other) << i;
  EXPECT_EQ(r.counts[static_cast<int>(StructureType::ICO)], 1);
}

TEST(AdaptiveCna, MatchesThePlainReferenceExactly) {
  // Perturbed lattices of every kind, near and past the noise where a-CNA gives up, and a
  // random packing: every particle's type must equal the plain reference's.
  const double a_bcc = 2 / std::sqrt(3.0) * kD;
  std::vector<std::vector<Vector3d>> cases;
  for (double noise : {0.0, 0.03, 0.06, 0.09})
    cases.push_back(test::with_noise(test::fcc_block(kD, 4), noise * kD, 21));
  for (double noise : {0.0, 0.03, 0.06})
    cases.push_back(test::with_noise(test::hcp_block(kD, 7, 6), noise * kD, 22));
  for (double noise : {0.0, 0.02, 0.05})
    cases.push_back(test::with_noise(test::bcc_block(a_bcc, 5), noise * kD, 23));
  for (double noise : {0.0, 0.05})
    cases.push_back(test::with_noise(test::icosahedral_cluster(kD), noise * kD, 24));
  cases.push_back(test::random_sequential_addition(kD, 8 * kD, 0.3, 200'000, 25));
  StructureCounts seen{};
  for (size_t c = 0; c < cases.size(); ++c) {
    const CnaResult r = adaptive_cna(cases[c], 1);
    for (size_t i = 0; i < cases[c].size(); ++i) {
      EXPECT_EQ(r.types[i], reference_cna(cases[c], i)) << "case " << c << " particle " << i;
      ++seen[static_cast<int>(r.types[i])];
    }
  }
  for (int t = 0; t < kStructureTypeCount; ++t)
    EXPECT_GT(seen[t], 0) << to_string(StructureType(t));
}

TEST(AdaptiveCna, KernelNeedsTwelveNeighbours) {
  const auto ico = test::icosahedral_cluster(kD);
  std::vector<Vector3d> deltas(ico.begin() + 1, ico.end());
  EXPECT_EQ(classify_cna_neighbourhood(deltas.data(), 12), StructureType::ICO);
  EXPECT_EQ(classify_cna_neighbourhood(deltas.data(), 11), StructureType::Other);
  EXPECT_EQ(classify_cna_neighbourhood(deltas.data(), 0), StructureType::Other);
}

TEST(AdaptiveCna, FccWithNoiseOfTwoPercentStaysFcc) {
  // The check: Gaussian noise of 0.02 d per coordinate keeps it FCC. a-CNA's cutoff
  // sits 0.21 d from both shells, ~6 sigma of a neighbour distance's spread (sqrt 2 x 0.02 d).
  const auto perfect = test::fcc_block(kD, 8);
  const auto inner = interior(perfect, kD, 12);
  const auto noisy = test::with_noise(perfect, 0.02 * kD, 7);
  const CnaResult r = adaptive_cna(noisy, 1);
  int fcc = 0;
  for (size_t i : inner) fcc += r.types[i] == StructureType::FCC;
  EXPECT_GT(fcc, 0.95 * inner.size()) << fcc << " of " << inner.size();
}

TEST(AdaptiveCna, RandomSequentialAdditionIsRarelyFcc) {
  const double side = 14 * kD;
  const auto points = test::random_sequential_addition(kD, side, 0.35, 4'000'000, 11);
  const double fraction = points.size() * M_PI * kD * kD * kD / 6 / (side * side * side);
  ASSERT_GT(fraction, 0.33);  // close to the target; RSA saturates at 0.384
  const CnaResult r = adaptive_cna(points, 1);
  const int fcc = r.counts[static_cast<int>(StructureType::FCC)];
  const int hcp = r.counts[static_cast<int>(StructureType::HCP)];
  EXPECT_LT(fcc, 0.05 * points.size()) << fcc << " of " << points.size();
  EXPECT_LT(fcc + hcp, 0.05 * points.size());
}

TEST(AdaptiveCna, InvariantUnderRotationAndTranslation) {
  // A noisy crystal (no distance ties) and a random packing together, so all five outcomes
  // the data holds are exercised; round-off from the transform is ~1e-16 relative.
  auto points = test::with_noise(test::fcc_block(kD, 6), 0.03 * kD, 3);
  for (const Vector3d& p : test::random_sequential_addition(kD, 8 * kD, 0.3, 200'000, 5))
    points.push_back(p + Vector3d(20 * kD, 0, 0));
  const CnaResult before = adaptive_cna(points, 1);
  ASSERT_GT(before.counts[static_cast<int>(StructureType::FCC)], 300);

  const Eigen::Matrix3d rot =
      Eigen::AngleAxisd(0.7, Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const Vector3d shift(0.31, -1.7, 4.2);  // metres: far from the origin on purpose
  std::vector<Vector3d> moved;
  for (const Vector3d& p : points) moved.push_back(rot * p + shift);
  const CnaResult after = adaptive_cna(moved, 1);
  EXPECT_EQ(before.types, after.types);
  EXPECT_EQ(before.counts, after.counts);
}

TEST(AdaptiveCna, PerfectLatticeSurvivesRotation) {
  const auto points = test::fcc_block(kD, 5);
  const CnaResult before = adaptive_cna(points, 1);
  const Eigen::Matrix3d rot =
      Eigen::AngleAxisd(1.1, Vector3d(0.3, 1, 2).normalized()).toRotationMatrix();
  std::vector<Vector3d> moved;
  for (const Vector3d& p : points) moved.push_back(rot * p);
  EXPECT_EQ(before.types, adaptive_cna(moved, 1).types);
}

TEST(AdaptiveCna, MovingOneParticleChangesOnlyItsNeighbourhood) {
  auto points = test::fcc_block(kD, 6);
  const CnaResult before = adaptive_cna(points, 1);
  const size_t moved = points.size() / 2;  // the centre site
  ASSERT_EQ(before.types[moved], StructureType::FCC);
  points[moved] += Vector3d(0.2, 0.15, -0.1) * kD;
  const CnaResult after = adaptive_cna(points, 1);
  EXPECT_NE(after.types[moved], StructureType::FCC);
  int changed = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (before.types[i] == after.types[i]) continue;
    ++changed;
    // Only particles with the moved one among their 14 nearest can change: within sqrt 2 d.
    EXPECT_LE((points[i] - points[moved]).norm(), 1.5 * kD) << "site " << i;
  }
  EXPECT_GE(changed, 1);
}

TEST(AdaptiveCna, ThreadCountDoesNotChangeTheResult) {
  // 62 500 particles: enough for three workers of >= 20 000.
  const auto points = test::with_noise(test::fcc_block(kD, 24), 0.04 * kD, 9);
  const CnaResult one = adaptive_cna(points, 1);
  const CnaResult three = adaptive_cna(points, 3);
  EXPECT_EQ(one.types, three.types);
  EXPECT_EQ(one.counts, three.counts);
}

TEST(AdaptiveCna, CountsAddUp) {
  auto points = test::with_noise(test::fcc_block(kD, 5), 0.05 * kD, 1);
  const auto ico = test::icosahedral_cluster(kD);
  for (const Vector3d& p : ico) points.push_back(p + Vector3d(-10 * kD, 0, 0));
  const CnaResult r = adaptive_cna(points, 1);
  EXPECT_EQ(std::accumulate(r.counts.begin(), r.counts.end(), 0), static_cast<int>(points.size()));
  StructureCounts tally{};
  for (StructureType t : r.types) ++tally[static_cast<int>(t)];
  EXPECT_EQ(tally, r.counts);
  EXPECT_EQ(count_structures(r.types), r.counts);

  // Restricted counts: every other particle.
  std::vector<bool> include(points.size());
  StructureCounts half{};
  for (size_t i = 0; i < points.size(); ++i) {
    include[i] = i % 2 == 0;
    if (include[i]) ++half[static_cast<int>(r.types[i])];
  }
  EXPECT_EQ(count_structures(r.types, include), half);
  EXPECT_THROW(count_structures(r.types, std::vector<bool>(3, true)), std::invalid_argument);
}

TEST(AdaptiveCna, EmptyAndTinyInputs) {
  EXPECT_TRUE(adaptive_cna({}).types.empty());
  const CnaResult r = adaptive_cna({Vector3d::Zero(), Vector3d(kD, 0, 0)});
  EXPECT_EQ(r.types, std::vector<StructureType>(2, StructureType::Other));
  EXPECT_EQ(r.counts[0], 2);
}

}  // namespace
}  // namespace packsim
