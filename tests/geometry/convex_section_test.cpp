// convex_section() and polygon_area() (src/geometry/convex_section.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/container.h"
#include "geometry/table1.h"

namespace packsim {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

double signed_area(const std::vector<Vector2d>& poly) {
  double twice = 0;
  for (size_t k = 0; k < poly.size(); ++k) {
    const Vector2d& p = poly[k];
    const Vector2d& q = poly[(k + 1) % poly.size()];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return twice / 2;
}

// Walls of an axis-aligned box [-hx, hx] x [-hy, hy] x [0, ...) as inward planes.
std::vector<Plane> box_walls(double hx, double hy) {
  return {Plane{{1, 0, 0}, -hx}, Plane{{-1, 0, 0}, -hx}, Plane{{0, 1, 0}, -hy},
          Plane{{0, -1, 0}, -hy}, Plane{{0, 0, 1}, 0.0}};
}

TEST(PolygonArea, ShoelaceOnKnownShapes) {
  EXPECT_DOUBLE_EQ(polygon_area({{0, 0}, {2, 0}, {2, 3}, {0, 3}}), 6.0);
  EXPECT_DOUBLE_EQ(polygon_area({{0, 3}, {2, 3}, {2, 0}, {0, 0}}), 6.0);  // clockwise
  EXPECT_DOUBLE_EQ(polygon_area({{0, 0}, {1, 0}, {0, 1}}), 0.5);
  EXPECT_EQ(polygon_area({}), 0.0);
  EXPECT_EQ(polygon_area({{1, 1}, {2, 2}}), 0.0);
}

TEST(ConvexSection, BoxSectionIsTheShrunkRectangleCounterClockwise) {
  const auto walls = box_walls(0.05, 0.03);
  for (double c : {0.0, 0.001, 0.01}) {
    const auto poly = convex_section(walls, 0.02, c);
    ASSERT_EQ(poly.size(), 4u);
    EXPECT_GT(signed_area(poly), 0.0);
    // Exact up to round-off of 0.1 m values (1e-17 m^2).
    EXPECT_NEAR(polygon_area(poly), (0.1 - 2 * c) * (0.06 - 2 * c), 1e-17);
    for (const Vector2d& p : poly) {
      EXPECT_NEAR(std::abs(p.x()), 0.05 - c, 1e-16);
      EXPECT_NEAR(std::abs(p.y()), 0.03 - c, 1e-16);
    }
  }
}

TEST(ConvexSection, EmptyWhenNothingFits) {
  const auto walls = box_walls(0.05, 0.03);
  EXPECT_TRUE(convex_section(walls, 0.02, 0.031).empty());   // wider than the box
  EXPECT_TRUE(convex_section(walls, 0.002, 0.005).empty());  // below the floor clearance
  EXPECT_TRUE(convex_section(walls, -0.01, 0.0).empty());    // under the floor
}

TEST(ConvexSection, HspSectionIsTheRightIsoscelesTriangle) {
  // Section at z: corners (-s,-s), (s,-s), (s,s), s = z/sqrt 2 (table1.cpp, No. 1); the
  // clearance c shrinks the legs to L = z sqrt 2 - c (sqrt 6 + sqrt 2), area L^2/2.
  const Tetrahedron t = table1_tetrahedron(1, 0.15);
  const Container hsp = Container::convex("tetra1", {t.M, t.A, t.B, t.C});
  for (double z : {1e-4, 0.01, 0.1}) {
    for (double c : {0.0, 0.001}) {
      const double leg = z * std::sqrt(2.0) - c * (std::sqrt(6.0) + std::sqrt(2.0));
      const auto poly = convex_section(hsp.wall_planes(), z, c);
      if (leg <= 0) {
        EXPECT_TRUE(poly.empty());
        continue;
      }
      ASSERT_EQ(poly.size(), 3u);
      EXPECT_GT(signed_area(poly), 0.0);
      // Relative 1e-12: the two-pass clip leaves round-off of the section's own size.
      EXPECT_NEAR(polygon_area(poly), leg * leg / 2, 1e-12 * leg * leg / 2) << z << " " << c;
    }
  }
}

TEST(ConvexSection, ManySidedPrismInAnyWallOrderIsItsPolygon) {
  // 5 000 walls tangent to the circle of radius r, shuffled so that each cuts the section in
  // a different place: n r^2 tan(pi/n), 1e-14 relative (the shoelace sum's round-off over
  // n vertices of size 0.05 m), n corners, counter-clockwise and convex.
  const double kPi = 3.14159265358979323846, r = 0.05;
  const int n = 5000;
  std::vector<Plane> walls{Plane{{0, 0, 1}, 0.0}};
  for (int k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / n;
    walls.push_back(Plane{{-std::cos(a), -std::sin(a), 0}, -r});
  }
  std::mt19937_64 rng(9);
  std::shuffle(walls.begin(), walls.end(), rng);
  for (double c : {0.0, 0.004}) {
    const auto poly = convex_section(walls, 0.03, c);
    ASSERT_EQ(poly.size(), static_cast<size_t>(n));
    const double rc = r - c, area = n * rc * rc * std::tan(kPi / n);
    EXPECT_NEAR(polygon_area(poly), area, 1e-14 * area);
    EXPECT_GT(signed_area(poly), 0.0);
    for (size_t k = 0; k < poly.size(); ++k) {
      const Vector2d& a = poly[k];
      const Vector2d& b = poly[(k + 1) % poly.size()];
      const Vector2d& d = poly[(k + 2) % poly.size()];
      EXPECT_GT((b - a).x() * (d - b).y() - (b - a).y() * (d - b).x(), 0.0) << k;  // a left turn
    }
  }
}

TEST(ConvexSection, OpenWallSetIsCutAtTheLargeSquare) {
  // A single wall y >= 0: a half-plane, returned cut to the 2e6 m square.
  const auto poly = convex_section({Plane{{0, 1, 0}, 0.0}}, 0.0, 0.0);
  ASSERT_EQ(poly.size(), 4u);
  EXPECT_NEAR(polygon_area(poly), 2e6 * 1e6, 1.0);
}

}  // namespace
}  // namespace packsim
