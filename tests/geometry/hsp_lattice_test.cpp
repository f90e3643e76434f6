// The ideal FCC packing in the HSP (paper Appendix 3, Eqs. 1-3), checked against the
// container walls and against a brute-force enumeration of the same FCC lattice.
#include "geometry/hsp_lattice.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "geometry/container.h"
#include "geometry/table1.h"

namespace packsim {
namespace {

using Eigen::Vector3d;

const double kS2 = std::sqrt(2.0), kS3 = std::sqrt(3.0);

Container hsp_for(double d, int layers) {
  // Edge long enough that the top layer sits below the rim: rim a/sqrt 2 > Hc(layers) + d.
  const double a = kS2 * (hsp_layer_centre_height_m(d, layers) + 2 * d);
  const Tetrahedron t = table1_tetrahedron(1, a);
  return Container::convex("tetra1", {t.M, t.A, t.B, t.C});
}

class HspLattice : public ::testing::TestWithParam<double> {};

TEST_P(HspLattice, LayerCountsFollowEquations1And2) {
  const double d = GetParam();
  for (int n = 1; n <= 30; ++n) {
    const auto nodes = hsp_fcc_nodes(d, n);
    ASSERT_EQ(nodes.size(), static_cast<size_t>(n * (n + 1) * (n + 2) / 6));  // Eq. 2
    std::map<int, int> per_layer;
    for (const LatticeNode& node : nodes) ++per_layer[node.layer];
    for (int i = 1; i <= n; ++i) EXPECT_EQ(per_layer[i], i * (i + 1) / 2);  // Eq. 1
  }
  EXPECT_TRUE(hsp_fcc_nodes(d, 0).empty());
}

TEST_P(HspLattice, LayerHeightsFollowEquation3) {
  const double d = GetParam();
  EXPECT_DOUBLE_EQ(hsp_layer_centre_height_m(d, 1), (1 + kS3) / 2 * d);
  for (int n = 1; n <= 30; ++n)
    EXPECT_NEAR(hsp_layer_centre_height_m(d, n + 1) - hsp_layer_centre_height_m(d, n), d / kS2,
                1e-14 * d);
  for (const LatticeNode& node : hsp_fcc_nodes(d, 30))
    EXPECT_NEAR(node.position_m.z(), hsp_layer_centre_height_m(d, node.layer), 1e-14 * d);
}

TEST_P(HspLattice, FirstNodeTouchesAllThreeWallsAndNoneIsCloser) {
  const double d = GetParam();
  const int layers = 30;
  const Container c = hsp_for(d, layers);
  const auto nodes = hsp_fcc_nodes(d, layers);
  // 1e-12 d: round-off of coordinates up to ~30 d.
  for (const Plane& w : c.wall_planes())
    EXPECT_NEAR(w.distance_m(nodes[0].position_m), d / 2, 1e-12 * d);
  for (const LatticeNode& node : nodes) {
    EXPECT_GE(c.wall_distance_m(node.position_m), d / 2 - 1e-12 * d);
    EXPECT_LT(node.position_m.z(), c.rim_height_m());
  }
}

TEST_P(HspLattice, NearestNeighbourDistanceIsTheDiameter) {
  const double d = GetParam();
  const auto nodes = hsp_fcc_nodes(d, 30);
  // Brute force over 4960 nodes; every node above the first has a contact at exactly d.
  double min_all = INFINITY;
  for (size_t i = 0; i < nodes.size(); ++i) {
    double nearest = INFINITY;
    for (size_t j = 0; j < nodes.size(); ++j)
      if (i != j) nearest = std::min(nearest, (nodes[i].position_m - nodes[j].position_m).norm());
    EXPECT_NEAR(nearest, d, 1e-12 * d) << "node " << i;
    min_all = std::min(min_all, nearest);
  }
  EXPECT_NEAR(min_all, d, 1e-12 * d);
}

TEST_P(HspLattice, NodesAreExactlyTheLatticeSitesThatFit) {
  // Enumerate the FCC lattice through the first node (square layers of side d along x, y,
  // spacing d/sqrt 2, each layer shifted (d/2, d/2)) over a box around the container; the
  // sites at >= d/2 from every wall and not above the top layer are exactly the nodes.
  const double d = GetParam();
  const int layers = 30;
  const Container c = hsp_for(d, layers);
  const auto nodes = hsp_fcc_nodes(d, layers);
  const Vector3d origin = nodes.front().position_m;
  auto key = [&](const Vector3d& p) {
    const Vector3d q = (p - origin) / (d / 2);
    return std::make_tuple(std::lround(q.x()), std::lround(q.y()),
                           std::lround((p.z() - origin.z()) / (d / kS2)));
  };
  std::map<std::tuple<long, long, long>, int> expected;
  for (const LatticeNode& n : nodes) ++expected[key(n.position_m)];
  ASSERT_EQ(expected.size(), nodes.size());  // no two nodes on one site

  const double z_top = hsp_layer_centre_height_m(d, layers);
  const int span = 2 * layers + 4;
  std::map<std::tuple<long, long, long>, int> found;
  for (int l = -4; l <= layers + 2; ++l) {
    const double shift = (l % 2 == 0) ? 0.0 : d / 2;
    for (int i = -span; i <= span; ++i) {
      for (int j = -span; j <= span; ++j) {
        const Vector3d p = origin + Vector3d(i * d + shift, j * d + shift, l * d / kS2);
        if (p.z() > z_top + 1e-9 * d) continue;
        if (!c.contains(p, d / 2 - 1e-9 * d)) continue;  // touching sites count as inside
        ++found[key(p)];
      }
    }
  }
  EXPECT_EQ(found, expected);
}

INSTANTIATE_TEST_SUITE_P(Diameters, HspLattice, ::testing::Values(0.005, 1.0));

TEST(HspLatticeNodes, PackingFractionApproachesEquation4) {
  // rho_ideal(n) = N(n) V_p / V(H(n)) with H(n) = Hc(n) + d/2 and V(h) = h^3/3 (Eq. 4),
  // recomputed from the nodes; it tends to pi/(3 sqrt 2) = 0.7405 (FCC) as n grows.
  const double d = 1.0, pi = 3.14159265358979323846;
  double previous = 0;
  for (int n : {1, 5, 30}) {
    const auto nodes = hsp_fcc_nodes(d, n);
    const double h = hsp_layer_centre_height_m(d, n) + d / 2;
    const double rho = nodes.size() * (pi / 6) / (h * h * h / 3);
    const double eq4 =
        pi * n * (n + 1) * (n + 2) / (12 * std::pow((2 + kS3) / 2 + (n - 1) * kS2 / 2, 3));
    EXPECT_NEAR(rho, eq4, 1e-12);
    EXPECT_GT(rho, previous);
    EXPECT_LT(rho, pi / (3 * kS2));  // FCC bulk value, the limit of Eq. 4
    previous = rho;
  }
}

}  // namespace
}  // namespace packsim
