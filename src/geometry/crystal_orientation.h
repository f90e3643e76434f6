// The FCC crystal orientation a Table 1 tetrahedron (or the corner) imposes, by the paper's
// Fig. 2 rule: each wall must be a crystal face of one FCC lattice, {111} for a hexagonal
// face (T1, T2) and {100} for a square face (T3). Such a lattice exists exactly when the
// walls' normals have the same pairwise dot products (the Gram matrix, i.e. the dihedral
// angles) as some choice of crystal-face normals; the rotation taking those crystal normals
// onto the wall normals is then the lattice orientation.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "geometry/table1.h"

namespace packsim {

struct CrystalOrientation {
  // Proper rotation taking a vector in the FCC lattice frame (cubic axes, nearest neighbours
  // along <110>) to the container frame.
  Eigen::Matrix3d lattice_to_container = Eigen::Matrix3d::Identity();
  // Inward normals of AMB, AMC, BMC in the lattice frame: sqrt(1/3)[+-1,+-1,+-1] for T1/T2
  // faces, [+-1,0,0]-type for T3. lattice_to_container * face_normals_lattice[i] is wall i's
  // inward normal.
  std::array<Eigen::Vector3d, 3> face_normals_lattice;
};

// Inward unit normals of the walls AMB, AMC, BMC (pointing towards the fourth vertex).
std::array<Eigen::Vector3d, 3> inward_face_normals(const Tetrahedron& t);

// Every proper orientation that fits, in a fixed order (candidate normals enumerated as
// [+-1,+-1,+-1] and [+-1,0,0].. with + before -, AMB's choice outermost). For each Table 1
// row and the corner there are 24: one orbit of the cubic rotation group, i.e. the lattice
// orientation is unique. Empty when the walls cannot all be crystal faces. `tolerance`
// bounds |dot(n_i, n_j) - dot(c_i, c_j)|.
std::vector<CrystalOrientation> fcc_orientations(const Tetrahedron& t, double tolerance = 1e-9);

// The first of fcc_orientations(t), or nullopt when there is none. Any of them gives the
// same set of lattice sites, since the FCC lattice is invariant under cubic rotations.
std::optional<Eigen::Matrix3d> fcc_lattice_rotation(const Tetrahedron& t, double tolerance = 1e-9);

}  // namespace packsim
