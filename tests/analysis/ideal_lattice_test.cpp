// Ideal lattices of the Table 1 tetrahedra and the corner, and the lattice fit / point
// defects of paper Appendix 4, on synthetic packings built from those lattices.
#include "analysis/ideal_lattice.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

#include <Eigen/Dense>

#include "geometry/container_factory.h"
#include "geometry/crystal_orientation.h"
#include "geometry/hsp_lattice.h"
#include "geometry/table1.h"

namespace packsim {
namespace {

using Eigen::Vector3d;

const double kS2 = std::sqrt(2.0);

ContainerSpec container_of(ContainerKind kind) {
  ContainerSpec c;
  c.kind = kind;
  c.edge_m = 0.15;  // the lattice does not depend on the edge: the walls meet at the apex
  return c;
}

std::vector<Plane> walls_of(ContainerKind kind) {
  return build_container(container_of(kind), "").wall_planes();
}

double min_wall_distance(const std::vector<Plane>& walls, const Vector3d& p) {
  double m = INFINITY;
  for (const Plane& w : walls) m = std::min(m, w.distance_m(p));
  return m;
}

// Brute force: indices j != i with |p_j - p_i| within [lo, hi].
std::vector<int> nodes_between(const std::vector<Vector3d>& nodes, size_t i, double lo, double hi) {
  std::vector<int> out;
  for (size_t j = 0; j < nodes.size(); ++j) {
    if (j == i) continue;
    const double r = (nodes[j] - nodes[i]).norm();
    if (r >= lo && r <= hi) out.push_back(static_cast<int>(j));
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// The HSP: the anchored lattice must be the packing of paper Appendix 3.

class HspIdealLattice : public ::testing::TestWithParam<double> {};

TEST_P(HspIdealLattice, ReproducesHspFccNodes) {
  const double d = GetParam();
  const int layers = 30;
  const auto expected = hsp_fcc_nodes(d, layers);
  const auto lattice =
      ideal_lattice(container_of(ContainerKind::Tetra1), ParticleShape::Sphere, d,
                    hsp_layer_centre_height_m(d, layers));
  ASSERT_TRUE(lattice);
  ASSERT_EQ(lattice->nodes_m.size(), expected.size());
  ASSERT_EQ(lattice->layer_size.size(), static_cast<size_t>(layers));
  for (int i = 1; i <= layers; ++i) EXPECT_EQ(lattice->layer_size[i - 1], i * (i + 1) / 2);  // Eq. 1
  EXPECT_DOUBLE_EQ(lattice->spacing_m, d);

  // Match node by node on a 1e-6 d grid (coordinates are irrational multiples of d, so
  // none sits on a grid boundary), then compare exactly to round-off.
  auto key = [&](const Vector3d& p) {
    return std::make_tuple(std::llround(p.x() / (1e-6 * d)), std::llround(p.y() / (1e-6 * d)),
                           std::llround(p.z() / (1e-6 * d)));
  };
  std::map<std::tuple<long long, long long, long long>, size_t> index;
  for (size_t i = 0; i < lattice->nodes_m.size(); ++i) index[key(lattice->nodes_m[i])] = i;
  ASSERT_EQ(index.size(), expected.size());
  for (const LatticeNode& node : expected) {
    const auto it = index.find(key(node.position_m));
    ASSERT_NE(it, index.end()) << "missing node " << node.position_m.transpose();
    // 1e-12 d: rotation and anchor round-off on coordinates up to ~30 d.
    EXPECT_LT((lattice->nodes_m[it->second] - node.position_m).norm(), 1e-12 * d);
    EXPECT_EQ(lattice->layer[it->second], node.layer);
  }
}

TEST_P(HspIdealLattice, CoveringNodesAreTheFourAboveInTheNextSquareLayer) {
  // {100} layers: a node of layer i is covered by the nodes at distance d in layer i + 1,
  // four of them away from the walls; brute force over all nodes.
  const double d = GetParam();
  const auto lattice = ideal_lattice(container_of(ContainerKind::Tetra1), ParticleShape::Sphere, d,
                                     hsp_layer_centre_height_m(d, 12));
  ASSERT_TRUE(lattice);
  const auto walls = walls_of(ContainerKind::Tetra1);
  int interior = 0;
  for (size_t i = 0; i < lattice->nodes_m.size(); ++i) {
    std::set<int> expected;
    for (int j : nodes_between(lattice->nodes_m, i, d * (1 - 1e-9), d * (1 + 1e-9)))
      if (lattice->nodes_m[j].z() > lattice->nodes_m[i].z() + 0.5 * d) expected.insert(j);
    const std::set<int> got(lattice->above[i].begin(), lattice->above[i].end());
    EXPECT_EQ(got, expected) << "node " << i;
    for (int j : got) EXPECT_EQ(lattice->layer[j], lattice->layer[i] + 1);
    if (min_wall_distance(walls, lattice->nodes_m[i]) > 1.5 * d && lattice->layer[i] < 12) {
      EXPECT_EQ(got.size(), 4u) << "node " << i;
      ++interior;
    }
  }
  EXPECT_GT(interior, 10);
}

INSTANTIATE_TEST_SUITE_P(Diameters, HspIdealLattice, ::testing::Values(0.005, 1.0));

// ---------------------------------------------------------------------------------------
// Every container with a lattice: tetra1..5 (FCC, spheres) and the corner (simple cubic, cubes).

struct LatticeCase {
  ContainerKind kind;
  ParticleShape shape;
  int neighbours;  // coordination of an interior node: 12 (FCC) or 6 (simple cubic)
  double z_max_sizes;  // high enough for interior nodes, low enough for brute-force checks
};

std::string case_name(const ::testing::TestParamInfo<LatticeCase>& info) {
  return to_string(info.param.kind);
}

class EachLattice : public ::testing::TestWithParam<LatticeCase> {
 protected:
  static constexpr double kSize = 0.005;
  const double z_max_m_ = GetParam().z_max_sizes * kSize;
  IdealLattice build() const {
    const auto lattice = ideal_lattice(container_of(GetParam().kind), GetParam().shape, kSize, z_max_m_);
    if (!lattice) throw std::runtime_error("no lattice");
    return *lattice;
  }
};

TEST_P(EachLattice, FirstNodeTouchesTheThreeWallsAndNoneIsCloser) {
  const IdealLattice lattice = build();
  const auto walls = walls_of(GetParam().kind);
  ASSERT_EQ(walls.size(), 3u);
  ASSERT_GT(lattice.nodes_m.size(), 100u);
  EXPECT_EQ(lattice.layer_size[0], 1);  // the apex node alone is lowest
  // 1e-12 size: round-off of coordinates up to ~10 sizes.
  for (const Plane& w : walls) EXPECT_NEAR(w.distance_m(lattice.nodes_m[0]), kSize / 2, 1e-12 * kSize);
  for (const Vector3d& p : lattice.nodes_m) {
    EXPECT_GE(min_wall_distance(walls, p), kSize / 2 - 1e-12 * kSize);
    EXPECT_LE(p.z(), z_max_m_ + 1e-12 * kSize);
    EXPECT_GE(p.z(), lattice.nodes_m[0].z());
  }
}

TEST_P(EachLattice, NearestNeighboursAtOneSpacingAndFullCoordinationInside) {
  const IdealLattice lattice = build();
  const auto walls = walls_of(GetParam().kind);
  int interior = 0;
  for (size_t i = 0; i < lattice.nodes_m.size(); ++i) {
    // No two nodes closer than one spacing; every node has a neighbour at exactly one.
    EXPECT_TRUE(nodes_between(lattice.nodes_m, i, 0, kSize * (1 - 1e-9)).empty()) << "node " << i;
    const auto at_spacing = nodes_between(lattice.nodes_m, i, kSize * (1 - 1e-9), kSize * (1 + 1e-9));
    EXPECT_FALSE(at_spacing.empty()) << "node " << i;
    // Interior: all its lattice neighbours are in the set (>= 1/2 size from walls, below z_max).
    const Vector3d& p = lattice.nodes_m[i];
    if (min_wall_distance(walls, p) >= 1.5 * kSize && p.z() <= z_max_m_ - kSize) {
      EXPECT_EQ(static_cast<int>(at_spacing.size()), GetParam().neighbours) << "node " << i;
      ++interior;
    }
  }
  EXPECT_GE(interior, 5);
}

TEST_P(EachLattice, NodesAreExactlyTheLatticeSitesThatFit) {
  // Brute-force enumeration of the same lattice over a cube of integer coordinates (FCC: the
  // cubic frame of fcc_lattice_rotation, sites with h + k + l even, step d/sqrt 2; simple
  // cubic: the wall normals, step e), through the first node, against the node set.
  const IdealLattice lattice = build();
  const auto walls = walls_of(GetParam().kind);
  const bool fcc = GetParam().shape == ParticleShape::Sphere;
  Eigen::Matrix3d basis;
  if (fcc) {
    const int number = 1 + static_cast<int>(GetParam().kind) - static_cast<int>(ContainerKind::Tetra1);
    basis = *fcc_lattice_rotation(table1_tetrahedron(number, 0.15)) * (kSize / kS2);
  } else {
    const auto n = inward_face_normals(trirectangular_corner(0.15));
    for (int i = 0; i < 3; ++i) basis.col(i) = n[i] * kSize;
  }
  const Vector3d origin = lattice.nodes_m[0];
  // Every node is an integer combination of the basis; the cube spans them all plus a margin.
  const Eigen::Matrix3d to_q = basis.inverse();
  int span = 0;
  for (const Vector3d& p : lattice.nodes_m) {
    const Vector3d q = to_q * (p - origin);
    EXPECT_LT((q - q.array().round().matrix()).norm(), 1e-9);
    span = std::max(span, static_cast<int>(std::lround(q.cwiseAbs().maxCoeff())));
  }
  span += 3;
  std::multiset<std::tuple<long long, long long, long long>> found, expected;
  auto key = [&](const Vector3d& p) {
    return std::make_tuple(std::llround(p.x() / (1e-6 * kSize)), std::llround(p.y() / (1e-6 * kSize)),
                           std::llround(p.z() / (1e-6 * kSize)));
  };
  for (int h = -span; h <= span; ++h)
    for (int k = -span; k <= span; ++k)
      for (int l = -span; l <= span; ++l) {
        if (fcc && (h + k + l) % 2 != 0) continue;
        const Vector3d p = origin + basis * Vector3d(h, k, l);
        if (p.z() > z_max_m_ + 1e-9 * kSize || min_wall_distance(walls, p) < kSize / 2 - 1e-9 * kSize) continue;
        found.insert(key(p));
      }
  for (const Vector3d& p : lattice.nodes_m) expected.insert(key(p));
  EXPECT_EQ(found.size(), expected.size());
  EXPECT_TRUE(found == expected);
}

TEST_P(EachLattice, EveryNodeAboveTheFirstRestsStablyOnNodesAndWalls) {
  // The anchored lattice is the one a packing forms only if each node, filled from below,
  // is a resting place: at least 3 contacts (nodes below at one spacing, touching walls),
  // and +z (the support gravity needs) inside the cone of three of their contact normals.
  const IdealLattice lattice = build();
  const auto walls = walls_of(GetParam().kind);
  for (size_t i = 1; i < lattice.nodes_m.size(); ++i) {
    const Vector3d& p = lattice.nodes_m[i];
    std::vector<Vector3d> normals;
    for (int j : nodes_between(lattice.nodes_m, i, kSize * (1 - 1e-9), kSize * (1 + 1e-9)))
      if (lattice.nodes_m[j].z() < p.z() - 1e-9 * kSize) normals.push_back((p - lattice.nodes_m[j]) / kSize);
    for (const Plane& w : walls)
      if (std::abs(w.distance_m(p) - kSize / 2) < 1e-9 * kSize) normals.push_back(w.normal);
    EXPECT_GE(normals.size(), 3u) << "node " << i << " at " << p.transpose();
    bool supported = false;
    for (size_t a = 0; a < normals.size() && !supported; ++a)
      for (size_t b = a + 1; b < normals.size() && !supported; ++b)
        for (size_t c = b + 1; c < normals.size() && !supported; ++c) {
          Eigen::Matrix3d m;
          m << normals[a], normals[b], normals[c];
          if (std::abs(m.determinant()) < 1e-9) continue;
          supported = m.fullPivLu().solve(Vector3d::UnitZ()).minCoeff() >= -1e-12;
        }
    EXPECT_TRUE(supported) << "node " << i << " at " << p.transpose();
  }
}

TEST_P(EachLattice, LayersAreHorizontalAndOrderedAndCoversLieAbove) {
  const IdealLattice lattice = build();
  const size_t n = lattice.nodes_m.size();
  ASSERT_EQ(lattice.layer.size(), n);
  ASSERT_EQ(lattice.above.size(), n);
  int total = 0;
  for (int s : lattice.layer_size) total += s;
  EXPECT_EQ(total, static_cast<int>(n));
  // Nodes come layer by layer; one layer is one height (to 1e-6 spacing), and heights rise.
  std::map<int, std::pair<double, double>> z_range;
  for (size_t i = 0; i < n; ++i) {
    if (i > 0) {
      EXPECT_GE(lattice.layer[i], lattice.layer[i - 1]);
    }
    auto [it, fresh] = z_range.try_emplace(lattice.layer[i], lattice.nodes_m[i].z(), lattice.nodes_m[i].z());
    it->second.first = std::min(it->second.first, lattice.nodes_m[i].z());
    it->second.second = std::max(it->second.second, lattice.nodes_m[i].z());
  }
  ASSERT_EQ(z_range.size(), lattice.layer_size.size());
  double previous_top = -INFINITY;
  for (const auto& [layer, range] : z_range) {
    EXPECT_LE(range.second - range.first, 1e-6 * kSize) << "layer " << layer;
    EXPECT_GT(range.first, previous_top + 1e-6 * kSize) << "layer " << layer;
    previous_top = range.second;
  }
  // Covers: nearest neighbours in a higher layer, and all of them (brute force).
  for (size_t i = 0; i < n; ++i) {
    std::set<int> expected;
    for (int j : nodes_between(lattice.nodes_m, i, kSize * (1 - 1e-9), kSize * (1 + 1e-9)))
      if (lattice.layer[j] > lattice.layer[i]) expected.insert(j);
    EXPECT_EQ(std::set<int>(lattice.above[i].begin(), lattice.above[i].end()), expected) << "node " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Containers, EachLattice,
    ::testing::Values(LatticeCase{ContainerKind::Tetra1, ParticleShape::Sphere, 12, 9},
                      LatticeCase{ContainerKind::Tetra2, ParticleShape::Sphere, 12, 14},
                      LatticeCase{ContainerKind::Tetra3, ParticleShape::Sphere, 12, 9},
                      LatticeCase{ContainerKind::Tetra4, ParticleShape::Sphere, 12, 9},
                      LatticeCase{ContainerKind::Tetra5, ParticleShape::Sphere, 12, 9},
                      LatticeCase{ContainerKind::Corner, ParticleShape::Cube, 6, 9}),
    case_name);

TEST(IdealLatticeLayers, PlanarLayersHoldTriangularNumbersOfNodes) {
  // tetra1 {100}, tetra2 {111}, tetra4 {110} and the corner's {111} simple-cubic layers are
  // triangles of 1, 3, 6, ... nodes: each layer is the previous one grown by a row.
  const double s = 1.0;
  for (auto [kind, shape] : {std::pair{ContainerKind::Tetra1, ParticleShape::Sphere},
                             std::pair{ContainerKind::Tetra2, ParticleShape::Sphere},
                             std::pair{ContainerKind::Tetra4, ParticleShape::Sphere},
                             std::pair{ContainerKind::Corner, ParticleShape::Cube}}) {
    const auto lattice = ideal_lattice(container_of(kind), shape, s, 12 * s);
    ASSERT_TRUE(lattice);
    ASSERT_GE(lattice->layer_size.size(), 10u) << to_string(kind);
    for (size_t i = 0; i < lattice->layer_size.size(); ++i)
      EXPECT_EQ(lattice->layer_size[i], static_cast<int>((i + 1) * (i + 2) / 2)) << to_string(kind);
  }
}

TEST(IdealLatticeLayers, Tetra3And5HaveRowsNotPlanesAsLayers) {
  // Their vertical is no lattice direction (tetra5: (sqrt 3, 0, 1)/2 in the cubic frame), so
  // only the horizontal rows of nodes share a height: each layer is collinear.
  for (ContainerKind kind : {ContainerKind::Tetra3, ContainerKind::Tetra5}) {
    const auto lattice = ideal_lattice(container_of(kind), ParticleShape::Sphere, 1.0, 10.0);
    ASSERT_TRUE(lattice);
    std::map<int, std::vector<Vector3d>> rows;
    for (size_t i = 0; i < lattice->nodes_m.size(); ++i) rows[lattice->layer[i]].push_back(lattice->nodes_m[i]);
    int long_rows = 0;
    for (const auto& [layer, row] : rows) {
      if (row.size() < 3) continue;
      ++long_rows;
      const Vector3d dir = (row.back() - row.front()).normalized();
      for (const Vector3d& p : row) EXPECT_LT((p - row.front()).cross(dir).norm(), 1e-9) << to_string(kind);
    }
    EXPECT_GT(long_rows, 10) << to_string(kind);
    EXPECT_GT(lattice->layer_size.size(), lattice->nodes_m.size() / 10) << to_string(kind);
  }
}

TEST(IdealLatticeKinds, NoLatticeForOtherContainersOrShapes) {
  const double s = 0.005;
  for (ContainerKind kind : {ContainerKind::Box, ContainerKind::Cylinder, ContainerKind::Hull, ContainerKind::Mesh})
    for (ParticleShape shape : {ParticleShape::Sphere, ParticleShape::Cube})
      EXPECT_FALSE(ideal_lattice(container_of(kind), shape, s, 0.05)) << to_string(kind);
  for (ContainerKind kind : {ContainerKind::Tetra1, ContainerKind::Tetra3, ContainerKind::Tetra5})
    EXPECT_FALSE(ideal_lattice(container_of(kind), ParticleShape::Cube, s, 0.05)) << to_string(kind);
  EXPECT_FALSE(ideal_lattice(container_of(ContainerKind::Corner), ParticleShape::Sphere, s, 0.05));
}

TEST(IdealLatticeKinds, EmptyBelowTheFirstNodeAndBadArgumentsThrow) {
  const double d = 1.0;
  const auto below = ideal_lattice(container_of(ContainerKind::Tetra1), ParticleShape::Sphere, d,
                                   hsp_layer_centre_height_m(d, 1) - 0.01 * d);
  ASSERT_TRUE(below);
  EXPECT_TRUE(below->nodes_m.empty());
  EXPECT_TRUE(below->layer_size.empty());
  const auto one = ideal_lattice(container_of(ContainerKind::Tetra1), ParticleShape::Sphere, d,
                                 hsp_layer_centre_height_m(d, 1));
  ASSERT_TRUE(one);
  EXPECT_EQ(one->nodes_m.size(), 1u);
  EXPECT_THROW(ideal_lattice(container_of(ContainerKind::Tetra1), ParticleShape::Sphere, 0.0, 1.0),
               std::invalid_argument);
  EXPECT_THROW(ideal_lattice(container_of(ContainerKind::Tetra1), ParticleShape::Sphere, d, INFINITY),
               std::invalid_argument);
}

// ---------------------------------------------------------------------------------------
// fit_lattice on the ideal HSP packing and its damaged copies.

constexpr double kD = 0.005;
constexpr int kLayers = 8;  // N(8) = 120 spheres

// The lattice two layers higher than the packing, so empty layers lie above it.
IdealLattice hsp_lattice() {
  return *ideal_lattice(container_of(ContainerKind::Tetra1), ParticleShape::Sphere, kD,
                        hsp_layer_centre_height_m(kD, kLayers + 2));
}

std::vector<Vector3d> hsp_packing(int layers) {
  std::vector<Vector3d> out;
  for (const LatticeNode& n : hsp_fcc_nodes(kD, layers)) out.push_back(n.position_m);
  return out;
}

// Index of the lattice node at p (exact lattice positions only).
int node_at(const IdealLattice& lattice, const Vector3d& p) {
  for (size_t j = 0; j < lattice.nodes_m.size(); ++j)
    if ((lattice.nodes_m[j] - p).norm() < 1e-9 * lattice.spacing_m) return static_cast<int>(j);
  return -1;
}

TEST(FitLattice, IdealHspPackingIsPerfect) {
  const IdealLattice lattice = hsp_lattice();
  const auto packing = hsp_packing(kLayers);
  const LatticeFit fit = fit_lattice(packing, lattice);
  ASSERT_EQ(fit.nearest_node.size(), packing.size());
  for (size_t i = 0; i < packing.size(); ++i) {
    EXPECT_LT(fit.node_distance_d[i], 1e-12);
    EXPECT_EQ(fit.nearest_node[i], node_at(lattice, packing[i]));
    EXPECT_EQ(fit.occupant[size_t(fit.nearest_node[i])], int(i));
  }
  EXPECT_EQ(fit.vacancies, 0);
  EXPECT_TRUE(fit.vacant_nodes.empty());
  EXPECT_EQ(fit.complete_layers, kLayers);
  EXPECT_EQ(fit.top_layer, kLayers);
  EXPECT_DOUBLE_EQ(fit.defect_percent, 0.0);
  EXPECT_DOUBLE_EQ(fit.fraction_within_0_05d, 1.0);
  EXPECT_DOUBLE_EQ(fit.fraction_within_0_15d, 1.0);
}

TEST(FitLattice, RemovedInteriorSpheresAreExactlyTheVacancies) {
  // Remove K spheres not touching a wall, below the top layer and not neighbours of each
  // other (so every one keeps an occupied cover): exactly those K nodes are vacant.
  const IdealLattice lattice = hsp_lattice();
  const auto walls = walls_of(ContainerKind::Tetra1);
  auto packing = hsp_packing(kLayers);
  std::vector<size_t> candidates;
  for (size_t i = 0; i < packing.size(); ++i)
    if (min_wall_distance(walls, packing[i]) > kD * (0.5 + 1e-6) &&
        packing[i].z() < hsp_layer_centre_height_m(kD, kLayers) - 0.5 * kD)
      candidates.push_back(i);
  ASSERT_GE(candidates.size(), 12u);
  std::mt19937 rng(7);
  std::shuffle(candidates.begin(), candidates.end(), rng);
  std::vector<size_t> removed;
  for (size_t c : candidates) {
    bool apart = true;
    for (size_t r : removed) apart = apart && (packing[c] - packing[r]).norm() > 1.5 * kD;
    if (apart) removed.push_back(c);
    if (removed.size() == 4) break;
  }
  ASSERT_EQ(removed.size(), 4u);
  std::set<int> expected;
  int lowest_layer = kLayers + 1;
  for (size_t r : removed) {
    const int node = node_at(lattice, packing[r]);
    expected.insert(node);
    lowest_layer = std::min(lowest_layer, lattice.layer[node]);
  }
  std::sort(removed.rbegin(), removed.rend());
  for (size_t r : removed) packing.erase(packing.begin() + static_cast<long>(r));

  const LatticeFit fit = fit_lattice(packing, lattice);
  EXPECT_EQ(fit.vacancies, 4);
  EXPECT_EQ(std::set<int>(fit.vacant_nodes.begin(), fit.vacant_nodes.end()), expected);
  EXPECT_NEAR(fit.defect_percent, 100.0 * 4 / packing.size(), 1e-12);
  EXPECT_EQ(fit.complete_layers, lowest_layer - 1);
  EXPECT_EQ(fit.top_layer, kLayers);
}

TEST(FitLattice, RemovedTopSpheresAreNoVacanciesButTheLayerIsIncomplete) {
  const IdealLattice lattice = hsp_lattice();
  auto packing = hsp_packing(kLayers);
  packing.erase(packing.end() - 3, packing.end());  // three spheres of layer 8
  const LatticeFit fit = fit_lattice(packing, lattice);
  EXPECT_EQ(fit.vacancies, 0);
  EXPECT_EQ(fit.complete_layers, kLayers - 1);
  EXPECT_EQ(fit.top_layer, kLayers);
  // A partial layer 9 on a complete layer 8: complete, and the top is 9.
  auto grown = hsp_packing(kLayers + 1);
  grown.resize(static_cast<size_t>(hsp_fcc_nodes(kD, kLayers).size()) + 5);
  const LatticeFit grown_fit = fit_lattice(grown, lattice);
  EXPECT_EQ(grown_fit.complete_layers, kLayers);
  EXPECT_EQ(grown_fit.top_layer, kLayers + 1);
  EXPECT_EQ(grown_fit.vacancies, 0);
}

TEST(FitLattice, OnlyCoveredHolesAreVacancies) {
  // Eight complete layers and one sphere X of layer 9. A hole in layer 8 that X does not
  // rest on is open to the sky (a later sphere can still fill it): no vacancy. A hole that X
  // rests on is buried: one vacancy.
  const IdealLattice lattice = hsp_lattice();
  const auto base = hsp_packing(kLayers);
  int x = -1;
  for (size_t j = 0; j < lattice.nodes_m.size() && x < 0; ++j)
    if (lattice.layer[j] == kLayers + 1) x = static_cast<int>(j);
  ASSERT_GE(x, 0);
  int open = -1, buried = -1;
  for (size_t j = 0; j < lattice.nodes_m.size(); ++j) {
    if (lattice.layer[j] != kLayers) continue;
    const bool under_x = std::count(lattice.above[j].begin(), lattice.above[j].end(), x) > 0;
    if (under_x && buried < 0) buried = static_cast<int>(j);
    if (!under_x && open < 0) open = static_cast<int>(j);
  }
  ASSERT_GE(open, 0);
  ASSERT_GE(buried, 0);
  auto without = [&](std::vector<int> holes) {
    std::vector<Vector3d> out;
    for (const Vector3d& p : base) {
      bool keep = true;
      for (int h : holes) keep = keep && (p - lattice.nodes_m[h]).norm() > 1e-9;
      if (keep) out.push_back(p);
    }
    out.push_back(lattice.nodes_m[x]);
    return out;
  };
  const LatticeFit open_fit = fit_lattice(without({open}), lattice);
  EXPECT_EQ(open_fit.vacancies, 0);
  EXPECT_EQ(open_fit.complete_layers, kLayers - 1);
  EXPECT_EQ(open_fit.top_layer, kLayers + 1);
  const LatticeFit buried_fit = fit_lattice(without({open, buried}), lattice);
  EXPECT_EQ(buried_fit.vacant_nodes, std::vector<int>{buried});
}

TEST(FitLattice, GaussianNoiseOfTwoPercentKeepsEveryParticleOnItsNode) {
  // sigma = 0.02 d per axis: 0.15 d is 7.5 sigma, P(r > 7.5 sigma) ~ 1e-11 per particle.
  const IdealLattice lattice = hsp_lattice();
  auto packing = hsp_packing(kLayers);
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.02 * kD);
  for (Vector3d& p : packing) p += Vector3d(noise(rng), noise(rng), noise(rng));
  const LatticeFit fit = fit_lattice(packing, lattice);
  EXPECT_DOUBLE_EQ(fit.fraction_within_0_15d, 1.0);
  // Within 0.05 d = 2.5 sigma in 3D (Maxwell): P = 0.9044; 120 samples, a 5-sigma band.
  EXPECT_NEAR(fit.fraction_within_0_05d, 0.9044, 0.14);
  EXPECT_LT(fit.fraction_within_0_05d, 1.0);
  EXPECT_EQ(fit.vacancies, 0);
  EXPECT_EQ(fit.complete_layers, kLayers);
  for (double r : fit.node_distance_d) EXPECT_LT(r, 0.15);
}

TEST(FitLattice, ParticleDisplacedByHalfADiameterLeavesAVacancy) {
  const IdealLattice lattice = hsp_lattice();
  const auto walls = walls_of(ContainerKind::Tetra1);
  auto packing = hsp_packing(kLayers);
  // An interior sphere of layer 5, lifted by d/2: the nodes of layer 6 are 0.74 d away, so
  // its own node is still the nearest, at 0.5 d, beyond the 0.15 d tolerance.
  size_t moved = packing.size();
  for (size_t i = 0; i < packing.size() && moved == packing.size(); ++i)
    if (std::abs(packing[i].z() - hsp_layer_centre_height_m(kD, 5)) < 1e-9 &&
        min_wall_distance(walls, packing[i]) > kD)
      moved = i;
  ASSERT_LT(moved, packing.size());
  const int node = node_at(lattice, packing[moved]);
  packing[moved].z() += 0.5 * kD;
  const LatticeFit fit = fit_lattice(packing, lattice);
  EXPECT_EQ(fit.nearest_node[moved], node);
  EXPECT_NEAR(fit.node_distance_d[moved], 0.5, 1e-12);
  EXPECT_EQ(fit.vacancies, 1);
  EXPECT_EQ(fit.vacant_nodes, std::vector<int>{node});
  EXPECT_EQ(fit.occupant[size_t(node)], -1);  // the lifted sphere is too far to occupy it
  EXPECT_EQ(fit.complete_layers, 4);
  EXPECT_NEAR(fit.fraction_within_0_15d, (packing.size() - 1.0) / packing.size(), 1e-15);
}

TEST(FitLattice, DoubleOccupancyCountsOnceAndToleranceDecides) {
  const IdealLattice lattice = hsp_lattice();
  const auto walls = walls_of(ContainerKind::Tetra1);
  auto packing = hsp_packing(kLayers);
  // Move an interior sphere of layer 4 onto (0.1 d beside) an occupied node of layer 3.
  size_t from = packing.size(), onto = packing.size();
  for (size_t i = 0; i < packing.size(); ++i) {
    const bool inside = min_wall_distance(walls, packing[i]) > kD;
    if (from == packing.size() && inside && std::abs(packing[i].z() - hsp_layer_centre_height_m(kD, 4)) < 1e-9)
      from = i;
    if (onto == packing.size() && std::abs(packing[i].z() - hsp_layer_centre_height_m(kD, 3)) < 1e-9) onto = i;
  }
  ASSERT_LT(from, packing.size());
  ASSERT_LT(onto, packing.size());
  const int vacated = node_at(lattice, packing[from]);
  packing[from] = packing[onto] + Vector3d(0.1 * kD, 0, 0);
  const LatticeFit fit = fit_lattice(packing, lattice);
  EXPECT_EQ(fit.vacant_nodes, std::vector<int>{vacated});
  EXPECT_EQ(fit.complete_layers, 3);  // layer 3 holds one node twice; it counts as full, not over
  EXPECT_NEAR(fit.node_distance_d[from], 0.1, 1e-12);
  EXPECT_NEAR(fit.fraction_within_0_05d, (packing.size() - 1.0) / packing.size(), 1e-15);
  EXPECT_DOUBLE_EQ(fit.fraction_within_0_15d, 1.0);
  // A tighter tolerance makes the displaced sphere occupy nothing; the count is unchanged.
  const LatticeFit tight = fit_lattice(packing, lattice, 0.05);
  EXPECT_EQ(tight.vacant_nodes, std::vector<int>{vacated});
}

TEST(FitLattice, EmptyInputs) {
  const IdealLattice lattice = hsp_lattice();
  const LatticeFit none = fit_lattice({}, lattice);
  EXPECT_EQ(none.vacancies, 0);
  EXPECT_EQ(none.complete_layers, 0);
  EXPECT_EQ(none.top_layer, 0);
  EXPECT_DOUBLE_EQ(none.defect_percent, 0.0);
  const LatticeFit no_nodes = fit_lattice(hsp_packing(2), IdealLattice{});
  ASSERT_EQ(no_nodes.nearest_node.size(), 4u);
  EXPECT_EQ(no_nodes.nearest_node[0], -1);
  EXPECT_TRUE(std::isinf(no_nodes.node_distance_d[0]));
  EXPECT_EQ(no_nodes.vacancies, 0);
}

// The same removal test on every other lattice: K interior nodes removed, K vacancies.
TEST_P(EachLattice, RemovedInteriorNodesAreExactlyTheVacancies) {
  const IdealLattice lattice = build();
  const auto walls = walls_of(GetParam().kind);
  std::vector<Vector3d> packing = lattice.nodes_m;
  std::vector<int> removed;
  for (size_t i = 0; i < packing.size() && removed.size() < 3; ++i) {
    const Vector3d& p = packing[i];
    if (min_wall_distance(walls, p) < 1.5 * kSize || p.z() > z_max_m_ - 1.5 * kSize) continue;
    bool apart = true;
    for (int r : removed) apart = apart && (packing[r] - p).norm() > 1.5 * kSize;
    if (apart) removed.push_back(static_cast<int>(i));
  }
  ASSERT_EQ(removed.size(), 3u);
  std::vector<Vector3d> damaged;
  for (size_t i = 0; i < packing.size(); ++i)
    if (std::find(removed.begin(), removed.end(), static_cast<int>(i)) == removed.end())
      damaged.push_back(packing[i]);
  const LatticeFit fit = fit_lattice(damaged, lattice);
  EXPECT_EQ(fit.vacant_nodes, removed);  // nodes are in order, and so were the picks
  EXPECT_EQ(fit.complete_layers, lattice.layer[removed.front()] - 1);
  EXPECT_EQ(fit.top_layer, static_cast<int>(lattice.layer_size.size()));
  EXPECT_NEAR(fit.defect_percent, 300.0 / damaged.size(), 1e-12);
}

}  // namespace
}  // namespace packsim
