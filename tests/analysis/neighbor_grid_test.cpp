// The cell-grid k-nearest search must give exactly the brute-force answer (the k smallest
// (squared distance, index) pairs) on every kind of set: uniform, clumped with far outliers,
// flat, with coincident points, and smaller than k.
#include "analysis/neighbor_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "analysis/sphere_lattices.h"

namespace packsim {
namespace {

using Eigen::Vector3d;

// Brute force: all others sorted by (squared distance, index), first k.
std::vector<std::pair<double, int>> brute_nearest(const std::vector<Vector3d>& points, int i,
                                                  int k) {
  std::vector<std::pair<double, int>> all;
  for (int j = 0; j < static_cast<int>(points.size()); ++j)
    if (j != i) all.emplace_back((points[j] - points[i]).squaredNorm(), j);
  std::sort(all.begin(), all.end());
  all.resize(std::min<size_t>(all.size(), k));
  return all;
}

// Every point's k nearest, indices, distances and deltas, against brute force.
void expect_exact(const std::vector<Vector3d>& points, int k, const char* what) {
  const NeighborGrid grid(points, 14);
  std::vector<int> idx(k);
  std::vector<double> d2(k);
  std::vector<Vector3d> deltas(k);
  int mismatches = 0;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const auto expected = brute_nearest(points, i, k);
    const int found = grid.nearest_of(i, k, idx.data(), d2.data(), deltas.data());
    ASSERT_EQ(found, static_cast<int>(expected.size())) << what << " point " << i;
    for (int j = 0; j < found; ++j) {
      mismatches += idx[j] != expected[j].second || d2[j] != expected[j].first;
      // The delta is the stored coordinate difference: exact.
      EXPECT_EQ(deltas[j], points[idx[j]] - points[i]) << what;
    }
  }
  EXPECT_EQ(mismatches, 0) << what << ", k = " << k;
}

TEST(NeighborGrid, UniformRandomPointsMatchBruteForce) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.02, 0.03);
  std::vector<Vector3d> points(1500);
  for (Vector3d& p : points) p = Vector3d(u(rng), u(rng), u(rng));
  for (int k : {1, 14, 40}) expect_exact(points, k, "uniform");
}

TEST(NeighborGrid, ClumpsAndFarOutliersMatchBruteForce) {
  // Two dense clumps, a sparse haze and outliers 1000 clump sizes away: the grid is sized
  // by the clumps, the outliers must still find their neighbours across empty cells.
  std::mt19937 rng(2);
  std::normal_distribution<double> n(0.0, 1e-3);
  std::vector<Vector3d> points;
  for (int i = 0; i < 600; ++i) points.emplace_back(n(rng), n(rng), n(rng));
  for (int i = 0; i < 600; ++i) points.emplace_back(0.01 + n(rng), n(rng), n(rng));
  std::uniform_real_distribution<double> haze(-0.05, 0.05);
  for (int i = 0; i < 100; ++i) points.emplace_back(haze(rng), haze(rng), haze(rng));
  points.emplace_back(1.0, -2.0, 3.0);
  points.emplace_back(1.0, -2.0, 3.001);
  points.emplace_back(-4.0, 0.0, 0.0);
  for (int k : {14, 70}) expect_exact(points, k, "clumps");
}

TEST(NeighborGrid, FlatSetsAndCoincidentPointsMatchBruteForce) {
  // A single FCC {100} layer (all z equal), then the same set twice over (every point has
  // a twin at distance 0: its twin is its nearest, ties broken by index).
  std::vector<Vector3d> layer;
  for (const Vector3d& p : test::fcc_block(0.005, 6))
    if (p.z() == 0) layer.push_back(p);
  expect_exact(layer, 14, "flat");
  std::vector<Vector3d> twice = layer;
  twice.insert(twice.end(), layer.begin(), layer.end());
  expect_exact(twice, 14, "coincident");
  expect_exact(std::vector<Vector3d>(30, Vector3d(1, 2, 3)), 14, "all at one point");
}

// Found by fuzz_dump: points within 1e-300 m (or 1e-160 m) of each other made a cell edge or the
// first radius underflow to 0, and the search never ended. Their squared distances underflow to
// 0 as well, so ties by index decide, as in brute force.
TEST(NeighborGrid, SetsOfAlmostNoExtentMatchBruteForce) {
  for (double spacing_m : {1e-300, 1e-160, 1e-100}) {
    std::vector<Vector3d> points;
    for (int i = 1; i < 50; ++i) points.emplace_back(i * spacing_m, (i % 3) * spacing_m, 0.01);
    expect_exact(points, 14, "almost no extent");
  }
}

TEST(NeighborGrid, PerfectLatticeTiesAreBrokenByIndex) {
  // FCC: shells of 12, 6, 24 equal distances, so k = 14 cuts through a tie every time.
  expect_exact(test::fcc_block(0.005, 5), 14, "fcc");
  expect_exact(test::bcc_block(0.005, 6), 14, "bcc");
}

TEST(NeighborGrid, SetsSmallerThanKReturnWhatThereIs) {
  expect_exact({Vector3d(0, 0, 0)}, 14, "one point");
  expect_exact({Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 3, 0)}, 14, "three points");
  const NeighborGrid empty({});
  EXPECT_EQ(empty.size(), 0);
}

TEST(NeighborGrid, SpatialOrderIsAPermutation) {
  const auto points = test::with_noise(test::fcc_block(0.005, 5), 0.001, 4);
  const NeighborGrid grid(points);
  std::vector<int> order = grid.spatial_order();
  std::sort(order.begin(), order.end());
  std::vector<int> expected(points.size());
  std::iota(expected.begin(), expected.end(), 0);
  EXPECT_EQ(order, expected);
}

}  // namespace
}  // namespace packsim
