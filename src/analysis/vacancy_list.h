// The buried vacancies of a packing, one record each: where the empty node is, which
// particles cover it and which sit around it. A count says a crystal has defects; this list
// says where, by the ids a user follows back through a run's dumps (in OVITO, or with
// `packsim analyze` on an earlier frame) to see how each hole was closed over.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/ideal_lattice.h"
#include "io/snapshot.h"

namespace packsim {

struct VacancyRecord {
  int node = 0;   // index into IdealLattice::nodes_m
  int layer = 0;  // 1-based horizontal layer of the node
  Eigen::Vector3d node_m{0, 0, 0};
  // Ids of the particles on the covering nodes (IdealLattice::above; LatticeFit::occupant),
  // ascending: what makes the hole a vacancy.
  std::vector<int> covering_ids;
  // The particle whose centre is nearest the node, and how far (spacings). Above the
  // occupation tolerance by definition; well below 1 it is a particle pushed off this node
  // (a misplaced particle, not a missing one).
  int nearest_id = 0;
  double nearest_distance_d = 0;
  // Ids of the particles whose centres lie within `kShellRadiusSpacings` of the node,
  // nearest first: the node's neighbour shell as it stands (12 in a perfect FCC, 6 in the
  // simple-cubic lattice of the dice).
  std::vector<int> shell_ids;
};

// A little beyond the first neighbour shell (1 spacing), short of the second (sqrt 2).
constexpr double kShellRadiusSpacings = 1.2;

// One record per entry of fit.vacant_nodes, in that order (by layer, then x, then y).
// `fit` must come from fit_lattice on the centres of `particles`, in the same order.
// O(vacancies x particles).
std::vector<VacancyRecord> describe_vacancies(const std::vector<ParticleRecord>& particles,
                                              const IdealLattice& lattice, const LatticeFit& fit);

// vacancies.csv: node,layer,x_m,y_m,z_m,covering_ids,nearest_id,nearest_distance_d,shell_ids;
// the id lists are space-separated within their field. With no vacancies, the header alone.
std::string vacancies_csv(const std::vector<VacancyRecord>& vacancies);

}  // namespace packsim
