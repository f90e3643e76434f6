// The composed analysis on synthetic packings with known answers (paper Appendix 3-5).
#include "analysis/packing_analysis.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "analysis/hsp_formulas.h"
#include "geometry/container_factory.h"
#include "geometry/hsp_lattice.h"

namespace packsim {
namespace {

constexpr double kD = 0.005;

ScenarioSpec hsp_spec() {
  ScenarioSpec s;
  s.container.kind = ContainerKind::Tetra1;
  s.container.edge_m = 0.15;
  s.particles.diameter_m = kD;
  return s;
}

Snapshot spheres_at(const std::vector<Eigen::Vector3d>& centres) {
  Snapshot s;
  int id = 1;
  for (const auto& c : centres) {
    ParticleRecord p;
    p.id = id++;
    p.position_m = c;
    p.radius_m = kD / 2;
    s.particles.push_back(p);
  }
  return s;
}

std::vector<Eigen::Vector3d> ideal_hsp(int layers) {
  std::vector<Eigen::Vector3d> c;
  for (const LatticeNode& n : hsp_fcc_nodes(kD, layers)) c.push_back(n.position_m);
  return c;
}

TEST(PackingAnalysis, IdealHspCrystalIsPerfectOnEveryMeasure) {
  const int n = 10;
  const ScenarioSpec spec = hsp_spec();
  const Container container = build_container(spec.container, ".");
  const PackingAnalysis a = analyze_packing(spheres_at(ideal_hsp(n)), spec, container);
  EXPECT_EQ(a.particles, hsp_total_count(n));
  EXPECT_GT(a.interior_count, 50);
  EXPECT_DOUBLE_EQ(a.interior_fcc_fraction, 1.0);  // every interior particle FCC, none excepted
  EXPECT_EQ(a.vacancies, 0);
  EXPECT_EQ(a.complete_layers, n);
  ASSERT_TRUE(a.packing_efficiency.has_value());
  EXPECT_NEAR(*a.packing_efficiency, 1.0, 1e-9);
  // Below the top, layer n+1's caps reach under H(n): e(n) = 1 + 3(sqrt2 - 1)/(2n) exactly,
  // and e_deep, which allows for them, is 1.
  ASSERT_EQ(a.efficiency.size(), size_t(n));
  EXPECT_NEAR(a.efficiency[4].e, 1 + 3 * (std::sqrt(2.0) - 1) / 10, 1e-9);
  ASSERT_TRUE(a.packing_efficiency_deep.has_value());
  EXPECT_NEAR(*a.packing_efficiency_deep, 1.0, 1e-9);
  // A complete top layer is the ground state: E_g on the lower bound (Eq. 8).
  ASSERT_TRUE(a.eg_lower && a.eg_fraction);
  EXPECT_NEAR(a.eg, *a.eg_lower, 1e-9 * a.eg);
  EXPECT_NEAR(*a.eg_fraction, 0.0, 1e-9);
  EXPECT_LT(a.max_overlap_d, 1e-9);
  EXPECT_EQ(a.escaped, 0);
  // Interior Voronoi cells of an ideal FCC: pi / (3 sqrt 2) (paper: 0.740 +- 0.005).
  EXPECT_NEAR(a.interior_local_packing_fraction.mean, 3.14159265358979 / (3 * std::sqrt(2.0)), 1e-6);
  // Fig. A2b: the cumulative FCC fraction, walls excluded, is 1 up to the incomplete top.
  // Below the top layer every counted sphere has its full shell.
  const double top_layer_z = hsp_layer_centre_height_m(kD, n);
  int rows_checked = 0;
  for (const FccHeightRow& row : a.fcc_vs_height) {
    if (row.h_m >= top_layer_z - 0.1 * kD) continue;
    EXPECT_EQ(row.fcc, row.counted) << "below h = " << row.h_m / kD << " d";
    rows_checked += row.counted > 0 ? 1 : 0;
  }
  EXPECT_GT(rows_checked, 5);
}

TEST(PackingAnalysis, RemovedInteriorSpheresAreExactlyTheVacancies) {
  const ScenarioSpec spec = hsp_spec();
  const Container container = build_container(spec.container, ".");
  std::vector<Eigen::Vector3d> c = ideal_hsp(14);
  // Remove three spheres deep inside (layers 3-9 of 14, off the walls), far apart.
  std::vector<size_t> remove;
  for (size_t i = 0; i < c.size() && remove.size() < 3; ++i) {
    const double z = c[i].z() / kD;
    if (z > 2.5 && z < 7.0 && container.wall_distance_m(c[i]) > 1.0 * kD &&
        (remove.empty() || (c[i] - c[remove.back()]).norm() > 3 * kD)) {
      remove.push_back(i);
    }
  }
  ASSERT_EQ(remove.size(), 3u);
  std::vector<Eigen::Vector3d> removed_m;
  for (size_t i : remove) removed_m.push_back(c[i]);
  for (auto it = remove.rbegin(); it != remove.rend(); ++it) c.erase(c.begin() + long(*it));
  const PackingAnalysis a = analyze_packing(spheres_at(c), spec, container);
  EXPECT_EQ(a.vacancies, 3);
  ASSERT_EQ(a.vacancy_list.size(), 3u);  // vacancies.csv: one row per vacancy, at the removed nodes
  for (const VacancyRecord& v : a.vacancy_list) {
    EXPECT_EQ(v.shell_ids.size(), 12u);
    double nearest_removed_m = 1;
    for (const Eigen::Vector3d& r : removed_m) nearest_removed_m = std::min(nearest_removed_m, (r - v.node_m).norm());
    EXPECT_LT(nearest_removed_m, 1e-9 * kD);
  }
  EXPECT_NEAR(a.defect_percent, 300.0 / double(c.size()), 1e-12);
  EXPECT_LT(a.interior_fcc_fraction, 1.0);  // the vacancies' neighbours lose their FCC shell
}

TEST(PackingAnalysis, RandomPackingInABoxIsNotACrystal) {
  ScenarioSpec spec;
  spec.container.kind = ContainerKind::Box;
  spec.container.size_m = {0.06, 0.06, 0.06};
  spec.particles.diameter_m = kD;
  const Container container = build_container(spec.container, ".");
  // Random sequential addition of hard spheres: disordered by construction.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(kD / 2, 0.06 - kD / 2);
  std::vector<Eigen::Vector3d> c;
  for (int attempt = 0; attempt < 200000 && c.size() < 600; ++attempt) {
    const Eigen::Vector3d p(u(rng) - 0.03, u(rng) - 0.03, u(rng));
    bool free = true;
    for (const auto& q : c) free = free && (p - q).norm() >= kD;
    if (free) c.push_back(p);
  }
  const PackingAnalysis a = analyze_packing(spheres_at(c), spec, container);
  EXPECT_FALSE(a.has_lattice);
  EXPECT_LT(a.interior_fcc_fraction, 0.05);
  EXPECT_LT(a.interior_local_packing_fraction.mean, 0.55);
  EXPECT_EQ(a.escaped, 0);
}

TEST(PackingAnalysis, JsonCarriesTheNamesOthersDependOn) {
  const ScenarioSpec spec = hsp_spec();
  const Container container = build_container(spec.container, ".");
  const nlohmann::json j = analysis_json(analyze_packing(spheres_at(ideal_hsp(4)), spec, container));
  for (const char* key : {"interior_fcc_fraction", "interior_count", "vacancies", "defect_percent", "complete_layers",
                          "packing_efficiency", "eg", "eg_lower", "eg_upper", "max_overlap_d", "escaped",
                          "aligned_fraction_5deg", "aligned_fraction_10deg", "cubatic_p4"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(j["aligned_fraction_5deg"].is_null());  // a sphere packing has no dice measures
  EXPECT_EQ(j["complete_layers"], 4);
}

TEST(PackingAnalysis, AnEscapedSphereIsFlagged) {
  const ScenarioSpec spec = hsp_spec();
  const Container container = build_container(spec.container, ".");
  std::vector<Eigen::Vector3d> c = ideal_hsp(3);
  c.push_back({0.2, 0.0, 0.01});  // far outside the walls
  const nlohmann::json j = analysis_json(analyze_packing(spheres_at(c), spec, container));
  EXPECT_EQ(j["escaped"], 1);
  EXPECT_EQ(j["escaped_flag"], true);
}

}  // namespace
}  // namespace packsim

namespace packsim {
namespace {

TEST(PackingAnalysis, RandomSequentialAdditionInTheHspIsFarFromTheCrystal) {
  const ScenarioSpec spec = hsp_spec();
  const Container container = build_container(spec.container, ".");
  // Hard spheres placed at random below 8 d (no gravity, no contact): a random packing.
  std::mt19937_64 rng(11);
  const double h = 8 * kD;
  std::uniform_real_distribution<double> ux(-h, h), uz(0, h);
  std::vector<Eigen::Vector3d> c;
  for (int attempt = 0; attempt < 400000 && c.size() < 250; ++attempt) {
    const Eigen::Vector3d p(ux(rng), ux(rng), uz(rng));
    if (!container.contains(p, kD / 2)) continue;
    bool free = true;
    for (const auto& q : c) free = free && (p - q).norm() >= kD;
    if (free) c.push_back(p);
  }
  ASSERT_GT(c.size(), 80u);  // RSA in this region saturates near 95 spheres
  const PackingAnalysis a = analyze_packing(spheres_at(c), spec, container);
  EXPECT_LT(a.within_0_15, 0.5);  // most spheres are off the ideal nodes
  ASSERT_FALSE(a.efficiency.empty());
  EXPECT_LT(a.efficiency[4].e, 0.8);  // e(5) well below 1
  EXPECT_LT(double(a.counts[int(StructureType::FCC)]) / a.particles, 0.05);
}

}  // namespace
}  // namespace packsim
