#include "analysis/packing_analysis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "analysis/adaptive_cna.h"
#include "analysis/bulk_solid_fraction.h"
#include "analysis/cube_alignment.h"
#include "analysis/hsp_formulas.h"
#include "analysis/ideal_lattice.h"
#include "analysis/overlap_audit.h"
#include "analysis/voronoi_packing.h"

namespace packsim {

namespace {

// Cumulative FCC fraction below h is sampled every half particle size (paper Fig. A2b).
constexpr double kHeightStepD = 0.5;
// Without a lattice, the incomplete top of a packing is taken as the top 1.5 d of centres.
constexpr double kTopBandD = 1.5;

std::vector<Eigen::Vector3d> centres(const Snapshot& s) {
  std::vector<Eigen::Vector3d> c;
  c.reserve(s.particles.size());
  for (const ParticleRecord& p : s.particles) c.push_back(p.position_m);
  return c;
}

MeanSd mean_sd(const std::vector<double>& values, const std::vector<bool>& mask) {
  MeanSd m;
  double sum = 0, sum2 = 0;
  for (size_t i = 0; i < values.size(); ++i) {
    if (!mask[i] || !std::isfinite(values[i])) continue;
    sum += values[i];
    sum2 += values[i] * values[i];
    ++m.count;
  }
  if (m.count == 0) return m;
  m.mean = sum / m.count;
  m.sd = m.count > 1 ? std::sqrt(std::max(0.0, (sum2 - m.count * m.mean * m.mean) / (m.count - 1))) : 0.0;
  return m;
}

// Interior: not touching a wall and not in the incomplete top. With a lattice, a particle
// is interior when every node directly above its node is occupied: it is buried, so its
// neighbour shell lies below the surface and a local analysis can judge it. (Cutting at
// the top complete layer instead would let one deep vacancy exclude everything above it.)
// Without a lattice, interior means more than 1.5 d below the highest centre.
std::vector<bool> interior_mask(const std::vector<Eigen::Vector3d>& c, const std::vector<bool>& wall,
                                const std::optional<IdealLattice>& lattice, const LatticeFit* fit, double size_m) {
  std::vector<bool> interior(c.size(), false);
  if (lattice && fit) {
    for (size_t i = 0; i < c.size(); ++i) {
      const int node = fit->nearest_node[i];
      if (wall[i] || node < 0 || lattice->above[node].empty()) continue;
      interior[i] = std::all_of(lattice->above[node].begin(), lattice->above[node].end(),
                                [&](int a) { return fit->occupant[a] >= 0; });
    }
    return interior;
  }
  double z_top = -std::numeric_limits<double>::infinity();
  for (const auto& p : c) z_top = std::max(z_top, p.z());
  for (size_t i = 0; i < c.size(); ++i) interior[i] = !wall[i] && c[i].z() < z_top - kTopBandD * size_m;
  return interior;
}

// The highest centre of a particle still in the container (the container's floor when none).
double top_centre_m(const Snapshot& s, const Container& container, const OverlapAudit& audit) {
  double z = container.bounds_m().lo.z();
  for (size_t i = 0; i < s.particles.size(); ++i) {
    if (!audit.escaped_flags.empty() && audit.escaped_flags[i]) continue;
    z = std::max(z, s.particles[i].position_m.z());
  }
  return z;
}

void analyze_spheres(PackingAnalysis& a, const Snapshot& s, const ScenarioSpec& spec, const Container& container,
                     const OverlapAudit& audit) {
  const std::vector<Eigen::Vector3d> c = centres(s);
  const CnaResult cna = adaptive_cna(c);
  a.structure = cna.types;
  a.counts = cna.counts;
  const double z_top = std::min(top_centre_m(s, container, audit), container.rim_height_m());  // as the lattice
  const std::optional<IdealLattice> lattice = packing_lattice(spec, container, z_top);
  std::optional<LatticeFit> fit;
  if (lattice && !c.empty()) {
    fit = fit_lattice(c, *lattice, kOccupyToleranceD);
    a.has_lattice = true;
    a.node_distance_d = fit->node_distance_d;
    a.vacancies = fit->vacancies;
    a.vacancy_list = describe_vacancies(s.particles, *lattice, *fit);
    a.defect_percent = fit->defect_percent;
    a.complete_layers = fit->complete_layers;
    a.top_layer = fit->top_layer;
    a.within_0_05 = fit->fraction_within_0_05d;
    a.within_0_15 = fit->fraction_within_0_15d;
  }
  a.interior = interior_mask(c, a.touching_wall, lattice, fit ? &*fit : nullptr, a.size_m);
  for (size_t i = 0; i < c.size(); ++i) {
    if (!a.interior[i]) continue;
    a.interior_count += 1;
    a.interior_counts[int(a.structure[i])] += 1;
  }
  a.interior_fcc_fraction =
      a.interior_count > 0 ? double(a.interior_counts[int(StructureType::FCC)]) / a.interior_count : 0.0;

  a.local_packing_fraction = voronoi_local_packing_fraction(s, container);
  a.interior_local_packing_fraction = mean_sd(a.local_packing_fraction, a.interior);

  // Cumulative FCC fraction below h, wall-touching particles discarded.
  const double z0 = container.bounds_m().lo.z();
  for (double h = z0 + kHeightStepD * a.size_m; h < z_top + kHeightStepD * a.size_m; h += kHeightStepD * a.size_m) {
    FccHeightRow row;
    row.h_m = h;
    for (size_t i = 0; i < c.size(); ++i) {
      if (a.touching_wall[i] || c[i].z() >= h) continue;
      row.counted += 1;
      row.fcc += a.structure[i] == StructureType::FCC ? 1 : 0;
    }
    a.fcc_vs_height.push_back(row);
  }

  // The paper's closed forms hold for the HSP only.
  a.hsp = spec.container.kind == ContainerKind::Tetra1;
  if (a.hsp) {
    const double d = a.size_m;
    const int n_max = std::max(1, fit ? fit->top_layer : 1);
    const std::vector<double> e = hsp_packing_efficiency(c, d, n_max);
    for (int n = 1; n <= n_max; ++n) {
      EfficiencyRow row;
      row.n = n;
      row.surface_height_m = hsp_surface_height_d(n) * d;
      row.rho_ideal = hsp_rho_ideal(n);
      row.e = e[n - 1];
      row.rho = row.e * row.rho_ideal;
      row.e_deep = row.e / (1.0 + 3.0 * (std::sqrt(2.0) - 1.0) / (2.0 * n));
      a.efficiency.push_back(row);
    }
    if (a.complete_layers > 0) a.packing_efficiency = e[a.complete_layers - 1];
    if (a.complete_layers > 1) a.packing_efficiency_deep = a.efficiency[a.complete_layers - 2].e_deep;
    a.eg_lower = eg_lower(a.particles);
    a.eg_upper = eg_upper(a.particles);
    if (*a.eg_upper > *a.eg_lower) a.eg_fraction = (a.eg - *a.eg_lower) / (*a.eg_upper - *a.eg_lower);
  }
}

void analyze_cubes(PackingAnalysis& a, const Snapshot& s, const ScenarioSpec& spec, const Container& container,
                   const OverlapAudit& audit) {
  const std::optional<IdealLattice> lattice = packing_lattice(spec, container, top_centre_m(s, container, audit));
  std::optional<Eigen::Quaterniond> frame;
  if (spec.container.kind == ContainerKind::Corner) frame = corner_lattice_frame(spec.container.edge_m);
  const CubeAlignment c = analyze_cube_alignment(s, a.size_m, frame, lattice ? &*lattice : nullptr);
  a.has_lattice = lattice.has_value();
  a.misorientation_deg = c.misorientation_deg;
  if (a.has_lattice) a.node_distance_d = c.node_distance_edge;
  a.local_p4 = c.local_p4;
  a.aligned_fraction_5deg = c.aligned_fraction_5deg;
  a.aligned_fraction_10deg = c.aligned_fraction_10deg;
  a.on_node_fraction = c.on_node_fraction;
  a.vacancies = c.vacancies;
  if (lattice) a.vacancy_list = describe_vacancies(s.particles, *lattice, c.lattice_fit);
  a.defect_percent = a.particles > 0 ? 100.0 * c.vacancies / a.particles : 0.0;
  a.cubatic_p4 = c.cubatic_p4;
  a.frame_was_found = c.frame_was_found;
  a.found_vs_told_deg = c.found_vs_told_deg;
  a.structure.assign(s.particles.size(), StructureType::Other);
  a.interior.assign(s.particles.size(), false);
  for (size_t i = 0; i < s.particles.size(); ++i) a.interior[i] = !a.touching_wall[i];
}

nlohmann::json optional_json(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }

nlohmann::json counts_json(const StructureCounts& c) {
  nlohmann::json j;
  for (int t = 0; t < kStructureTypeCount; ++t) j[to_string(StructureType(t))] = c[t];
  return j;
}

}  // namespace

std::optional<IdealLattice> packing_lattice(const ScenarioSpec& spec, const Container& container,
                                           double highest_centre_m) {
  const double size_m = particle_size_m(spec.particles);
  const double z_m = std::min(highest_centre_m, container.rim_height_m());
  return ideal_lattice(spec.container, spec.particles.shape, size_m, z_m + size_m);
}

PackingAnalysis analyze_packing(const Snapshot& s, const ScenarioSpec& spec, const Container& container) {
  PackingAnalysis a;
  a.spheres = spec.particles.shape == ParticleShape::Sphere;
  a.particles = int(s.particles.size());
  a.size_m = particle_size_m(spec.particles);
  const double z0 = container.bounds_m().lo.z();
  for (const ParticleRecord& p : s.particles) a.eg += (p.position_m.z() - z0) / a.size_m;

  const OverlapAudit audit = audit_overlaps(s, container, a.size_m);
  a.touching_wall = audit.touching_wall;
  // An escaped particle is not part of the packing: keep it out of every interior count.
  for (size_t i = 0; i < a.touching_wall.size(); ++i) {
    if (audit.escaped_flags[i]) a.touching_wall[i] = true;
  }
  a.max_overlap_d = audit.max_overlap_d;
  a.max_wall_overlap_d = audit.max_wall_overlap_d;
  a.escaped = audit.escaped;
  if (a.particles == 0) return a;
  if (spec.container.kind == ContainerKind::Box) {
    if (const std::optional<Aabb> bulk = bulk_region(s, container.bounds_m(), a.size_m)) {
      const double rounding_m = a.spheres ? 0.0 : spec.particles.rounding_m;
      a.bulk_solid_fraction = solid_fraction_in(s, *bulk, rounding_m, a.size_m / kBulkCellsPerSize);
    }
  }
  if (a.spheres) {
    analyze_spheres(a, s, spec, container, audit);
  } else {
    analyze_cubes(a, s, spec, container, audit);
  }
  return a;
}

nlohmann::json analysis_json(const PackingAnalysis& a) {
  nlohmann::json j;
  j["particles"] = a.particles;
  j["shape"] = a.spheres ? "sphere" : "cube";
  const nlohmann::json null;
  j["interior_count"] = a.spheres ? nlohmann::json(a.interior_count) : null;
  j["interior_fcc_fraction"] = a.spheres ? nlohmann::json(a.interior_fcc_fraction) : null;
  j["structure_counts"] = a.spheres ? counts_json(a.counts) : null;
  j["interior_structure_counts"] = a.spheres ? counts_json(a.interior_counts) : null;
  j["has_lattice"] = a.has_lattice;
  j["vacancies"] = a.has_lattice ? nlohmann::json(a.vacancies) : null;
  j["defect_percent"] = a.has_lattice ? nlohmann::json(a.defect_percent) : null;
  j["complete_layers"] = a.has_lattice && a.spheres ? nlohmann::json(a.complete_layers) : null;
  j["top_layer"] = a.has_lattice && a.spheres ? nlohmann::json(a.top_layer) : null;
  j["lattice_within_0_05d"] = a.has_lattice && a.spheres ? nlohmann::json(a.within_0_05) : null;
  j["lattice_within_0_15d"] = a.has_lattice && a.spheres ? nlohmann::json(a.within_0_15) : null;
  j["packing_efficiency"] = optional_json(a.packing_efficiency);
  j["packing_efficiency_deep"] = optional_json(a.packing_efficiency_deep);
  j["interior_local_packing_fraction"] =
      a.spheres ? nlohmann::json{{"mean", a.interior_local_packing_fraction.mean},
                                 {"sd", a.interior_local_packing_fraction.sd},
                                 {"count", a.interior_local_packing_fraction.count}}
                : null;
  j["eg"] = a.eg;
  j["eg_lower"] = optional_json(a.eg_lower);
  j["eg_upper"] = optional_json(a.eg_upper);
  j["eg_fraction"] = optional_json(a.eg_fraction);
  j["max_overlap_d"] = a.max_overlap_d;
  j["max_wall_overlap_d"] = a.max_wall_overlap_d;
  j["escaped"] = a.escaped;
  j["escaped_flag"] = a.escaped > 0;
  j["aligned_fraction_5deg"] = a.spheres ? null : nlohmann::json(a.aligned_fraction_5deg);
  j["aligned_fraction_10deg"] = a.spheres ? null : nlohmann::json(a.aligned_fraction_10deg);
  j["on_node_fraction"] = a.spheres ? null : nlohmann::json(a.on_node_fraction);
  j["cubatic_p4"] = a.spheres ? null : nlohmann::json(a.cubatic_p4);
  j["bulk_solid_fraction"] = optional_json(a.bulk_solid_fraction);
  j["frame_was_found"] = a.spheres ? null : nlohmann::json(a.frame_was_found);
  j["found_vs_told_deg"] = a.spheres || a.found_vs_told_deg < 0 ? null : nlohmann::json(a.found_vs_told_deg);
  return j;
}

std::vector<ExtraColumn> analysis_columns(const PackingAnalysis& a) {
  std::vector<ExtraColumn> cols;
  const size_t n = size_t(a.particles);
  auto add = [&](const char* name, auto value_of) {
    ExtraColumn c{name, std::vector<double>(n)};
    for (size_t i = 0; i < n; ++i) c.values[i] = value_of(i);
    cols.push_back(std::move(c));
  };
  // -1 marks "not measured" in numeric columns (OVITO reads no NaN).
  auto or_missing = [](const std::vector<double>& v, size_t i) {
    return i < v.size() && std::isfinite(v[i]) ? v[i] : -1.0;
  };
  if (n == 0) return cols;
  if (a.spheres) add("structure", [&](size_t i) { return double(int(a.structure[i])); });
  add("interior", [&](size_t i) { return a.interior[i] ? 1.0 : 0.0; });
  add("wall", [&](size_t i) { return a.touching_wall[i] ? 1.0 : 0.0; });
  if (a.has_lattice) add("node_distance_d", [&](size_t i) { return or_missing(a.node_distance_d, i); });
  if (a.spheres) add("local_packing_fraction", [&](size_t i) { return or_missing(a.local_packing_fraction, i); });
  if (!a.spheres) {
    add("misorientation_deg", [&](size_t i) { return or_missing(a.misorientation_deg, i); });
    add("local_p4", [&](size_t i) { return or_missing(a.local_p4, i); });
  }
  return cols;
}

std::string fcc_vs_height_csv(const PackingAnalysis& a) {
  std::string out = "h_m,h_d,particles_below,fcc_below,fcc_fraction_below\n";
  char line[160];
  for (const FccHeightRow& r : a.fcc_vs_height) {
    std::snprintf(line, sizeof line, "%.9g,%.6g,%d,%d,%.9g\n", r.h_m, r.h_m / a.size_m, r.counted, r.fcc,
                  r.counted > 0 ? double(r.fcc) / r.counted : 0.0);
    out += line;
  }
  return out;
}

std::string efficiency_csv(const PackingAnalysis& a) {
  std::string out = "n,surface_height_m,rho,rho_ideal,e,e_deep\n";
  char line[160];
  for (const EfficiencyRow& r : a.efficiency) {
    std::snprintf(line, sizeof line, "%d,%.9g,%.9g,%.9g,%.9g,%.9g\n", r.n, r.surface_height_m, r.rho, r.rho_ideal, r.e,
                  r.e_deep);
    out += line;
  }
  return out;
}

}  // namespace packsim
