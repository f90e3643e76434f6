#include "geometry/crystal_orientation.h"

#include <cmath>

#include <Eigen/Dense>

namespace packsim {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

std::vector<Vector3d> candidate_normals(FaceType type) {
  std::vector<Vector3d> out;
  if (type == FaceType::T3) {
    for (int axis = 0; axis < 3; ++axis) {
      for (double sign : {1.0, -1.0}) {
        Vector3d v = Vector3d::Zero();
        v[axis] = sign;
        out.push_back(v);
      }
    }
  } else {
    const double k = 1.0 / std::sqrt(3.0);
    for (double sx : {1.0, -1.0})
      for (double sy : {1.0, -1.0})
        for (double sz : {1.0, -1.0}) out.emplace_back(sx * k, sy * k, sz * k);
  }
  return out;
}

}  // namespace

std::array<Vector3d, 3> inward_face_normals(const Tetrahedron& t) {
  // Face (P, Q, M) with R the opposite vertex: the normal that points towards R.
  auto inward = [&](const Vector3d& p, const Vector3d& q, const Vector3d& r) {
    Vector3d n = (p - t.M).cross(q - t.M).normalized();
    return n.dot(r - t.M) < 0 ? Vector3d(-n) : n;
  };
  return {inward(t.A, t.B, t.C), inward(t.A, t.C, t.B), inward(t.B, t.C, t.A)};
}

std::vector<CrystalOrientation> fcc_orientations(const Tetrahedron& t, double tolerance) {
  const std::array<Vector3d, 3> n = inward_face_normals(t);
  Matrix3d walls;
  for (int i = 0; i < 3; ++i) walls.col(i) = n[i];

  const std::vector<Vector3d> c0 = candidate_normals(t.face_types[0]);
  const std::vector<Vector3d> c1 = candidate_normals(t.face_types[1]);
  const std::vector<Vector3d> c2 = candidate_normals(t.face_types[2]);
  const double d01 = n[0].dot(n[1]), d02 = n[0].dot(n[2]), d12 = n[1].dot(n[2]);

  std::vector<CrystalOrientation> out;
  for (const Vector3d& a : c0) {
    for (const Vector3d& b : c1) {
      if (std::abs(a.dot(b) - d01) > tolerance) continue;
      for (const Vector3d& c : c2) {
        if (std::abs(a.dot(c) - d02) > tolerance || std::abs(b.dot(c) - d12) > tolerance) continue;
        // Equal Gram matrices: R = N C^-1 is orthogonal (the normals are independent since
        // the tetrahedron has a volume). Keep proper rotations only; the improper ones are
        // these composed with the inversion, which maps the FCC lattice onto itself anyway.
        Matrix3d crystal;
        crystal.col(0) = a;
        crystal.col(1) = b;
        crystal.col(2) = c;
        Matrix3d r = walls * crystal.inverse();
        if (r.determinant() < 0) continue;
        // Snap to the nearest rotation so round-off in N does not leave R slightly skewed.
        Eigen::JacobiSVD<Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
        r = svd.matrixU() * svd.matrixV().transpose();
        out.push_back({r, {a, b, c}});
      }
    }
  }
  return out;
}

std::optional<Matrix3d> fcc_lattice_rotation(const Tetrahedron& t, double tolerance) {
  const std::vector<CrystalOrientation> all = fcc_orientations(t, tolerance);
  if (all.empty()) return std::nullopt;
  return all.front().lattice_to_container;
}

}  // namespace packsim
