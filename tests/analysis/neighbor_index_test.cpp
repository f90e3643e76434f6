// The k-d tree wrapper against brute force: k nearest of a point and of an arbitrary query
// (ties by index), radius searches with the boundary included, and the leaf order.
#include "analysis/neighbor_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "analysis/sphere_lattices.h"

namespace packsim {
namespace {

using Eigen::Vector3d;

std::vector<std::pair<double, int>> brute_sorted(const std::vector<Vector3d>& points,
                                                 const Vector3d& q, int skip) {
  std::vector<std::pair<double, int>> all;
  for (int j = 0; j < static_cast<int>(points.size()); ++j)
    if (j != skip) all.emplace_back((points[j] - q).squaredNorm(), j);
  std::sort(all.begin(), all.end());
  return all;
}

std::vector<Vector3d> mixed_points() {
  // A perfect lattice (exact ties) plus random points around it.
  auto points = test::fcc_block(0.005, 4);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.01, 0.04);
  for (int i = 0; i < 300; ++i) points.emplace_back(u(rng), u(rng), u(rng));
  return points;
}

TEST(NeighborIndex, NearestOfMatchesBruteForceWithTiesByIndex) {
  const auto points = mixed_points();
  const NeighborIndex index(points);
  ASSERT_EQ(index.size(), static_cast<int>(points.size()));
  for (int k : {1, 14, 30}) {
    std::vector<int> idx(k);
    std::vector<double> d2(k);
    for (int i = 0; i < index.size(); ++i) {
      const auto all = brute_sorted(points, points[i], i);
      ASSERT_EQ(index.nearest_of(i, k, idx.data(), d2.data()), k);
      for (int j = 0; j < k; ++j) {
        ASSERT_EQ(idx[j], all[j].second) << "point " << i << " rank " << j;
        ASSERT_EQ(d2[j], all[j].first);
      }
    }
  }
}

TEST(NeighborIndex, NearestOfAQueryPointIncludesEveryPoint) {
  const auto points = mixed_points();
  const NeighborIndex index(points);
  const Vector3d q = points[17];  // on a point: that point comes first, at distance 0
  int idx[5];
  double d2[5];
  ASSERT_EQ(index.nearest(q, 5, idx, d2), 5);
  const auto all = brute_sorted(points, q, -1);
  EXPECT_EQ(idx[0], 17);
  for (int j = 0; j < 5; ++j) EXPECT_EQ(idx[j], all[j].second);
}

TEST(NeighborIndex, WithinIncludesTheBoundaryAndIsSorted) {
  const auto points = mixed_points();
  const NeighborIndex index(points);
  std::vector<int> got;
  for (int i : {0, 40, 200, static_cast<int>(points.size()) - 1}) {
    // 0.005 is exactly the lattice spacing: lattice neighbours sit on the boundary.
    for (double r : {0.0, 0.005, 0.0123}) {
      index.within(points[i], r, got);
      std::vector<int> expected;
      for (int j = 0; j < static_cast<int>(points.size()); ++j)
        if ((points[j] - points[i]).squaredNorm() <= r * r) expected.push_back(j);
      EXPECT_EQ(got, expected) << "point " << i << " radius " << r;
    }
  }
  index.within(points[0], -1.0, got);
  EXPECT_TRUE(got.empty());
}

TEST(NeighborIndex, SmallEmptyAndMovedIndexes) {
  const NeighborIndex empty({});
  int idx[3];
  double d2[3];
  EXPECT_EQ(empty.nearest(Vector3d::Zero(), 3, idx, d2), 0);
  std::vector<int> got;
  empty.within(Vector3d::Zero(), 1.0, got);
  EXPECT_TRUE(got.empty());

  NeighborIndex two({Vector3d(0, 0, 0), Vector3d(2, 0, 0)});
  EXPECT_EQ(two.nearest_of(0, 3, idx, d2), 1);
  EXPECT_EQ(idx[0], 1);
  EXPECT_EQ(d2[0], 4.0);
  // The tree keeps its points across a move.
  NeighborIndex moved = std::move(two);
  EXPECT_EQ(moved.nearest_of(1, 1, idx, d2), 1);
  EXPECT_EQ(idx[0], 0);
}

TEST(NeighborIndex, SpatialOrderIsAPermutation) {
  const auto points = mixed_points();
  const NeighborIndex index(points);
  std::vector<int> order = index.spatial_order();
  std::sort(order.begin(), order.end());
  std::vector<int> expected(points.size());
  std::iota(expected.begin(), expected.end(), 0);
  EXPECT_EQ(order, expected);
}

}  // namespace
}  // namespace packsim
