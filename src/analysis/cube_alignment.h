// Dice: is a packing of cubes a crystal? Each cube's orientation is reduced by the 24 proper
// rotations of cubic symmetry; its misorientation to a lattice frame (the corner's three wall
// normals when known, else the dominant grain found by clustering orientations) decides
// alignment; aligned cubes are compared with the simple-cubic lattice of that grain. The
// cubatic order parameter P4 (John & Escobedo, J. Phys. Chem. B 109, 23008 (2005)) is the
// standard measure of the cube-packing literature.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "analysis/ideal_lattice.h"
#include "io/snapshot.h"

namespace packsim {

// Smallest rotation angle (rad) taking frame b to frame a, over the 24 cubic symmetries.
double cubic_misorientation_rad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

// The 24 proper rotations of the cube.
const std::vector<Eigen::Quaterniond>& cubic_symmetry_rotations();

struct OrientationCluster {
  Eigen::Quaterniond frame;  // representative orientation of the dominant grain
  std::vector<int> members;  // particles within the clustering tolerance of it
};

// Dominant grain(s), largest first: greedy clustering of symmetry-reduced orientations
// with tolerance `tolerance_rad`.
std::vector<OrientationCluster> cluster_orientations(const std::vector<Eigen::Quaterniond>& orientations,
                                                     double tolerance_rad = 5.0 * 3.14159265358979323846 / 180);

struct CubeAlignment {
  std::vector<double> misorientation_deg;  // per cube, to the reference frame
  double aligned_fraction_5deg = 0;
  double aligned_fraction_10deg = 0;
  double on_node_fraction = 0;  // aligned (10 deg) and within 0.1 edge of a lattice node
  int vacancies = 0;            // empty nodes covered by an occupied node above (as for spheres)
  double cubatic_p4 = 0;        // global P4 in [0, 1]
  std::vector<double> local_p4;  // per cube, over its neighbours within 1.5 edges
  Eigen::Quaterniond reference_frame;  // the frame used (told or found)
  bool frame_was_found = false;        // true when no frame was told
  double found_vs_told_deg = -1;       // when told: angle between the clustered grain and the told frame
};

// `told_frame`: lattice frame -> world rotation when the container defines one (the corner:
// its three inward wall normals as axes). `lattice`: the container's ideal simple-cubic node
// set when there is one (ideal_lattice() for cubes in the corner); without it, positions are
// compared with the simple-cubic lattice of the reference frame through the lowest aligned
// cube, and vacancies are not counted.
CubeAlignment analyze_cube_alignment(const Snapshot& packing, double edge_m,
                                     const std::optional<Eigen::Quaterniond>& told_frame,
                                     const IdealLattice* lattice);

// The corner's lattice frame: columns are its three inward wall normals (= edge directions).
Eigen::Quaterniond corner_lattice_frame(double edge_m);

}  // namespace packsim
