// The Fig. 2 rule as a search for an FCC orientation: for every Table 1 container a lattice
// exists whose {111}/{100} faces are the walls, it is unique up to cubic symmetry, and its
// vertical axis is what the paper's "horizontal layer" column says.
#include "geometry/crystal_orientation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "geometry/hsp_lattice.h"

namespace packsim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// Round-off on unit vectors built from sqrt(2), sqrt(3): ~1e-15; 1e-12 leaves margin.
constexpr double kTol = 1e-12;

std::vector<Tetrahedron> all_containers() {
  std::vector<Tetrahedron> out;
  for (int n = 1; n <= 5; ++n) out.push_back(table1_tetrahedron(n, 0.15));
  out.push_back(trirectangular_corner(0.15));
  return out;
}

// True when m is a signed permutation matrix (a cubic point-group operation).
bool is_cubic_operation(const Matrix3d& m) {
  for (int i = 0; i < 3; ++i) {
    int ones = 0;
    for (int j = 0; j < 3; ++j) {
      const double v = std::abs(m(i, j));
      if (std::abs(v - 1) < 1e-9)
        ++ones;
      else if (v > 1e-9)
        return false;
    }
    if (ones != 1) return false;
  }
  return true;
}

// v (unit) is a member of the <uvw> family given by sorted absolute components.
bool in_family(const Vector3d& v, Vector3d family) {
  family.normalize();
  Vector3d a = v.cwiseAbs();
  std::sort(a.data(), a.data() + 3);
  std::sort(family.data(), family.data() + 3);
  return (a - family).norm() < 1e-9;
}

TEST(CrystalOrientation, InwardNormalsPointIntoTheTetrahedron) {
  for (const Tetrahedron& t : all_containers()) {
    const auto n = inward_face_normals(t);
    const Vector3d centroid = (t.M + t.A + t.B + t.C) / 4;
    for (const Vector3d& ni : n) {
      EXPECT_NEAR(ni.norm(), 1.0, kTol);
      EXPECT_GT(ni.dot(centroid - t.M), 0.0);
    }
    EXPECT_NEAR(n[0].dot(t.A), 0.0, kTol);  // AMB contains A and B
    EXPECT_NEAR(n[0].dot(t.B), 0.0, kTol);
    EXPECT_NEAR(n[1].dot(t.C), 0.0, kTol);  // AMC
    EXPECT_NEAR(n[2].dot(t.C), 0.0, kTol);  // BMC
  }
}

TEST(CrystalOrientation, GramMatrixOfCrystalNormalsMatchesTheWalls) {
  for (const Tetrahedron& t : all_containers()) {
    const auto all = fcc_orientations(t);
    ASSERT_FALSE(all.empty());
    const auto n = inward_face_normals(t);
    for (const CrystalOrientation& o : all) {
      for (int i = 0; i < 3; ++i) {
        // Each crystal normal is of its face's family...
        const Vector3d family =
            t.face_types[i] == FaceType::T3 ? Vector3d(1, 0, 0) : Vector3d(1, 1, 1);
        EXPECT_TRUE(in_family(o.face_normals_lattice[i], family));
        // ...the rotation carries it onto the wall normal...
        EXPECT_LT((o.lattice_to_container * o.face_normals_lattice[i] - n[i]).norm(), kTol);
        // ...and the pairwise dot products (dihedral angles) agree.
        for (int j = 0; j < 3; ++j)
          EXPECT_NEAR(o.face_normals_lattice[i].dot(o.face_normals_lattice[j]), n[i].dot(n[j]),
                      kTol);
      }
      EXPECT_LT((o.lattice_to_container.transpose() * o.lattice_to_container - Matrix3d::Identity())
                    .norm(),
                kTol);
      EXPECT_NEAR(o.lattice_to_container.determinant(), 1.0, kTol);
    }
  }
}

TEST(CrystalOrientation, OrientationIsUniqueUpToCubicSymmetry) {
  // 24 proper solutions, each the first composed with a cubic rotation: so every container
  // fixes a single lattice orientation.
  for (const Tetrahedron& t : all_containers()) {
    const auto all = fcc_orientations(t);
    ASSERT_EQ(all.size(), 24u);
    const Matrix3d r0 = all.front().lattice_to_container;
    for (const CrystalOrientation& o : all)
      EXPECT_TRUE(is_cubic_operation(r0.transpose() * o.lattice_to_container));
    ASSERT_TRUE(fcc_lattice_rotation(t).has_value());
    EXPECT_EQ(*fcc_lattice_rotation(t), r0);
  }
}

TEST(CrystalOrientation, EdgesRunAlongNearestNeighbourRows) {
  // Fig. 2a: the spheres along an edge form a JO1 chain, so every edge of a Table 1
  // tetrahedron is a <110> row of the FCC lattice.
  for (int n = 1; n <= 5; ++n) {
    const Tetrahedron t = table1_tetrahedron(n, 0.15);
    const Matrix3d r = *fcc_lattice_rotation(t);
    for (const Vector3d* v : {&t.A, &t.B, &t.C})
      EXPECT_TRUE(in_family(r.transpose() * (*v - t.M).normalized(), Vector3d(1, 1, 0)))
          << "No. " << n << ": " << (r.transpose() * (*v - t.M).normalized()).transpose();
  }
  // The corner's three square walls are perpendicular {100} planes, so its edges are the
  // cubic axes <100>: the simple cubic lattice of the cubes in Fig. 5, not an FCC sphere row.
  const Tetrahedron corner = trirectangular_corner(0.15);
  const Matrix3d r = *fcc_lattice_rotation(corner);
  for (const Vector3d* v : {&corner.A, &corner.B, &corner.C})
    EXPECT_TRUE(in_family(r.transpose() * v->normalized(), Vector3d(1, 0, 0)));
}

TEST(CrystalOrientation, HorizontalLayersAsTheTableSays) {
  const Vector3d up(0, 0, 1);
  // No. 1 (HSP): horizontal {100} square layers, so a cubic axis is vertical.
  EXPECT_TRUE(in_family(fcc_lattice_rotation(table1_tetrahedron(1, 1.0))->transpose() * up,
                        Vector3d(1, 0, 0)));
  // No. 2: horizontal {111} hexagonal layers.
  EXPECT_TRUE(in_family(fcc_lattice_rotation(table1_tetrahedron(2, 1.0))->transpose() * up,
                        Vector3d(1, 1, 1)));
  // No. 4 stands on a <110> axis (not JO2: "mostly not JO2 structures"); the corner on <111>.
  EXPECT_TRUE(in_family(fcc_lattice_rotation(table1_tetrahedron(4, 1.0))->transpose() * up,
                        Vector3d(1, 1, 0)));
  EXPECT_TRUE(in_family(fcc_lattice_rotation(trirectangular_corner(1.0))->transpose() * up,
                        Vector3d(1, 1, 1)));
}

TEST(CrystalOrientation, HspLatticeNodesAreSitesOfTheOrientedLattice) {
  // Ties the orientation to hsp_fcc_nodes(): in the lattice frame, node differences are FCC
  // lattice vectors (d/sqrt 2) * (h, k, l) with integer h, k, l of even sum.
  const double d = 0.005;
  const Matrix3d r = *fcc_lattice_rotation(table1_tetrahedron(1, 1.0));
  const auto nodes = hsp_fcc_nodes(d, 6);
  for (const LatticeNode& n : nodes) {
    const Vector3d h =
        r.transpose() * (n.position_m - nodes.front().position_m) * (std::sqrt(2.0) / d);
    const Vector3d rounded = h.array().round();
    EXPECT_LT((h - rounded).norm(), 1e-9);
    EXPECT_EQ(static_cast<long>(rounded.sum()) % 2, 0);
  }
}

TEST(CrystalOrientation, NoOrientationForWallsThatAreNotCrystalFaces) {
  // Claim the HSP's square wall AMC is hexagonal: no {111} normal fits its dihedral angles.
  Tetrahedron t = table1_tetrahedron(1, 1.0);
  t.face_types[1] = FaceType::T1;
  EXPECT_TRUE(fcc_orientations(t).empty());
  EXPECT_FALSE(fcc_lattice_rotation(t).has_value());
}

}  // namespace
}  // namespace packsim
