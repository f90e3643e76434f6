// The five inverted tetrahedra of the paper's Table 1 and the trirectangular corner.
// Apex M at the origin; A, B, C exactly as Table 1 gives them for edge a; ABC horizontal.
// The FCC lattice orientation each one imposes: geometry/crystal_orientation.h.
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

namespace packsim {

enum class FaceType { T1, T2, T3 };  // plane angle at M: 60, 120, 90 degrees (paper Fig. 2b)

struct Tetrahedron {
  Eigen::Vector3d M, A, B, C;
  // Face types of AMB, AMC, BMC as Table 1 lists them.
  std::array<FaceType, 3> face_types;
};

// number: 1..5 (No. 1 is the half-square pyramid, HSP); std::invalid_argument otherwise.
Tetrahedron table1_tetrahedron(int number, double a_m);

// Three mutually perpendicular walls meeting at M with the body diagonal vertical; A, B, C at
// distance a from M along the three edges, so the top ABC is horizontal at z = a/sqrt(3).
Tetrahedron trirectangular_corner(double a_m);

double plane_angle_deg(FaceType t);  // 60 / 120 / 90
const char* to_string(FaceType t);

}  // namespace packsim
