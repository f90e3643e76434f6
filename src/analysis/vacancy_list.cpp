#include "analysis/vacancy_list.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace packsim {

namespace {

std::string joined(const std::vector<int>& ids) {
  std::string out;
  for (int id : ids) {
    if (!out.empty()) out += ' ';
    out += std::to_string(id);
  }
  return out;
}

}  // namespace

std::vector<VacancyRecord> describe_vacancies(const std::vector<ParticleRecord>& particles,
                                              const IdealLattice& lattice, const LatticeFit& fit) {
  const double shell_m = kShellRadiusSpacings * lattice.spacing_m;
  std::vector<VacancyRecord> out;
  out.reserve(fit.vacant_nodes.size());
  for (int node : fit.vacant_nodes) {
    VacancyRecord v;
    v.node = node;
    v.layer = lattice.layer[size_t(node)];
    v.node_m = lattice.nodes_m[size_t(node)];
    for (int above : lattice.above[size_t(node)]) {
      const int occupant = fit.occupant[size_t(above)];
      if (occupant >= 0) v.covering_ids.push_back(particles[size_t(occupant)].id);
    }
    std::sort(v.covering_ids.begin(), v.covering_ids.end());

    std::vector<std::pair<double, int>> shell;  // (distance m, id)
    double nearest_m = std::numeric_limits<double>::infinity();
    for (const ParticleRecord& p : particles) {
      const double dist_m = (p.position_m - v.node_m).norm();
      // Ties go to the lower id, so the record does not depend on the snapshot's order.
      if (dist_m < nearest_m || (dist_m == nearest_m && p.id < v.nearest_id)) {
        nearest_m = dist_m;
        v.nearest_id = p.id;
      }
      if (dist_m <= shell_m) shell.emplace_back(dist_m, p.id);
    }
    v.nearest_distance_d = nearest_m / lattice.spacing_m;
    std::sort(shell.begin(), shell.end());
    for (const auto& [dist_m, id] : shell) v.shell_ids.push_back(id);
    out.push_back(std::move(v));
  }
  return out;
}

std::string vacancies_csv(const std::vector<VacancyRecord>& vacancies) {
  std::string out = "node,layer,x_m,y_m,z_m,covering_ids,nearest_id,nearest_distance_d,shell_ids\n";
  char numbers[160];
  for (const VacancyRecord& v : vacancies) {
    std::snprintf(numbers, sizeof numbers, "%d,%d,%.9g,%.9g,%.9g,", v.node, v.layer, v.node_m.x(), v.node_m.y(),
                  v.node_m.z());
    out += numbers;
    out += joined(v.covering_ids);
    std::snprintf(numbers, sizeof numbers, ",%d,%.6g,", v.nearest_id, v.nearest_distance_d);
    out += numbers;
    out += joined(v.shell_ids);
    out += '\n';
  }
  return out;
}

}  // namespace packsim
