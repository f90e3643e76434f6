// Dice: is a packing of cubes a crystal? Each cube's orientation is reduced by the 24 proper
// rotations of cubic symmetry; its misorientation to a lattice frame (the corner's three wall
// normals when known, else the dominant grain found by clustering orientations) decides
// alignment; aligned cubes are compared with the simple-cubic lattice of that grain. The
// cubatic order parameter P4 (John & Escobedo, J. Phys. Chem. B 109, 23008 (2005)) is the
// standard measure of the cube-packing literature.
//
// Conventions: every quaternion is a body -> world rotation (as in the dump), so a cube's
// body axes in the world are the columns of its rotation matrix. Cubic symmetry acts in the
// body frame: q and q * s (s one of the 24) describe the same cube.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "analysis/ideal_lattice.h"
#include "io/snapshot.h"

namespace packsim {

// Smallest rotation angle (rad) taking frame b to frame a, over the 24 cubic symmetries:
// min over s of the angle of a^-1 * b * s, in [0, 62.8 deg]. Symmetric in a and b and
// unchanged by a common world rotation. Accurate to ~1e-15 rad near 0 (no acos of a number
// close to 1). Inputs need not be exactly unit length.
double cubic_misorientation_rad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

// The 24 proper rotations of the cube (the signed permutation matrices of determinant +1),
// identity first, each with w >= 0.
const std::vector<Eigen::Quaterniond>& cubic_symmetry_rotations();

// The symmetry-equivalent of q (q * s for one of the 24 s) closest to `reference`, with its
// sign chosen so that its 4-vector dot with `reference` is >= 0 (ready for averaging).
Eigen::Quaterniond closest_cubic_equivalent(const Eigen::Quaterniond& reference,
                                            const Eigen::Quaterniond& q);

struct OrientationCluster {
  Eigen::Quaterniond frame;  // representative orientation of the dominant grain
  std::vector<int> members;  // particles within the clustering tolerance of it
};

// Dominant grain(s), largest first: greedy clustering of symmetry-reduced orientations
// with tolerance `tolerance_rad`. The seed is the orientation with the most others within
// the tolerance (lowest index on ties); its members are averaged (each mapped to its
// symmetry-equivalent closest to the seed, signs aligned) and the members are collected once
// more around that mean, which is averaged again. Members leave the pool and the next grain
// is seeded from the rest. The first cluster is always returned (for N >= 1, even of size 1);
// further ones only with >= 2 members. Cost O(N^2) orientation pairs (~30 ns each): fine up
// to a few thousand cubes, too slow for 10^5.
std::vector<OrientationCluster> cluster_orientations(const std::vector<Eigen::Quaterniond>& orientations,
                                                     double tolerance_rad = 5.0 * 3.14159265358979323846 / 180);

// Cubatic order along a unit vector n: (1 / 14N) sum_i sum_a (35 c^4 - 30 c^2 + 3) with
// c = u_ia . n over the three body axes u_ia of each cube. 1 when n is a body axis of every
// cube; -2/3 along the body diagonal of aligned cubes; 0 for N = 0.
double cubatic_p4_along(const std::vector<Eigen::Quaterniond>& orientations, const Eigen::Vector3d& n);

struct CubaticOrder {
  double p4 = 0;                          // max over n of cubatic_p4_along, in [0, 1]
  Eigen::Vector3d director{0, 0, 1};      // the maximising n
};

// Global P4: the maximum of cubatic_p4_along over the unit sphere. The sum is a quartic form
// in n, reduced once to its 3^4 tensor, so the search costs O(N) plus O(1) per trial
// direction: a 2000-point Fibonacci half-sphere grid plus `start_directions` (e.g. the axes of
// the dominant grain), then the best few are refined by the higher-order power method, which
// increases a convex form monotonically (Kofidis & Regalia, SIAM J. Matrix Anal. Appl. 23,
// 863 (2002)). For random orientations P4 is ~0 with a positive O(1/sqrt N) bias from the max.
CubaticOrder cubatic_order(const std::vector<Eigen::Quaterniond>& orientations,
                           const std::vector<Eigen::Vector3d>& start_directions = {});

// Local P4 per cube: the mean over the cubes j whose centre is within cutoff_m of cube i's of
// (1/42) sum_a sum_b (35 c^4 - 30 c^2 + 3), c = u_ia . u_jb. 1 for a pair related by a cubic
// symmetry, 0 on average for random pairs, >= -2/3. A cube with no neighbour gets 0 (not
// NaN: the value goes into dump columns, and the dump reader rejects NaN). Neighbours from
// a nanoflann k-d tree, O(N log N).
std::vector<double> local_cubatic_order(const std::vector<Eigen::Vector3d>& centres_m,
                                        const std::vector<Eigen::Quaterniond>& orientations,
                                        double cutoff_m);

struct CubeAlignment {
  std::vector<double> misorientation_deg;  // per cube, to the reference frame
  double aligned_fraction_5deg = 0;        // misorientation <= 5 deg, over all cubes
  double aligned_fraction_10deg = 0;
  double on_node_fraction = 0;  // aligned (10 deg) and within 0.1 edge of a lattice node
  int vacancies = 0;            // empty nodes covered by an occupied node above (as for spheres)
  double cubatic_p4 = 0;        // global P4 in [0, 1]
  std::vector<double> local_p4;  // per cube, over its neighbours within 1.5 edges
  Eigen::Quaterniond reference_frame = Eigen::Quaterniond::Identity();  // the frame used (told or found)
  bool frame_was_found = false;        // true when no frame was told
  double found_vs_told_deg = -1;       // when told: angle between the clustered grain and the told frame
  // Added for dump columns: per cube, distance to the nearest lattice node in edges (every
  // cube, aligned or not).
  std::vector<double> node_distance_edge;
  // With a lattice: the fit of the cube centres to it (default occupation tolerance), which
  // the vacancy list reads. Empty without one.
  LatticeFit lattice_fit;
  Eigen::Vector3d cubatic_director{0, 0, 1};  // the n that maximises P4
};

// `told_frame`: lattice frame -> world rotation when the container defines one (the corner:
// its three inward wall normals as axes). `lattice`: the container's ideal simple-cubic node
// set when there is one (ideal_lattice() for cubes in the corner); without it, positions are
// compared with the simple-cubic lattice of the reference frame through an aligned cube, and
// vacancies are not counted.
// Without a lattice the anchor is, among the 64 lowest cubes aligned within 10 deg, the one
// whose lattice puts the most aligned cubes within 0.1 edge of a node (the lowest on ties),
// and the translation is then refined by the mean offset of those cubes, so one misplaced
// bottom cube cannot shift the whole lattice. With no aligned cube the lowest cube anchors.
// With a lattice, every cube centre goes to fit_lattice (a misaligned cube on a node
// occupies it; it is not on node in on_node_fraction). Clustering for the found frame (and
// for found_vs_told_deg) uses the default 5 deg tolerance. An empty packing gives zeros.
CubeAlignment analyze_cube_alignment(const Snapshot& packing, double edge_m,
                                     const std::optional<Eigen::Quaterniond>& told_frame,
                                     const IdealLattice* lattice);

// The corner's lattice frame: columns are its three inward wall normals (= edge directions
// e1, e2, e3 of trirectangular_corner, a right-handed set). The frame does not depend on the
// edge; the argument is kept for symmetry with the other container builders.
Eigen::Quaterniond corner_lattice_frame(double edge_m);

}  // namespace packsim
