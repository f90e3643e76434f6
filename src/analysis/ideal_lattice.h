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
  std::vector<Eigen::Vector3d> nodes_m;  // sorted by height, then x, then y
  std::vector<int> layer;                // 1-based horizontal layer of each node
  std::vector<int> layer_size;           // nodes per layer; layer_size[0] is layer 1
  // For each node, the nearest-neighbour nodes above it (higher z, distance = spacing):
  // a particle on one of them covers this node.
  std::vector<std::vector<int>> above;
  double spacing_m = 0;  // nearest-neighbour distance (d for FCC, edge for simple cubic)
};

// Nodes up to centre height z_max_m. Empty optional for containers with no known lattice
// (box, cylinder, hull, mesh), or shapes that do not match (cubes in a tetrahedron).
std::optional<IdealLattice> ideal_lattice(const ContainerSpec& container, ParticleShape shape,
                                          double size_m, double z_max_m);

struct LatticeFit {
  std::vector<int> nearest_node;      // per particle
  std::vector<double> node_distance_d;  // per particle, distance to nearest node / spacing
  double fraction_within_0_05d = 0;
  double fraction_within_0_15d = 0;
  int complete_layers = 0;   // consecutive full layers from layer 1
  int top_layer = 0;         // highest layer holding a particle
  // Empty nodes covered by an occupied node above them (buried: no later particle can
  // reach them): the paper's point defects.
  std::vector<int> vacant_nodes;
  int vacancies = 0;
  double defect_percent = 0;  // vacancies / N x 100 (paper Appendix 4)
};

// A particle occupies its nearest node when closer than `occupy_tolerance_d` spacings.
LatticeFit fit_lattice(const std::vector<Eigen::Vector3d>& positions_m, const IdealLattice& lattice,
                       double occupy_tolerance_d = 0.15);

}  // namespace packsim
