// PointTree (src/geometry/point_tree.cpp): every query answers exactly what a scan of every
// point answers, on point sets shaped like the hull's inputs.
#include "geometry/point_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace packsim {
namespace {

using Eigen::Vector3d;

// Points on a cylinder's rim, on a sphere and in a box, with copies: the curved sets are the
// ones an axis-aligned box tree served badly.
std::vector<Vector3d> mixed_points(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vector3d> points;
  for (int k = 0; k < 500; ++k) {
    const double a = 2 * 3.14159265358979323846 * k / 500;
    points.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
  for (int i = 0; i < 500; ++i) points.push_back(Vector3d(g(rng), g(rng), g(rng)).normalized() + Vector3d(3, 0, 0));
  for (int i = 0; i < 500; ++i) points.emplace_back(u(rng), u(rng) - 3, u(rng));
  for (int i = 0; i < 50; ++i) points.push_back(points[i * 7]);
  return points;
}

TEST(PointTree, AnswersAsAScanDoes) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g(0.0, 1.0);
  const std::vector<Vector3d> points = mixed_points(rng);
  const PointTree tree(points);
  const int n = static_cast<int>(points.size());
  for (int q = 0; q < 200; ++q) {
    // Planes through a point (as the hull's are), and tolerances from round-off to wide.
    const Vector3d normal = Vector3d(g(rng), g(rng), g(rng)).normalized();
    const double offset = normal.dot(points[q * 5 % n]);
    const double tolerance = std::pow(10.0, -12 + q % 12);
    std::vector<int> near, within;
    bool above = false;
    for (int i = 0; i < n; ++i) {
      const double d = normal.dot(points[i]) - offset;
      if (std::abs(d) <= tolerance) near.push_back(i);
      above |= d > tolerance;
      if ((points[i] - points[q]).norm() <= tolerance) within.push_back(i);
    }
    EXPECT_EQ(tree.near_plane(normal, offset, tolerance), near);
    EXPECT_EQ(tree.any_above(normal, offset, tolerance), above);
    EXPECT_EQ(tree.within(points[q], tolerance), within);
  }
}

TEST(PointTree, SupportingPlaneOfTheRimHasNothingAbove) {
  // The rim's tangent plane at angle 2.5 rad, which the sphere and the box (at x = 3 and
  // y = -3) are well behind: every point is below it, none within 1e-9 (the nearest rim
  // point, at 2.5007 rad, is 2e-7 below).
  std::mt19937_64 rng(4);
  const std::vector<Vector3d> points = mixed_points(rng);
  const PointTree tree(points);
  const Vector3d normal = Vector3d(std::cos(2.5), std::sin(2.5), 0);
  const double offset = 1.0;
  EXPECT_FALSE(tree.any_above(normal, offset, 1e-9));
  EXPECT_TRUE(tree.near_plane(normal, offset, 1e-9).empty());
  EXPECT_TRUE(tree.any_above(-normal, -offset, 1e-9));
}

TEST(PointTree, EmptySetAnswersNothing) {
  const std::vector<Vector3d> none;
  const PointTree tree(none);
  EXPECT_TRUE(tree.near_plane(Vector3d(0, 0, 1), 0.0, 1.0).empty());
  EXPECT_FALSE(tree.any_above(Vector3d(0, 0, 1), 0.0, -1.0));
  EXPECT_TRUE(tree.within(Vector3d::Zero(), 1.0).empty());
}

}  // namespace
}  // namespace packsim
