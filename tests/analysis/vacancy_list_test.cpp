// The vacancy list on synthetic HSP crystals with holes made on purpose: each record must
// name the hole's node and the particles around it as a brute-force search over the
// packing finds them.
#include "analysis/vacancy_list.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/container_factory.h"
#include "geometry/hsp_lattice.h"

namespace packsim {
namespace {

using Eigen::Vector3d;

constexpr double kD = 0.005;
constexpr int kLayers = 8;  // N(8) = 120 spheres

IdealLattice hsp_lattice() {
  ContainerSpec c;
  c.kind = ContainerKind::Tetra1;
  c.edge_m = 0.15;
  return *ideal_lattice(c, ParticleShape::Sphere, kD, hsp_layer_centre_height_m(kD, kLayers + 1));
}

// The ideal crystal of kLayers layers as particles with ids 1..N in node order.
std::vector<ParticleRecord> hsp_crystal() {
  std::vector<ParticleRecord> out;
  for (const LatticeNode& n : hsp_fcc_nodes(kD, kLayers)) {
    ParticleRecord p;
    p.id = int(out.size()) + 1;
    p.position_m = n.position_m;
    p.radius_m = kD / 2;
    out.push_back(p);
  }
  return out;
}

std::vector<Vector3d> centres(const std::vector<ParticleRecord>& particles) {
  std::vector<Vector3d> c;
  for (const ParticleRecord& p : particles) c.push_back(p.position_m);
  return c;
}

// An interior particle of `layer`: every one of its 12 neighbours present (so the hole it
// leaves has a full shell), counted by brute force.
size_t interior_particle(const std::vector<ParticleRecord>& crystal, int layer) {
  for (size_t i = 0; i < crystal.size(); ++i) {
    if (std::abs(crystal[i].position_m.z() - hsp_layer_centre_height_m(kD, layer)) > 1e-9) continue;
    int shell = 0;
    for (const ParticleRecord& q : crystal) shell += std::abs((q.position_m - crystal[i].position_m).norm() - kD) < 1e-9;
    if (shell == 12) return i;
  }
  return crystal.size();
}

TEST(VacancyList, AHoleInTheCrystalIsNamedWithItsCoverAndItsShell) {
  const IdealLattice lattice = hsp_lattice();
  std::vector<ParticleRecord> crystal = hsp_crystal();
  const size_t removed = interior_particle(crystal, 5);
  ASSERT_LT(removed, crystal.size());
  const Vector3d hole_m = crystal[removed].position_m;
  // Brute force: the shell is every particle at 1 d from the hole; the cover those above it.
  std::vector<int> shell, cover;
  for (const ParticleRecord& q : crystal) {
    if (std::abs((q.position_m - hole_m).norm() - kD) > 1e-9) continue;
    shell.push_back(q.id);
    if (q.position_m.z() > hole_m.z() + 1e-9) cover.push_back(q.id);
  }
  ASSERT_EQ(shell.size(), 12u);
  ASSERT_EQ(cover.size(), 4u);  // {100} layers: four spheres of the layer above rest on it
  crystal.erase(crystal.begin() + long(removed));

  const LatticeFit fit = fit_lattice(centres(crystal), lattice, 0.15);
  ASSERT_EQ(fit.vacancies, 1);
  const std::vector<VacancyRecord> list = describe_vacancies(crystal, lattice, fit);
  ASSERT_EQ(list.size(), 1u);
  const VacancyRecord& v = list[0];
  EXPECT_EQ(v.node, fit.vacant_nodes[0]);
  EXPECT_EQ(v.layer, 5);
  EXPECT_LT((v.node_m - hole_m).norm(), 1e-12);
  EXPECT_EQ(v.covering_ids, cover);  // ascending
  std::vector<int> listed_shell = v.shell_ids;
  std::sort(listed_shell.begin(), listed_shell.end());
  EXPECT_EQ(listed_shell, shell);
  EXPECT_NEAR(v.nearest_distance_d, 1.0, 1e-12);
  EXPECT_EQ(v.nearest_id, shell.front());  // all 12 at 1 d: the tie goes to the lowest id
}

TEST(VacancyList, AParticlePushedOffItsNodeIsTheNearestAndListedFirst) {
  // Lifted by 0.4 d it leaves its node empty (beyond 0.15 d) but is still the nearest
  // particle to it, and the first of its shell: a misplaced particle, not a missing one.
  const IdealLattice lattice = hsp_lattice();
  std::vector<ParticleRecord> crystal = hsp_crystal();
  const size_t moved = interior_particle(crystal, 5);
  ASSERT_LT(moved, crystal.size());
  crystal[moved].position_m.z() += 0.4 * kD;
  const LatticeFit fit = fit_lattice(centres(crystal), lattice, 0.15);
  const std::vector<VacancyRecord> list = describe_vacancies(crystal, lattice, fit);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].nearest_id, crystal[moved].id);
  EXPECT_NEAR(list[0].nearest_distance_d, 0.4, 1e-12);
  ASSERT_EQ(list[0].shell_ids.size(), 13u);  // 12 neighbours at 1 d and the lifted one
  EXPECT_EQ(list[0].shell_ids.front(), crystal[moved].id);
  // The covering nodes keep their own spheres: the lifted one is 0.77 d from each.
  EXPECT_EQ(list[0].covering_ids.size(), 4u);
}

TEST(VacancyList, APerfectCrystalHasNone) {
  const IdealLattice lattice = hsp_lattice();
  const std::vector<ParticleRecord> crystal = hsp_crystal();
  const LatticeFit fit = fit_lattice(centres(crystal), lattice, 0.15);
  EXPECT_TRUE(describe_vacancies(crystal, lattice, fit).empty());
  EXPECT_EQ(vacancies_csv({}), "node,layer,x_m,y_m,z_m,covering_ids,nearest_id,nearest_distance_d,shell_ids\n");
}

TEST(VacancyList, CsvKeepsOneRowPerVacancyWithSpaceSeparatedIds) {
  VacancyRecord v;
  v.node = 17;
  v.layer = 4;
  v.node_m = Vector3d(0.001, -0.002, 0.0125);
  v.covering_ids = {31, 40};
  v.nearest_id = 9;
  v.nearest_distance_d = 0.25;
  v.shell_ids = {9, 12, 31, 40};
  VacancyRecord open = v;
  open.covering_ids.clear();
  const std::string csv = vacancies_csv({v, open});
  std::istringstream in(csv);
  std::string header, row, second;
  std::getline(in, header);
  std::getline(in, row);
  std::getline(in, second);
  EXPECT_EQ(row, "17,4,0.001,-0.002,0.0125,31 40,9,0.25,9 12 31 40");
  EXPECT_EQ(second, "17,4,0.001,-0.002,0.0125,,9,0.25,9 12 31 40");  // an empty list is an empty field
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
}

}  // namespace
}  // namespace packsim
