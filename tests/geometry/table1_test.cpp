// Table 1 of the paper, checked from the coordinates alone: plane angles at M, horizontal
// top, and the Fig. 2 dihedral-angle rule.
#include "geometry/table1.h"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

namespace packsim {
namespace {

using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;

double angle_deg(const Vector3d& u, const Vector3d& v) {
  // atan2 rather than acos: accurate near 0 and 180 degrees too.
  return std::atan2(u.cross(v).norm(), u.dot(v)) * kDeg;
}

// Interior dihedral angle of the trihedron at M along edge M->e, between the faces that
// contain e and p, and e and q: the angle between the components of p and q normal to e.
double dihedral_deg(const Vector3d& e, const Vector3d& p, const Vector3d& q) {
  const Vector3d u = e.normalized();
  return angle_deg(p - p.dot(u) * u, q - q.dot(u) * u);
}

// The paper's rule (Fig. 2c): the dihedral angle at the edge shared by the faces with plane
// angles b and c, opposite the face with plane angle a (spherical law of cosines).
double rule_deg(double a_deg, double b_deg, double c_deg) {
  const double a = a_deg / kDeg, b = b_deg / kDeg, c = c_deg / kDeg;
  return std::acos((std::cos(a) - std::cos(b) * std::cos(c)) / (std::sin(b) * std::sin(c))) * kDeg;
}

std::vector<Tetrahedron> all_containers(double a_m) {
  std::vector<Tetrahedron> out;
  for (int n = 1; n <= 5; ++n) out.push_back(table1_tetrahedron(n, a_m));
  out.push_back(trirectangular_corner(a_m));
  return out;
}

TEST(Table1, PlaneAnglesAtApexMatchTheListedFaceTypes) {
  // Exact coordinates up to round-off: 1e-9 degrees is ~1e-11 rad, far above 1e-16.
  for (double a : {0.15, 1.0, 7.0}) {
    int number = 1;
    for (const Tetrahedron& t : all_containers(a)) {
      SCOPED_TRACE(number <= 5 ? "Table 1 No. " + std::to_string(number) : "corner");
      EXPECT_EQ(t.M, Vector3d::Zero());
      EXPECT_NEAR(angle_deg(t.A - t.M, t.B - t.M), plane_angle_deg(t.face_types[0]), 1e-9)
          << "AMB, listed as " << to_string(t.face_types[0]);
      EXPECT_NEAR(angle_deg(t.A - t.M, t.C - t.M), plane_angle_deg(t.face_types[1]), 1e-9)
          << "AMC, listed as " << to_string(t.face_types[1]);
      EXPECT_NEAR(angle_deg(t.B - t.M, t.C - t.M), plane_angle_deg(t.face_types[2]), 1e-9)
          << "BMC, listed as " << to_string(t.face_types[2]);
      ++number;
    }
  }
}

TEST(Table1, FaceTypesAreTheTableEntries) {
  using F = FaceType;
  const std::array<std::array<F, 3>, 5> listed{{{F::T1, F::T3, F::T1},
                                                {F::T1, F::T1, F::T1},
                                                {F::T2, F::T1, F::T2},
                                                {F::T3, F::T1, F::T2},
                                                {F::T2, F::T3, F::T2}}};
  for (int n = 1; n <= 5; ++n) EXPECT_EQ(table1_tetrahedron(n, 1.0).face_types, listed[n - 1]);
  EXPECT_EQ(trirectangular_corner(1.0).face_types, (std::array<F, 3>{F::T3, F::T3, F::T3}));
  EXPECT_DOUBLE_EQ(plane_angle_deg(F::T1), 60.0);
  EXPECT_DOUBLE_EQ(plane_angle_deg(F::T2), 120.0);
  EXPECT_DOUBLE_EQ(plane_angle_deg(F::T3), 90.0);
  EXPECT_STREQ(to_string(F::T2), "T2");
}

TEST(Table1, TopFaceIsHorizontalAndAboveTheApex) {
  for (const Tetrahedron& t : all_containers(0.15)) {
    // A, B, C share one z (1e-15 m: a few ulps of 0.1 m); M is the lowest point.
    EXPECT_NEAR(t.A.z(), t.B.z(), 1e-15);
    EXPECT_NEAR(t.A.z(), t.C.z(), 1e-15);
    EXPECT_GT(t.A.z(), t.M.z());
  }
  // The corner's top is at a/sqrt(3) (table1.h).
  EXPECT_NEAR(trirectangular_corner(0.15).A.z(), 0.15 / std::sqrt(3.0), 1e-15);
}

TEST(Table1, KnownEdgeLengths) {
  // Fig. 1: AB = BC = AM = BM = CM = a and AC = sqrt(2) a for the HSP; No. 2 is regular.
  const double a = 0.15;
  const Tetrahedron hsp = table1_tetrahedron(1, a);
  for (double len :
       {(hsp.A - hsp.B).norm(), (hsp.B - hsp.C).norm(), hsp.A.norm(), hsp.B.norm(), hsp.C.norm()})
    EXPECT_NEAR(len, a, 1e-15);
  EXPECT_NEAR((hsp.A - hsp.C).norm(), std::sqrt(2.0) * a, 1e-15);
  const Tetrahedron regular = table1_tetrahedron(2, a);
  for (double len :
       {(regular.A - regular.B).norm(), (regular.B - regular.C).norm(),
        (regular.A - regular.C).norm(), regular.A.norm(), regular.B.norm(), regular.C.norm()})
    EXPECT_NEAR(len, a, 1e-15);
}

TEST(Table1, DihedralAnglesFollowThePaperRule) {
  // Dihedral angles from the coordinates against the rule evaluated on the listed plane
  // angles; 1e-9 degrees as above.
  for (const Tetrahedron& t : all_containers(1.0)) {
    const Vector3d a = t.A - t.M, b = t.B - t.M, c = t.C - t.M;
    const double amb = plane_angle_deg(t.face_types[0]);
    const double amc = plane_angle_deg(t.face_types[1]);
    const double bmc = plane_angle_deg(t.face_types[2]);
    EXPECT_NEAR(dihedral_deg(c, a, b), rule_deg(amb, amc, bmc), 1e-9) << "edge MC";
    EXPECT_NEAR(dihedral_deg(a, b, c), rule_deg(bmc, amb, amc), 1e-9) << "edge MA";
    EXPECT_NEAR(dihedral_deg(b, a, c), rule_deg(amc, amb, bmc), 1e-9) << "edge MB";
  }
}

TEST(Table1, HspDihedralAnglesHaveClosedForms) {
  // HSP: AMC (square) meets each hexagonal wall at 54.7356 deg = acos(1/sqrt 3), the angle
  // between {100} and {111}; AMB meets BMC at acos(-1/3) = 109.47 deg along MB.
  const Tetrahedron t = table1_tetrahedron(1, 1.0);
  const Vector3d a = t.A, b = t.B, c = t.C;
  EXPECT_NEAR(dihedral_deg(a, b, c), std::acos(1 / std::sqrt(3.0)) * kDeg, 1e-9);
  EXPECT_NEAR(dihedral_deg(c, a, b), std::acos(1 / std::sqrt(3.0)) * kDeg, 1e-9);
  EXPECT_NEAR(dihedral_deg(b, a, c), std::acos(-1.0 / 3.0) * kDeg, 1e-9);
}

TEST(Table1, CornerEdgesAreOrthonormalAndFirstEdgeIsInXzPlane) {
  const double a = 2.0;
  const Tetrahedron t = trirectangular_corner(a);
  const Vector3d e1 = t.A / a, e2 = t.B / a, e3 = t.C / a;
  for (const Vector3d& e : {e1, e2, e3}) EXPECT_NEAR(e.norm(), 1.0, 1e-15);
  EXPECT_NEAR(e1.dot(e2), 0.0, 1e-15);
  EXPECT_NEAR(e1.dot(e3), 0.0, 1e-15);
  EXPECT_NEAR(e2.dot(e3), 0.0, 1e-15);
  const Vector3d sum = e1 + e2 + e3;
  EXPECT_NEAR(sum.x(), 0.0, 1e-15);
  EXPECT_NEAR(sum.y(), 0.0, 1e-15);
  EXPECT_NEAR(sum.z(), std::sqrt(3.0), 1e-15);
  EXPECT_EQ(e1.y(), 0.0);
  EXPECT_GT(e1.x(), 0.0);
}

TEST(Table1, RejectsUnknownRow) {
  EXPECT_THROW(table1_tetrahedron(0, 1.0), std::invalid_argument);
  EXPECT_THROW(table1_tetrahedron(6, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace packsim
