// Cube alignment: cubic misorientation, orientation clustering, cubatic order and the
// position check, on synthetic simple-cubic packings built here (no fixtures).
#include "analysis/cube_alignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "geometry/table1.h"
#include "scenario/scenario_spec.h"

namespace packsim {
namespace {

using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRad = kPi / 180.0;

// The largest cubic misorientation (Mackenzie, Biometrika 45, 229 (1958)): 62.80 deg, the
// angle whose half-cosine is (2 + sqrt 2) / 4. Derived by hand for a 90 deg turn about a
// <011> axis in the test below.
const double kMaxMisorientationRad = 2.0 * std::acos((2.0 + std::sqrt(2.0)) / 4.0);

Vector3d random_unit_vector(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vector3d v;
  do v = Vector3d(g(rng), g(rng), g(rng));
  while (v.norm() < 1e-6);
  return v.normalized();
}

// Uniform on SO(3): a normalised 4D Gaussian is uniform on S^3 (Shoemake's argument).
// Not Quaterniond::UnitRandom, which draws from std::rand and so has no seed of ours.
Quaterniond uniform_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  return q.normalized();
}

Quaterniond turn(double angle_deg, const Vector3d& axis) {
  return Quaterniond(AngleAxisd(angle_deg * kRad, axis.normalized()));
}

// An arbitrary lattice frame: no axis along a world axis, so nothing works by coincidence.
const Quaterniond kFrame = turn(40.0, Vector3d(1, 2, 3));

// n^3 cubes of edge `edge` on the simple-cubic lattice of `frame` from `origin`; cube i
// gets orientation frame * body_turn(i).
template <class BodyTurn>
Snapshot lattice_packing(const Quaterniond& frame, int n, double edge, const Vector3d& origin,
                         BodyTurn body_turn) {
  Snapshot s;
  const Matrix3d r = frame.toRotationMatrix();
  int id = 1;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        ParticleRecord p;
        p.id = id;
        p.position_m = origin + r * Vector3d(i, j, k) * edge;
        p.orientation = frame * body_turn(id - 1);
        p.half_extents_m = Vector3d::Constant(edge / 2);
        s.particles.push_back(p);
        ++id;
      }
  return s;
}

Snapshot aligned_lattice(const Quaterniond& frame, int n, double edge, const Vector3d& origin) {
  return lattice_packing(frame, n, edge, origin, [](int) { return Quaterniond::Identity(); });
}

std::vector<Quaterniond> orientations_of(const Snapshot& s) {
  std::vector<Quaterniond> q;
  for (const ParticleRecord& p : s.particles) q.push_back(p.orientation);
  return q;
}
std::vector<Vector3d> centres_of(const Snapshot& s) {
  std::vector<Vector3d> c;
  for (const ParticleRecord& p : s.particles) c.push_back(p.position_m);
  return c;
}

// Brute force, independent of the library's fast path: min over the 24 of the AngleAxis
// angle of a^-1 b s.
double brute_misorientation_rad(const Quaterniond& a, const Quaterniond& b) {
  double best = 10;
  for (const Quaterniond& s : cubic_symmetry_rotations()) {
    AngleAxisd aa(a.conjugate() * b * s);
    best = std::min(best, std::min(aa.angle(), 2 * kPi - aa.angle()));
  }
  return best;
}

constexpr double kEdge = 0.01;  // 1 cm dice
const Vector3d kOrigin(0.013, -0.021, 0.004);

// ---- symmetry group and misorientation -------------------------------------------------

TEST(CubicSymmetry, TwentyFourDistinctProperSignedPermutationsClosedUnderProduct) {
  const auto& syms = cubic_symmetry_rotations();
  ASSERT_EQ(syms.size(), 24u);
  EXPECT_NEAR(syms[0].angularDistance(Quaterniond::Identity()), 0.0, 1e-15);
  auto index_of = [&](const Quaterniond& q) {
    for (size_t k = 0; k < syms.size(); ++k)
      if (std::abs(std::abs(q.coeffs().dot(syms[k].coeffs())) - 1) < 1e-12) return int(k);
    return -1;
  };
  for (size_t k = 0; k < syms.size(); ++k) {
    const Matrix3d m = syms[k].toRotationMatrix();
    EXPECT_NEAR(m.determinant(), 1.0, 1e-12);
    // A signed permutation: every entry 0 or +-1, so it maps the cube's axes onto axes.
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        const double e = std::abs(m(r, c));
        EXPECT_TRUE(e < 1e-12 || std::abs(e - 1) < 1e-12) << "rotation " << k;
      }
    EXPECT_EQ(index_of(syms[k]), int(k)) << "duplicate rotation " << k;
    for (const Quaterniond& t : syms) EXPECT_GE(index_of(syms[k] * t), 0) << "not closed";
  }
}

TEST(CubicMisorientation, BodySymmetriesGiveZero) {
  // 90 deg about each body axis, 120 deg about body diagonals, 180 deg about a face
  // diagonal: the same cube. Exact up to round-off (the atan2 form keeps ~1e-16 near 0).
  std::mt19937 rng(7);
  const std::vector<Quaterniond> body = {turn(90, {1, 0, 0}),   turn(90, {0, 1, 0}),
                                         turn(-90, {0, 0, 1}),  turn(120, {1, 1, 1}),
                                         turn(240, {1, -1, 1}), turn(180, {1, 1, 0})};
  for (int trial = 0; trial < 20; ++trial) {
    const Quaterniond a = uniform_rotation(rng);
    for (const Quaterniond& s : body) {
      EXPECT_NEAR(cubic_misorientation_rad(a, a * s), 0.0, 1e-12);
      EXPECT_NEAR(cubic_misorientation_rad(a * s, a), 0.0, 1e-12);
    }
  }
}

TEST(CubicMisorientation, WorldRotationIsNoSymmetry) {
  // a = 45 deg about x; b = a turned 90 deg about the world z. a^-1 b is 90 deg about
  // a^-1 z = (0, 1, 1)/sqrt2: quaternion (1/sqrt2, 0, 1/2, 1/2), whose best symmetric |w| is
  // (1/sqrt2 + 1/2)/sqrt2 = (2 + sqrt2)/4: the largest misorientation there is, 62.80 deg.
  // Applying the symmetry in the world frame instead would give 0.
  const Quaterniond a = turn(45, {1, 0, 0});
  const Quaterniond b = turn(90, {0, 0, 1}) * a;
  EXPECT_NEAR(cubic_misorientation_rad(a, b), kMaxMisorientationRad, 1e-12);
  EXPECT_NEAR(kMaxMisorientationRad / kRad, 62.7994, 1e-4);
}

TEST(CubicMisorientation, MatchesBruteForceAndIsAMetricOfTheCube) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const Quaterniond a = uniform_rotation(rng), b = uniform_rotation(rng), g = uniform_rotation(rng);
    const double m = cubic_misorientation_rad(a, b);
    // AngleAxis goes through acos: ~1e-8 rad near 0, far better elsewhere.
    EXPECT_NEAR(m, brute_misorientation_rad(a, b), 1e-9);
    EXPECT_NEAR(cubic_misorientation_rad(b, a), m, 1e-12);
    EXPECT_NEAR(cubic_misorientation_rad(g * a, g * b), m, 1e-12);  // common world rotation
    EXPECT_LE(m, kMaxMisorientationRad + 1e-12);
    // Quaternions of either sign and not quite unit length are the same rotation.
    Quaterniond b2;
    b2.coeffs() = -1.0000001 * b.coeffs();
    EXPECT_NEAR(cubic_misorientation_rad(a, b2), m, 1e-12);
  }
}

TEST(CubicMisorientation, SmallTurnsKeepTheirAngle) {
  // Below 45 deg every turn lies inside the cubic fundamental zone (its nearest faces, the
  // <100> ones, are at tan(theta/2) = sqrt2 - 1), so the reduced angle is the turn itself.
  std::mt19937 rng(3);
  for (double deg : {1e-7, 0.01, 1.0, 2.0, 20.0, 44.0}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Quaterniond a = uniform_rotation(rng);
      const Quaterniond b = a * turn(deg, random_unit_vector(rng));
      EXPECT_NEAR(cubic_misorientation_rad(a, b), deg * kRad, 1e-12) << deg << " deg";
    }
  }
}

TEST(CubicMisorientation, ClosestEquivalentIsNearestAndSignAligned) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const Quaterniond ref = uniform_rotation(rng), q = uniform_rotation(rng);
    const Quaterniond e = closest_cubic_equivalent(ref, q);
    EXPECT_GE(ref.coeffs().dot(e.coeffs()), 0.0);
    EXPECT_NEAR(ref.angularDistance(e), cubic_misorientation_rad(ref, q), 1e-9);
    EXPECT_NEAR(cubic_misorientation_rad(e, q), 0.0, 1e-12);  // the same cube
  }
}

// ---- clustering ---------------------------------------------------------------------------

TEST(OrientationClusters, FindTheGrainFrameWithoutBeingTold) {
  std::mt19937 rng(21);
  const Snapshot s = lattice_packing(kFrame, 6, kEdge, kOrigin,
                                     [&](int) { return turn(2.0, random_unit_vector(rng)); });
  const auto clusters = cluster_orientations(orientations_of(s));
  ASSERT_EQ(clusters.size(), 1u);
  // Pairs are at most 4 deg apart, inside the 5 deg tolerance: one grain of everyone. The
  // mean of 216 turns of 2 deg lies ~2/sqrt(216) = 0.14 deg from the frame; allow 1 deg.
  EXPECT_EQ(clusters[0].members.size(), 216u);
  EXPECT_LT(cubic_misorientation_rad(clusters[0].frame, kFrame) / kRad, 1.0);
}

TEST(OrientationClusters, SeparateTwoGrainsAndIgnoreStrays) {
  // Grain A: 150 cubes at kFrame, grain B: 90 at kFrame turned 30 deg, both with 1.5 deg
  // noise (pairs within 3 deg, grains >= 27 deg apart); 12 random strays; all interleaved.
  std::mt19937 rng(99);
  const Quaterniond frame_b = kFrame * turn(30.0, Vector3d(1, 2, 0));
  std::vector<Quaterniond> q;
  std::vector<int> label;
  for (int i = 0; i < 252; ++i) {
    const int which = i % 21 == 20 ? 2 : (i % 5 < 3 ? 0 : 1);
    label.push_back(which);
    if (which == 2) q.push_back(uniform_rotation(rng));
    else q.push_back((which == 0 ? kFrame : frame_b) * turn(1.5, random_unit_vector(rng)));
  }
  ASSERT_EQ(std::count(label.begin(), label.end(), 0), 144);
  ASSERT_EQ(std::count(label.begin(), label.end(), 1), 96);
  const auto clusters = cluster_orientations(q);
  ASSERT_GE(clusters.size(), 2u);
  for (int c = 0; c < 2; ++c) {
    SCOPED_TRACE("grain " + std::to_string(c));
    std::set<int> expected;
    for (int i = 0; i < int(q.size()); ++i)
      if (label[i] == c) expected.insert(i);
    EXPECT_EQ(std::set<int>(clusters[c].members.begin(), clusters[c].members.end()), expected);
    EXPECT_LT(cubic_misorientation_rad(clusters[c].frame, c == 0 ? kFrame : frame_b) / kRad, 1.0);
  }
  for (size_t c = 2; c < clusters.size(); ++c) EXPECT_GE(clusters[c].members.size(), 2u);
}

TEST(OrientationClusters, SingleCubeAndEmptyInput) {
  EXPECT_TRUE(cluster_orientations({}).empty());
  const auto one = cluster_orientations({kFrame});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].members, std::vector<int>{0});
  EXPECT_NEAR(cubic_misorientation_rad(one[0].frame, kFrame), 0.0, 1e-12);
}

// ---- cubatic order ------------------------------------------------------------------------

TEST(CubaticOrder, ClosedFormsForAlignedCubes) {
  // One orientation, n in the body frame: P4 = (35 sum n_a^4 - 21) / 14. Body axis: 1;
  // face diagonal: sum = 1/2, P4 = -1/4; body diagonal: sum = 1/3, P4 = -2/3.
  const std::vector<Quaterniond> q(10, kFrame);
  const Matrix3d r = kFrame.toRotationMatrix();
  EXPECT_NEAR(cubatic_p4_along(q, r * Vector3d(0, 1, 0)), 1.0, 1e-12);
  EXPECT_NEAR(cubatic_p4_along(q, r * Vector3d(1, 0, 1)), -0.25, 1e-12);
  EXPECT_NEAR(cubatic_p4_along(q, r * Vector3d(1, -1, 1)), -2.0 / 3.0, 1e-12);
}

TEST(CubaticOrder, PerfectAlignmentGivesOne) {
  // Symmetry-equivalent orientations are the same cube, so mix them in.
  std::vector<Quaterniond> q;
  for (int i = 0; i < 100; ++i) q.push_back(kFrame * cubic_symmetry_rotations()[i % 24]);
  const CubaticOrder order = cubatic_order(q);  // from the grid alone, no start directions
  EXPECT_NEAR(order.p4, 1.0, 1e-9);
  const Vector3d body_n = kFrame.conjugate() * order.director;  // a body axis
  EXPECT_NEAR(body_n.cwiseAbs().maxCoeff(), 1.0, 1e-9);
}

TEST(CubaticOrder, RandomOrientationsGiveNearlyZero) {
  // 2000 uniform rotations: P4(n) has zero mean over the sphere, so its maximum is >= 0 and
  // only the O(1/sqrt N) noise lifts it (~0.02 here).
  std::mt19937 rng(12345);
  std::vector<Quaterniond> q;
  for (int i = 0; i < 2000; ++i) q.push_back(uniform_rotation(rng));
  const CubaticOrder order = cubatic_order(q);
  EXPECT_GE(order.p4, 0.0);
  EXPECT_LT(order.p4, 0.1);
}

TEST(CubaticOrder, MaximumMatchesADenseSearch) {
  // Two populations with no common axis (kFrame, and kFrame turned so a body diagonal takes
  // the place of an axis) plus 10 deg noise: the maximum has no closed form, so compare with
  // cubatic_p4_along (computed from the definition, not the tensor) on 40000 directions.
  std::mt19937 rng(8);
  const Quaterniond tilted = kFrame * Quaterniond::FromTwoVectors(Vector3d(1, 1, 1), Vector3d(0, 0, 1));
  std::vector<Quaterniond> q;
  for (int i = 0; i < 30; ++i) q.push_back((i % 3 ? kFrame : tilted) * turn(10, random_unit_vector(rng)));
  const CubaticOrder order = cubatic_order(q);
  EXPECT_NEAR(cubatic_p4_along(q, order.director), order.p4, 1e-12);
  double dense = -1;
  const int m = 40000;
  for (int k = 0; k < m; ++k) {
    const double z = 1 - (k + 0.5) / m * 2, r = std::sqrt(1 - z * z), phi = k * kPi * (3 - std::sqrt(5.0));
    dense = std::max(dense, cubatic_p4_along(q, Vector3d(r * std::cos(phi), r * std::sin(phi), z)));
  }
  // Never below the dense grid; above it by at most the grid's miss at a smooth maximum:
  // spacing ~sqrt(4 pi / 40000) = 0.018 rad, curvature of P4 ~ 20 -> ~3e-3.
  EXPECT_GE(order.p4, dense - 1e-12);
  EXPECT_LE(order.p4, dense + 5e-3);
  EXPECT_GT(order.p4, 0.2);  // clearly ordered, clearly not one grain
  EXPECT_LT(order.p4, 0.9);
}

TEST(LocalCubatic, PerfectLatticeGivesOne) {
  const Snapshot s = lattice_packing(kFrame, 6, kEdge, kOrigin,
                                     [](int i) { return cubic_symmetry_rotations()[i % 24]; });
  const auto local = local_cubatic_order(centres_of(s), orientations_of(s), 1.5 * kEdge);
  ASSERT_EQ(local.size(), 216u);
  for (double v : local) EXPECT_NEAR(v, 1.0, 1e-12);
}

TEST(LocalCubatic, TurningOneCubeChangesOnlyItsNeighbourhood) {
  // Cube (3,3,3) turned 30 deg about its body z: c = R_z(30), sum c^4 = 2 (9/16 + 1/16) + 1
  // = 9/4, pair value (35 * 9/4 - 63) / 42 = 3/8. Its 18 neighbours within 1.5 edges (6
  // faces, 12 edges) each see 17 aligned pairs and that one.
  const int n = 6, turned = (3 * n + 3) * n + 3;
  const Snapshot s = lattice_packing(kFrame, n, kEdge, kOrigin, [&](int i) {
    return i == turned ? turn(30, {0, 0, 1}) : Quaterniond::Identity();
  });
  const auto centres = centres_of(s);
  const auto local = local_cubatic_order(centres, orientations_of(s), 1.5 * kEdge);
  EXPECT_NEAR(local[turned], 3.0 / 8.0, 1e-12);
  int neighbours = 0;
  for (int i = 0; i < int(local.size()); ++i) {
    if (i == turned) continue;
    const bool near = (centres[i] - centres[turned]).norm() < 1.5 * kEdge;
    neighbours += near;
    EXPECT_NEAR(local[i], near ? (17.0 + 3.0 / 8.0) / 18.0 : 1.0, 1e-12) << "cube " << i;
  }
  EXPECT_EQ(neighbours, 18);
}

TEST(LocalCubatic, LoneCubeGetsZeroAndRandomPairsAverageZero) {
  const auto lone = local_cubatic_order({Vector3d(0, 0, 0), Vector3d(3 * kEdge, 0, 0)},
                                        {kFrame, kFrame}, 1.5 * kEdge);
  EXPECT_EQ(lone, (std::vector<double>{0.0, 0.0}));
  // Random orientations on the lattice: each pair value has mean 0; 216 x 18 / 2 pairs.
  std::mt19937 rng(4);
  const Snapshot s = lattice_packing(Quaterniond::Identity(), 6, kEdge, kOrigin,
                                     [&](int) { return uniform_rotation(rng); });
  const auto local = local_cubatic_order(centres_of(s), orientations_of(s), 1.5 * kEdge);
  double mean = 0;
  for (double v : local) mean += v / local.size();
  EXPECT_LT(std::abs(mean), 0.05);
}

// ---- the whole analysis -------------------------------------------------------------------

TEST(CubeAlignment, SmallTurnsOnTheLatticeAreAligned) {
  std::mt19937 rng(1);
  const Snapshot s = lattice_packing(kFrame, 6, kEdge, kOrigin,
                                     [&](int) { return turn(2.0, random_unit_vector(rng)); });
  for (bool told : {true, false}) {
    SCOPED_TRACE(told ? "told" : "found");
    const CubeAlignment a =
        analyze_cube_alignment(s, kEdge, told ? std::optional(kFrame) : std::nullopt, nullptr);
    ASSERT_EQ(a.misorientation_deg.size(), 216u);
    EXPECT_EQ(a.aligned_fraction_5deg, 1.0);
    EXPECT_EQ(a.aligned_fraction_10deg, 1.0);
    EXPECT_EQ(a.on_node_fraction, 1.0);
    EXPECT_EQ(a.vacancies, 0);
    EXPECT_EQ(a.frame_was_found, !told);
    EXPECT_LT(cubic_misorientation_rad(a.reference_frame, kFrame) / kRad, 1.0);
    if (told) {
      for (double m : a.misorientation_deg) EXPECT_NEAR(m, 2.0, 1e-9);
      EXPECT_GE(a.found_vs_told_deg, 0.0);
      EXPECT_LT(a.found_vs_told_deg, 1.0);
    } else {
      EXPECT_EQ(a.found_vs_told_deg, -1.0);
    }
    // Turns of 2 deg: sum c^4 per axis ~ 1 - 2 theta^2 -> P4 ~ 1 - 5 theta^2 = 0.994.
    EXPECT_GT(a.cubatic_p4, 0.98);
    EXPECT_LE(a.cubatic_p4, 1.0);
    for (double v : a.local_p4) EXPECT_GT(v, 0.97);
  }
}

TEST(CubeAlignment, TwentyDegreeTurnsAreNotAligned) {
  std::mt19937 rng(2);
  const Snapshot s = lattice_packing(kFrame, 6, kEdge, kOrigin,
                                     [&](int) { return turn(20.0, random_unit_vector(rng)); });
  const CubeAlignment a = analyze_cube_alignment(s, kEdge, kFrame, nullptr);
  for (double m : a.misorientation_deg) EXPECT_NEAR(m, 20.0, 1e-9);
  EXPECT_EQ(a.aligned_fraction_5deg, 0.0);
  EXPECT_EQ(a.aligned_fraction_10deg, 0.0);
  EXPECT_EQ(a.on_node_fraction, 0.0);  // on the nodes, but not aligned
  EXPECT_LT(a.cubatic_p4, 0.8);
}

TEST(CubeAlignment, SymmetryEquivalentTurnsCountAsAligned) {
  const std::vector<Quaterniond> body = {Quaterniond::Identity(), turn(90, {1, 0, 0}),
                                         turn(120, {1, 1, 1}), turn(90, {0, 0, 1}),
                                         turn(240, {-1, 1, 1})};
  const Snapshot s = lattice_packing(kFrame, 6, kEdge, kOrigin, [&](int i) { return body[i % 5]; });
  for (bool told : {true, false}) {
    SCOPED_TRACE(told ? "told" : "found");
    const CubeAlignment a =
        analyze_cube_alignment(s, kEdge, told ? std::optional(kFrame) : std::nullopt, nullptr);
    for (double m : a.misorientation_deg) EXPECT_NEAR(m, 0.0, 1e-9);
    EXPECT_EQ(a.aligned_fraction_5deg, 1.0);
    EXPECT_EQ(a.aligned_fraction_10deg, 1.0);
    EXPECT_EQ(a.on_node_fraction, 1.0);
    EXPECT_NEAR(a.cubatic_p4, 1.0, 1e-9);
    for (double v : a.local_p4) EXPECT_NEAR(v, 1.0, 1e-12);
    if (told) {
      EXPECT_NEAR(a.found_vs_told_deg, 0.0, 1e-9);
    }
  }
}

TEST(CubeAlignment, ToldFrameOffByThirtyDegreesIsReported) {
  // The cubes agree with each other, not with the container: every cube is 30 deg off the
  // told frame, and the clustering says so.
  const Snapshot s = aligned_lattice(kFrame, 5, kEdge, kOrigin);
  const Quaterniond told = kFrame * turn(30, {0, 0, 1});
  const CubeAlignment a = analyze_cube_alignment(s, kEdge, told, nullptr);
  EXPECT_NEAR(a.found_vs_told_deg, 30.0, 1e-9);
  EXPECT_EQ(a.aligned_fraction_10deg, 0.0);
  EXPECT_NEAR(a.cubatic_p4, 1.0, 1e-9);  // P4 needs no frame
}

TEST(CubeAlignment, OnNodeFractionDropsForDisplacedCubes) {
  // Every 4th cube, and the lowest one (a candidate anchor), moved 0.3 edge in a random
  // direction: 0.3 edge from its node (no component reaches the half-cell), the others
  // exactly on theirs once the anchor vote has skipped the displaced bottom cube.
  std::mt19937 rng(6);
  Snapshot s = aligned_lattice(kFrame, 6, kEdge, kOrigin);
  int lowest = 0;
  for (int i = 0; i < int(s.particles.size()); ++i)
    if (s.particles[i].position_m.z() < s.particles[lowest].position_m.z()) lowest = i;
  std::vector<bool> moved(s.particles.size(), false);
  int n_moved = 0;
  for (int i = 0; i < int(s.particles.size()); ++i) {
    if (i % 4 != 1 && i != lowest) continue;
    s.particles[i].position_m += 0.3 * kEdge * random_unit_vector(rng);
    moved[i] = true;
    ++n_moved;
  }
  ASSERT_TRUE(moved[lowest]);
  const CubeAlignment a = analyze_cube_alignment(s, kEdge, kFrame, nullptr);
  EXPECT_EQ(a.aligned_fraction_10deg, 1.0);
  EXPECT_NEAR(a.on_node_fraction, double(216 - n_moved) / 216, 1e-12);
  for (int i = 0; i < 216; ++i) EXPECT_NEAR(a.node_distance_edge[i], moved[i] ? 0.3 : 0.0, 1e-9);
  EXPECT_EQ(a.vacancies, 0);  // not counted without a container lattice
}

TEST(CubeAlignment, SurvivesRotationAndTranslationOfThePacking) {
  std::mt19937 rng(10);
  Snapshot s = lattice_packing(kFrame, 5, kEdge, kOrigin,
                               [&](int i) { return turn(i % 7 == 0 ? 15.0 : 3.0, random_unit_vector(rng)); });
  s.particles[17].position_m += Vector3d(0.2, -0.1, 0.05) * kEdge;
  const Quaterniond w = turn(70, {-1, 0.5, 2});
  const Vector3d shift(1.5, -2.0, 0.7);
  Snapshot moved = s;
  for (ParticleRecord& p : moved.particles) {
    p.position_m = w * p.position_m + shift;
    p.orientation = w * p.orientation;
  }
  const CubeAlignment a = analyze_cube_alignment(s, kEdge, kFrame, nullptr);
  const CubeAlignment b = analyze_cube_alignment(moved, kEdge, w * kFrame, nullptr);
  EXPECT_EQ(a.aligned_fraction_5deg, b.aligned_fraction_5deg);
  EXPECT_EQ(a.aligned_fraction_10deg, b.aligned_fraction_10deg);
  EXPECT_EQ(a.on_node_fraction, b.on_node_fraction);
  EXPECT_NEAR(a.cubatic_p4, b.cubatic_p4, 1e-9);
  EXPECT_NEAR(a.found_vs_told_deg, b.found_vs_told_deg, 1e-9);
  for (size_t i = 0; i < s.particles.size(); ++i) {
    EXPECT_NEAR(a.misorientation_deg[i], b.misorientation_deg[i], 1e-9);
    EXPECT_NEAR(a.local_p4[i], b.local_p4[i], 1e-9);
    EXPECT_NEAR(a.node_distance_edge[i], b.node_distance_edge[i], 1e-9);
  }
}

TEST(CubeAlignment, EmptyPackingGivesZeros) {
  const CubeAlignment a = analyze_cube_alignment(Snapshot{}, kEdge, std::nullopt, nullptr);
  EXPECT_TRUE(a.misorientation_deg.empty());
  EXPECT_TRUE(a.local_p4.empty());
  EXPECT_EQ(a.aligned_fraction_10deg, 0.0);
  EXPECT_EQ(a.cubatic_p4, 0.0);
  EXPECT_TRUE(a.frame_was_found);
}

// A hand-built container lattice (independent of ideal_lattice()): 5 x 5 x 5 simple-cubic
// nodes of spacing kEdge in the world axes from (1,1,1) kEdge/2, layered by height, each node
// covered by the one straight above it.
IdealLattice hand_lattice(int n) {
  IdealLattice l;
  l.spacing_m = kEdge;
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        l.nodes_m.push_back((Vector3d(i, j, k) + Vector3d::Constant(0.5)) * kEdge);
        l.layer.push_back(k + 1);
        l.above.push_back(k + 1 < n ? std::vector<int>{int(l.nodes_m.size()) - 1 + n * n} : std::vector<int>{});
      }
    l.layer_size.push_back(n * n);
  }
  return l;
}

TEST(CubeAlignment, ContainerLatticeGivesNodesAndVacancies) {
  // All 125 nodes filled except three buried ones (layers 2, 3, 4: 3 vacancies); two top
  // cubes 0.3 edge off their node (not on node; top-layer holes bury nothing); two cubes on
  // lower nodes turned 20 deg (they occupy their node but are not aligned).
  const IdealLattice lattice = hand_lattice(5);
  const std::set<int> removed = {(1 * 5 + 2) * 5 + 2, (2 * 5 + 1) * 5 + 3, (3 * 5 + 3) * 5 + 1};
  const std::set<int> displaced = {4 * 25 + 7, 4 * 25 + 18}, turned = {30, 61};
  std::mt19937 rng(13);
  Snapshot s;
  std::vector<int> node_of;
  for (int j = 0; j < int(lattice.nodes_m.size()); ++j) {
    if (removed.count(j)) continue;
    ParticleRecord p;
    p.position_m = lattice.nodes_m[j];
    if (displaced.count(j)) p.position_m += 0.3 * kEdge * random_unit_vector(rng);
    if (turned.count(j)) p.orientation = turn(20, random_unit_vector(rng));
    s.particles.push_back(p);
    node_of.push_back(j);
  }
  const CubeAlignment a = analyze_cube_alignment(s, kEdge, Quaterniond::Identity(), &lattice);
  ASSERT_EQ(s.particles.size(), 122u);
  EXPECT_EQ(a.vacancies, 3);
  // The fit the vacancy list reads names exactly the removed nodes.
  EXPECT_EQ(std::set<int>(a.lattice_fit.vacant_nodes.begin(), a.lattice_fit.vacant_nodes.end()), removed);
  EXPECT_NEAR(a.aligned_fraction_10deg, 120.0 / 122, 1e-12);
  EXPECT_NEAR(a.on_node_fraction, 118.0 / 122, 1e-12);
  for (size_t i = 0; i < node_of.size(); ++i)
    EXPECT_NEAR(a.node_distance_edge[i], displaced.count(node_of[i]) ? 0.3 : 0.0, 1e-9);

  // The container's lattice, not the cubes' own, is the reference: shifted a quarter cell
  // off the nodes, the cubes are on no node of it, yet all on their own lattice.
  Snapshot shifted = aligned_lattice(Quaterniond::Identity(), 5, kEdge, Vector3d::Constant(0.75 * kEdge));
  EXPECT_EQ(analyze_cube_alignment(shifted, kEdge, Quaterniond::Identity(), &lattice).on_node_fraction, 0.0);
  EXPECT_EQ(analyze_cube_alignment(shifted, kEdge, Quaterniond::Identity(), nullptr).on_node_fraction, 1.0);
}

// ---- the corner ---------------------------------------------------------------------------

TEST(CornerLatticeFrame, ColumnsAreTheInwardWallNormals) {
  for (double a_m : {0.1, 2.0}) {
    const Tetrahedron t = trirectangular_corner(a_m);
    const Matrix3d r = corner_lattice_frame(a_m).toRotationMatrix();
    EXPECT_TRUE((r.transpose() * r).isApprox(Matrix3d::Identity(), 1e-12));
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    // Walls AMB, AMC, BMC and the vertex off each (the inward side).
    const std::array<std::array<Vector3d, 3>, 3> walls = {{{t.A, t.B, t.C}, {t.A, t.C, t.B}, {t.B, t.C, t.A}}};
    for (const auto& [p, q, off] : walls) {
      const Vector3d normal = (p - t.M).cross(q - t.M).normalized();
      int matches = 0;
      for (int c = 0; c < 3; ++c) {
        const Vector3d col = r.col(c);
        if (std::abs(std::abs(col.dot(normal)) - 1) > 1e-12) continue;
        ++matches;
        EXPECT_NEAR(col.dot(p - t.M), 0.0, 1e-12 * a_m);  // perpendicular to the wall
        EXPECT_NEAR(col.dot(q - t.M), 0.0, 1e-12 * a_m);
        EXPECT_GT(col.dot(off - t.M), 0.0);               // pointing into the corner
      }
      EXPECT_EQ(matches, 1);
    }
  }
}

TEST(CornerLatticeFrame, CubesOnTheCornerLatticeAreAlignedAndOnNode) {
  // The corner's own lattice (ideal_lattice, 5 {111} layers: 1 + 3 + 6 + 10 + 15 nodes),
  // every node filled by a cube turned 1 deg off the corner frame, except one in layer 2:
  // covered by its three neighbours above, it is the one vacancy.
  ContainerSpec corner;
  corner.kind = ContainerKind::Corner;
  corner.edge_m = 0.1;
  const double first_z = kEdge * std::sqrt(3.0) / 2, layer_dz = kEdge / std::sqrt(3.0);
  const auto lattice = ideal_lattice(corner, ParticleShape::Cube, kEdge, first_z + 4.5 * layer_dz);
  ASSERT_TRUE(lattice.has_value());
  ASSERT_EQ(lattice->nodes_m.size(), 35u);
  const Quaterniond frame = corner_lattice_frame(corner.edge_m);
  std::mt19937 rng(17);
  Snapshot s;
  bool skipped = false;
  for (size_t j = 0; j < lattice->nodes_m.size(); ++j) {
    if (lattice->layer[j] == 2 && !skipped) {
      skipped = true;
      continue;
    }
    ParticleRecord p;
    p.position_m = lattice->nodes_m[j];
    p.orientation = frame * turn(1.0, random_unit_vector(rng));
    s.particles.push_back(p);
  }
  const CubeAlignment a = analyze_cube_alignment(s, kEdge, frame, &*lattice);
  EXPECT_EQ(a.aligned_fraction_5deg, 1.0);
  EXPECT_EQ(a.on_node_fraction, 1.0);
  EXPECT_EQ(a.vacancies, 1);
  EXPECT_GE(a.found_vs_told_deg, 0.0);
  EXPECT_LT(a.found_vs_told_deg, 1.0);
  for (double m : a.misorientation_deg) EXPECT_NEAR(m, 1.0, 1e-9);
}

}  // namespace
}  // namespace packsim
