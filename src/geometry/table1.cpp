#include "geometry/table1.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace packsim {

namespace {
using Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;
}  // namespace

// Coordinates are transcribed from Table 1 of Amirifar, Dong & Yu, "Self-assembly near ground
// state" (ctg = cot in No. 5). They are not adjusted: tests/geometry/table1_test.cpp checks
// that each row reproduces its listed face types (plane angles at M) to 1e-9 degrees.
Tetrahedron table1_tetrahedron(int number, double a_m) {
  const double a = a_m;
  const double s2 = std::sqrt(2.0), s3 = std::sqrt(3.0), s6 = std::sqrt(6.0);
  const Vector3d M(0, 0, 0);
  switch (number) {
    case 1:  // half square pyramid (HSP)
      return {M,
              Vector3d(-a / 2, -a / 2, a / s2),
              Vector3d(a / 2, -a / 2, a / s2),
              Vector3d(a / 2, a / 2, a / s2),
              {FaceType::T1, FaceType::T3, FaceType::T1}};
    case 2:  // regular tetrahedron
      return {M,
              Vector3d(0, a * s3 / 3, a * s2 / s3),
              Vector3d(-a / 2, -a * s3 / 6, a * s2 / s3),
              Vector3d(a / 2, -a * s3 / 6, a * s2 / s3),
              {FaceType::T1, FaceType::T1, FaceType::T1}};
    case 3:
      return {M,
              Vector3d(-3 * a / 4, -a / 2, a * s3 / 4),
              Vector3d(3 * (2 + s6) * a / (4 * (6 - s6)), 0, a * s3 / 4),
              Vector3d(-3 * a / 4, a / 2, a * s3 / 4),
              {FaceType::T2, FaceType::T1, FaceType::T2}};
    case 4:
      return {M,
              Vector3d(a * s6 / 3, -a * s3 / 6, a / 2),
              Vector3d(0, a * s3 / 2, a / 2),
              Vector3d(0, -a * s3 / 2, a / 2),
              {FaceType::T3, FaceType::T1, FaceType::T2}};
    case 5: {
      const double cot_pi_12 = 1.0 / std::tan(kPi / 12);  // = 2 + sqrt(3)
      return {M,
              Vector3d(-a * s6 / 4, -a * s2 / 2, a * s2 / 4),
              Vector3d(a / (2 * s2) * cot_pi_12, 0, a * s2 / 4),
              Vector3d(-a * s6 / 4, a * s2 / 2, a * s2 / 4),
              {FaceType::T2, FaceType::T3, FaceType::T2}};
    }
  }
  throw std::invalid_argument("table1_tetrahedron: number must be 1..5 (got " +
                              std::to_string(number) + ")");
}

// e1, e2, e3 are e1 = (sqrt(2/3), 0, 1/sqrt(3)) turned by 0, 120 and 240 degrees about z:
// unit, mutually perpendicular (e_i.e_j = -1/3 + 1/3 = 0), each at 1/sqrt(3) to z, so their
// sum is vertical and the top ABC is horizontal at z = a/sqrt(3).
Tetrahedron trirectangular_corner(double a_m) {
  const double r = std::sqrt(2.0 / 3.0), h = 1.0 / std::sqrt(3.0);
  const double c = -0.5, s = std::sqrt(3.0) / 2;  // cos, sin of 120 degrees
  const Vector3d e1(r, 0, h), e2(r * c, r * s, h), e3(r * c, -r * s, h);
  return {
      Vector3d(0, 0, 0), a_m * e1, a_m * e2, a_m * e3, {FaceType::T3, FaceType::T3, FaceType::T3}};
}

double plane_angle_deg(FaceType t) {
  switch (t) {
    case FaceType::T1: return 60.0;
    case FaceType::T2: return 120.0;
    case FaceType::T3: return 90.0;
  }
  return 0.0;
}

const char* to_string(FaceType t) {
  switch (t) {
    case FaceType::T1: return "T1";
    case FaceType::T2: return "T2";
    case FaceType::T3: return "T3";
  }
  return "?";
}

}  // namespace packsim
