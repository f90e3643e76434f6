// The overlap and escape audit on hand-placed particles with known overlaps, and on the ideal
// HSP packing (paper Appendix 3), whose wall-touching spheres are known by counting.
#include "analysis/overlap_audit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "geometry/container_factory.h"
#include "geometry/convex_hull.h"
#include "geometry/hsp_lattice.h"

namespace packsim {
namespace {

using Eigen::Vector3d;

constexpr double kD = 0.005;  // m
constexpr double kR = kD / 2;
// Positions are ~0.05 m: round-off ~1e-17 m, i.e. ~1e-14 d; 1e-12 d leaves margin.
constexpr double kTol = 1e-12;

// Box x, y in [-0.05, 0.05], z in [0, 0.1].
Container box() {
  ContainerSpec spec;
  spec.kind = ContainerKind::Box;
  spec.size_m = {0.1, 0.1, 0.1};
  return build_container(spec, "");
}

// The same box as a closed mesh (top face removed by Container::from_mesh).
Container box_mesh() {
  std::vector<Vector3d> v;
  for (double x : {-0.05, 0.05})
    for (double y : {-0.05, 0.05})
      for (double z : {0.0, 0.1}) v.emplace_back(x, y, z);
  return Container::from_mesh("mesh", convex_hull_mesh(v));
}

ParticleRecord sphere(const Vector3d& c, double r = kR) {
  ParticleRecord p;
  p.position_m = c;
  p.radius_m = r;
  return p;
}

Snapshot snapshot_of(std::vector<ParticleRecord> particles) {
  Snapshot s;
  for (size_t i = 0; i < particles.size(); ++i) particles[i].id = static_cast<int>(i) + 1;
  s.particles = std::move(particles);
  return s;
}

TEST(OverlapAudit, TwoSpheresOverlappingByOnePercent) {
  const Snapshot s = snapshot_of({sphere({0, 0, 0.05}), sphere({0.99 * kD, 0, 0.05}),
                                  sphere({0.01, 0.01, 0.05})});  // a third, clear of both
  const OverlapAudit a = audit_overlaps(s, box(), kD);
  EXPECT_NEAR(a.max_overlap_d, 0.01, kTol);
  EXPECT_EQ(a.max_overlap_pair, (std::array<int, 2>{0, 1}));
  EXPECT_EQ(a.max_wall_overlap_d, 0.0);
  EXPECT_EQ(a.max_wall_overlap_particle, -1);
  EXPECT_EQ(a.escaped, 0);
  EXPECT_EQ(a.touching_wall, std::vector<bool>(3, false));
}

TEST(OverlapAudit, UnequalSpheresAndTheDeepestPair) {
  // r = 0.6 d and 0.3 d at 0.8 d: overlap 0.1 d; a second pair overlapping 0.05 d.
  const Snapshot s = snapshot_of({sphere({0.02, 0, 0.05}, 0.5 * kD), sphere({0, 0, 0.05}, 0.6 * kD),
                                  sphere({0.8 * kD, 0, 0.05}, 0.3 * kD),
                                  sphere({0.02 + 0.95 * kD, 0, 0.05}, 0.5 * kD)});
  const OverlapAudit a = audit_overlaps(s, box(), kD);
  EXPECT_NEAR(a.max_overlap_d, 0.1, kTol);
  EXPECT_EQ(a.max_overlap_pair, (std::array<int, 2>{1, 2}));
}

TEST(OverlapAudit, SphereHalfThroughAWall) {
  // Centre on the wall x = -0.05: half the sphere, r = 0.5 d, is in the wall; the centre is
  // on the boundary, not outside, so the sphere has not escaped.
  for (const Container& c : {box(), box_mesh()}) {
    const Snapshot s = snapshot_of({sphere({-0.05, 0, 0.05}), sphere({0, 0, 0.05})});
    const OverlapAudit a = audit_overlaps(s, c, kD);
    EXPECT_NEAR(a.max_wall_overlap_d, 0.5, kTol) << c.kind();
    EXPECT_EQ(a.max_wall_overlap_particle, 0);
    EXPECT_EQ(a.escaped, 0);
    EXPECT_TRUE(a.touching_wall[0]);
    EXPECT_FALSE(a.touching_wall[1]);
  }
}

TEST(OverlapAudit, SphereOutsideHasEscapedAndIsNotAWallOverlap) {
  for (const Container& c : {box(), box_mesh()}) {
    const Snapshot s = snapshot_of(
        {sphere({-0.07, 0, 0.05}), sphere({0, 0, -0.03}), sphere({-0.05 + 0.1 * kD, 0, 0.05})});
    const OverlapAudit a = audit_overlaps(s, c, kD);
    EXPECT_EQ(a.escaped, 2) << c.kind();
    EXPECT_EQ(a.escaped_flags, (std::vector<bool>{true, true, false}));
    // Only the one still inside counts: it reaches 0.4 d into the wall.
    EXPECT_NEAR(a.max_wall_overlap_d, 0.4, kTol);
    EXPECT_EQ(a.max_wall_overlap_particle, 2);
    EXPECT_TRUE(a.touching_wall[0]);  // outside a wall is touching it, geometrically
  }
}

TEST(OverlapAudit, AboveTheRimUpToOneSizeIsNotEscaped) {
  // Rim at z = 0.1. Over the opening: 0.5 d above is still in (a heap past the rim), 1.5 d
  // above has escaped; beside the box, just above the rim, has escaped.
  for (const Container& c : {box(), box_mesh()}) {
    const Snapshot s = snapshot_of({sphere({0, 0, 0.1 + 0.5 * kD}), sphere({0, 0, 0.1 + 1.5 * kD}),
                                    sphere({0.06, 0, 0.1 + 0.2 * kD}),
                                    sphere({0.05 - 0.3 * kD, 0, 0.1 + 0.5 * kD})});
    const OverlapAudit a = audit_overlaps(s, c, kD);
    EXPECT_EQ(a.escaped_flags, (std::vector<bool>{false, true, true, false})) << c.kind();
    EXPECT_EQ(a.escaped, 2);
    // The last one, over the opening 0.3 d in from the wall x = 0.05: the convex box's wall
    // plane extends past the rim (0.2 d overlap); the mesh's nearest wall point is the top
    // edge 0.5 d below, sqrt(0.3^2 + 0.5^2) d = 0.58 d away (no overlap).
    const double expected = c.is_convex() ? 0.2 : 0.5 - std::sqrt(0.3 * 0.3 + 0.5 * 0.5);
    if (expected > 0) {
      EXPECT_NEAR(a.max_wall_overlap_d, expected, kTol);
      EXPECT_TRUE(a.touching_wall[3]);
    } else {
      EXPECT_EQ(a.max_wall_overlap_d, 0.0);
      EXPECT_FALSE(a.touching_wall[3]);  // gap 0.083 d > 0.05 d
    }
  }
}

TEST(OverlapAudit, IdealHspLatticeTouchesExactlyItsFaceNodes) {
  // The ideal packing of n layers in the HSP: no overlaps; a node touches a wall exactly when
  // it lies on the boundary of its layer's triangle of nodes: 1 in layer 1, 3 (i - 1) in
  // layer i >= 2, so 1 + 3 n (n - 1) / 2 in all (Eq. 1's triangles). The first node, in the
  // apex, touches all three walls.
  const int layers = 7;
  ContainerSpec spec;
  spec.kind = ContainerKind::Tetra1;
  spec.edge_m = std::sqrt(2.0) * (hsp_layer_centre_height_m(kD, layers) + 2 * kD);
  const Container hsp = build_container(spec, "");
  std::vector<ParticleRecord> particles;
  for (const LatticeNode& node : hsp_fcc_nodes(kD, layers))
    particles.push_back(sphere(node.position_m));
  const OverlapAudit a = audit_overlaps(snapshot_of(particles), hsp, kD);
  EXPECT_NEAR(a.max_overlap_d, 0.0, kTol);
  EXPECT_NEAR(a.max_wall_overlap_d, 0.0, kTol);
  EXPECT_EQ(a.escaped, 0);
  ASSERT_TRUE(a.touching_wall[0]);
  int touching = 0;
  for (size_t i = 0; i < particles.size(); ++i) {
    touching += a.touching_wall[i];
    // Off the walls, the next lattice plane is >= d/sqrt 2 from a wall: far beyond 0.05 d.
    double nearest_plane = INFINITY;
    for (const Plane& w : hsp.wall_planes())
      nearest_plane = std::min(nearest_plane, w.distance_m(particles[i].position_m));
    EXPECT_EQ(a.touching_wall[i], std::abs(nearest_plane - kR) < 1e-9 * kD) << "node " << i;
  }
  EXPECT_EQ(touching, 1 + 3 * layers * (layers - 1) / 2);
}

TEST(OverlapAudit, CubesUseTheCornersOfTheirOuterBox) {
  // A cube of edge d turned 45 degrees about z, its centre d/2 from the wall x = -0.05: its
  // edge reaches d/sqrt 2 from the centre, (sqrt 2 - 1)/2 d into the wall. A second cube
  // interpenetrates it: cube-cube overlap is not measured.
  ParticleRecord cube;
  cube.half_extents_m = Vector3d::Constant(kD / 2);
  cube.position_m = Vector3d(-0.05 + kD / 2, 0, 0.05);
  cube.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 4, Vector3d::UnitZ()));
  ParticleRecord other = cube;
  other.position_m.x() += 0.3 * kD;
  for (const Container& c : {box(), box_mesh()}) {
    const OverlapAudit a = audit_overlaps(snapshot_of({cube, other}), c, kD);
    EXPECT_NEAR(a.max_wall_overlap_d, (std::sqrt(2.0) - 1) / 2, kTol) << c.kind();
    EXPECT_TRUE(a.touching_wall[0]);
    EXPECT_EQ(a.max_overlap_d, 0.0);
    EXPECT_EQ(a.escaped, 0);
  }
  // Unrotated, the cube's face lies on the wall: touching, no overlap.
  cube.orientation = Eigen::Quaterniond::Identity();
  const OverlapAudit flat = audit_overlaps(snapshot_of({cube}), box(), kD);
  EXPECT_NEAR(flat.max_wall_overlap_d, 0.0, kTol);
  EXPECT_TRUE(flat.touching_wall[0]);
}

TEST(OverlapAudit, EmptyPackingAndBadArguments) {
  const OverlapAudit a = audit_overlaps(Snapshot{}, box(), kD);
  EXPECT_EQ(a.max_overlap_d, 0.0);
  EXPECT_EQ(a.escaped, 0);
  EXPECT_TRUE(a.touching_wall.empty());
  EXPECT_THROW(audit_overlaps(Snapshot{}, box(), 0.0), std::invalid_argument);
  EXPECT_THROW(audit_overlaps(Snapshot{}, box(), NAN), std::invalid_argument);
  EXPECT_THROW(audit_overlaps(Snapshot{}, box(), kD, -0.1), std::invalid_argument);
}

}  // namespace
}  // namespace packsim
