// analyze_packing: every structure measure of one packing, as `packsim analyze` prints it
// and `packsim run` stores it under summary.json "analysis". It composes the individual
// analyses (a-CNA, lattice fit, packing efficiency, Voronoi, energy bounds, overlap audit,
// cube alignment); each of those is a pure function of the packing and the container.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/structure_types.h"
#include "analysis/vacancy_list.h"
#include "geometry/container.h"
#include "io/lammps_dump.h"
#include "io/snapshot.h"
#include "scenario/scenario_spec.h"

namespace packsim {

struct MeanSd {
  double mean = 0, sd = 0;
  int count = 0;
};

// One row of the cumulative FCC fraction below height h (paper Fig. A2b).
struct FccHeightRow {
  double h_m = 0;
  int counted = 0;  // particles below h, wall-touching ones excluded
  int fcc = 0;
};

// e(n) of the HSP (paper Eq. 5, Fig. A3b).
struct EfficiencyRow {
  int n = 0;
  double surface_height_m = 0;  // H(n)
  double rho = 0, rho_ideal = 0, e = 0;
  // e against the ideal crystal whose layer n+1 is complete too: its spheres reach below
  // H(n) by (sqrt 2 - 1)/2 of a volume each, so that crystal has e(n) = 1 + 3(sqrt 2 - 1)/(2n).
  // 1 for every layer of a perfect crystal that has a complete layer above it.
  double e_deep = 0;
};

struct PackingAnalysis {
  bool spheres = true;
  int particles = 0;
  double size_m = 0;  // d or cube edge

  // Per particle, in snapshot order.
  std::vector<StructureType> structure;
  std::vector<bool> interior;      // not touching a wall, not in the incomplete top layers
  std::vector<bool> touching_wall;
  std::vector<double> node_distance_d;   // to the ideal lattice; empty without a lattice
  std::vector<double> local_packing_fraction;  // Voronoi; spheres only
  std::vector<double> misorientation_deg;      // cubes only
  std::vector<double> local_p4;                // cubes only

  // Spheres.
  StructureCounts counts{}, interior_counts{};
  int interior_count = 0;
  double interior_fcc_fraction = 0;
  MeanSd interior_local_packing_fraction;
  std::vector<FccHeightRow> fcc_vs_height;

  // Lattice (containers with a known ideal lattice).
  bool has_lattice = false;
  int vacancies = 0;
  std::vector<VacancyRecord> vacancy_list;  // one per vacancy (vacancies.csv)
  double defect_percent = 0;
  int complete_layers = 0, top_layer = 0;
  double within_0_05 = 0, within_0_15 = 0;

  // HSP closed forms (tetra1 with spheres).
  bool hsp = false;
  std::vector<EfficiencyRow> efficiency;
  std::optional<double> packing_efficiency;       // e(n) of the highest complete layer
  std::optional<double> packing_efficiency_deep;  // e_deep of the layer under it
  double eg = 0;
  std::optional<double> eg_lower, eg_upper, eg_fraction;

  // Audit.
  double max_overlap_d = 0, max_wall_overlap_d = 0;
  int escaped = 0;

  // Cubes.
  double aligned_fraction_5deg = 0, aligned_fraction_10deg = 0, on_node_fraction = 0;
  double cubatic_p4 = 0;
  // Box containers: the solid fraction of the bulk (analysis/bulk_solid_fraction.h).
  std::optional<double> bulk_solid_fraction;
  bool frame_was_found = false;
  double found_vs_told_deg = -1;
};

PackingAnalysis analyze_packing(const Snapshot& packing, const ScenarioSpec& spec, const Container& container);

// The ideal lattice (ideal_lattice.h) the analysis fits a packing of `spec` in `container`
// to: its nodes up to one particle size above `highest_centre_m`, the highest centre, capped at
// the rim (an escaped particle far above must not grow the node set, whose size goes as the
// cube of this height). Empty where the container has no known lattice.
std::optional<IdealLattice> packing_lattice(const ScenarioSpec& spec, const Container& container,
                                           double highest_centre_m);

// summary.json "analysis": the names other tools rely on (null where a measure does not apply).
nlohmann::json analysis_json(const PackingAnalysis& a);

// Per-particle labels as extra dump columns, for OVITO's colour coding.
std::vector<ExtraColumn> analysis_columns(const PackingAnalysis& a);

std::string fcc_vs_height_csv(const PackingAnalysis& a);
std::string efficiency_csv(const PackingAnalysis& a);

}  // namespace packsim
