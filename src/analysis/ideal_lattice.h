// The ideal crystal a container's walls select, as a finite node set inside the container,
// anchored in the apex: for spheres in a Table 1 tetrahedron the FCC lattice oriented by the
// dihedral-angle rule (geometry/crystal_orientation.h) whose first node touches all three
// walls; for cubes in the trirectangular corner the simple-cubic lattice whose first node is
// a cube seated in the corner. Nodes are grouped into horizontal layers (equal height).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "geometry/container.h"
#include "scenario/scenario_spec.h"

namespace packsim {

struct IdealLattice {
  std::vector<Eigen::Vector3d> nodes_m;  // sorted by layer, then x, then y
  // 1-based horizontal layer of each node: nodes within 1e-6 spacing of one height. In tetra1,
  // tetra2, tetra4 and the corner these are lattice planes ({100}, {111}, {110}, {111}) of
  // 1, 3, 6, 10, ... nodes. In tetra3 and tetra5 the vertical is no lattice direction: a
  // "layer" is one horizontal row of nodes, so complete_layers counts rows there, and a
  // covering node can be as little as 0.42 d (tetra3) or 0.26 d (tetra5) higher.
  std::vector<int> layer;
  std::vector<int> layer_size;           // nodes per layer; layer_size[0] is layer 1
  // For each node, the nearest-neighbour nodes above it (higher z, distance = spacing):
  // a particle on one of them covers this node.
  std::vector<std::vector<int>> above;
  double spacing_m = 0;  // nearest-neighbour distance (d for FCC, edge for simple cubic)
};

// Nodes up to centre height z_max_m (plus 1e-9 size), at >= size/2 (less 1e-9 size) from
// each wall. The walls are planes through the apex, extended above the rim: the rim does not
// cut the node set, z_max does. Spheres in tetra1..5: FCC with nearest-neighbour distance
// size, oriented by fcc_lattice_rotation, first node at size/2 from the three walls (tetra1
// gives hsp_fcc_nodes). Cubes in the corner: simple cubic with spacing size along the wall
// normals, first node the cube seated in the corner. Empty optional for containers with no
// known lattice (box, cylinder, hull, mesh), or shapes that do not match (cubes in a
// tetrahedron, spheres in the corner). No nodes when z_max is below the first node. Throws
// std::invalid_argument for size <= 0 or a z_max that is not finite. ~1 us per node.
std::optional<IdealLattice> ideal_lattice(const ContainerSpec& container, ParticleShape shape,
                                          double size_m, double z_max_m);

struct LatticeFit {
  std::vector<int> nearest_node;      // per particle
  // Per node: the index of the particle occupying it (the first one when two do), -1 if
  // it is empty.
  std::vector<int> occupant;
  std::vector<double> node_distance_d;  // per particle, distance to nearest node / spacing
  double fraction_within_0_05d = 0;  // of all particles, distance <= 0.05 spacing
  double fraction_within_0_15d = 0;
  int complete_layers = 0;   // consecutive full layers from layer 1
  int top_layer = 0;         // highest layer holding a particle (an occupied node)
  // Empty nodes covered by an occupied node above them (buried: no later particle can
  // reach them): the paper's point defects.
  std::vector<int> vacant_nodes;
  int vacancies = 0;
  double defect_percent = 0;  // vacancies / N x 100 (paper Appendix 4)
};

// The occupation tolerance of every analysis (spacings): the run's outputs and `packsim
// analyze` agree on which nodes are filled.
constexpr double kOccupyToleranceD = 0.15;

// A particle occupies its nearest node when within `occupy_tolerance_d` spacings; two
// particles on one node occupy it once. top_layer is the highest layer of an occupied node;
// vacancies are empty nodes in layers below it with an occupied node in `above`. With no
// particles or no nodes: nearest_node -1, node_distance_d infinite, all counts 0.
LatticeFit fit_lattice(const std::vector<Eigen::Vector3d>& positions_m, const IdealLattice& lattice,
                       double occupy_tolerance_d = kOccupyToleranceD);

}  // namespace packsim
