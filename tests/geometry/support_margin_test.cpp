#include "geometry/support_margin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace packsim {
namespace {

using Eigen::Vector3d;

// A sphere of diameter 1 in a {100} pocket: four spheres at the corners of a unit square,
// 1/sqrt(2) below. Each touch point is halfway between the centres.
std::vector<Vector3d> pocket_touches(const Vector3d& centre, bool drop_last) {
  const double h = std::sqrt(0.5);
  std::vector<Vector3d> touches;
  for (const auto& [x, y] : {std::pair{0.5, 0.5}, {-0.5, 0.5}, {-0.5, -0.5}, {0.5, -0.5}}) {
    touches.push_back(centre + 0.5 * Vector3d(x, y, -h));
  }
  if (drop_last) touches.pop_back();  // the support at (+, -)
  return touches;
}

TEST(SupportMargin, FullPocketHoldsTheCentreAQuarterDiameterInside) {
  const Vector3d c(0, 0, 0);
  // The touch points form a square of half-width 1/4 around the centre's projection.
  EXPECT_NEAR(horizontal_support(c, pocket_touches(c, false), 1e-9).margin_m, 0.25, 1e-12);
}

TEST(SupportMargin, PocketWithAMissingSupportBalancesOnItsDiagonal) {
  const Vector3d c(0, 0, 0);
  // Three supports: the centre lies on the hypotenuse of their triangle (a saddle).
  EXPECT_NEAR(horizontal_support(c, pocket_touches(c, true), 1e-9).margin_m, 0.0, 1e-12);
  // Moved by (0.01, -0.01) towards the missing support, it is outside by its distance to the
  // hypotenuse x = y: 0.02 / sqrt(2).
  const Vector3d off(0.01, -0.01, 0);
  std::vector<Vector3d> touches = pocket_touches(c, true);
  EXPECT_NEAR(horizontal_support(off, touches, 1e-9).margin_m, -0.01 * std::sqrt(2.0), 1e-12);
}

TEST(SupportMargin, TwoSupportsAreASaddleAndOneIsOutside) {
  const Vector3d c(0, 0, 0);
  const std::vector<Vector3d> two = {{0.3, 0, -0.3}, {-0.3, 0, -0.3}};
  EXPECT_NEAR(horizontal_support(c, two, 1e-9).margin_m, 0.0, 1e-12);
  EXPECT_NEAR(horizontal_support(Vector3d(0, 0.1, 0), two, 1e-9).margin_m, -0.1, 1e-12);
  EXPECT_NEAR(horizontal_support(c, {{0.2, 0, -0.4}}, 1e-9).margin_m, -0.2, 1e-12);
}

TEST(SupportMargin, TouchesAboveTheCentreDoNotSupport) {
  const Vector3d c(0, 0, 0);
  std::vector<Vector3d> touches = pocket_touches(c, true);
  // A neighbour pressing from above, on the missing side, does not close the hull...
  touches.push_back({0.25, -0.25, 0.3});
  EXPECT_NEAR(horizontal_support(c, touches, 1e-3).margin_m, 0.0, 1e-12);
  // ... but a side touch at the centre's height (a vertical wall) does.
  touches.push_back({0.5, -0.5, 0.0});
  EXPECT_GT(horizontal_support(c, touches, 1e-3).margin_m, 0.1);
  EXPECT_EQ(horizontal_support(c, {{0, 0, 1}}, 1e-3).margin_m, -std::numeric_limits<double>::infinity());
}

TEST(SupportMargin, TipsOverThePocketsMissingSupport) {
  // On the hypotenuse of the three supports left, the sphere tips towards the missing one at
  // (+, -): the hypotenuse's outward normal (1, -1) / sqrt(2).
  const SupportMargin on = horizontal_support(Vector3d::Zero(), pocket_touches(Vector3d::Zero(), true), 1e-9);
  EXPECT_NEAR(on.tip_direction.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(on.tip_direction.y(), -std::sqrt(0.5), 1e-12);
  // Moved inside, towards (-, +), it still tips that way, across the nearest edge.
  const Vector3d in(-0.01, 0.01, 0);
  const SupportMargin inside = horizontal_support(in, pocket_touches(Vector3d::Zero(), true), 1e-9);
  EXPECT_NEAR(inside.margin_m, 0.01 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(inside.tip_direction.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(inside.tip_direction.y(), -std::sqrt(0.5), 1e-12);
  // In the full pocket the nearest edge is one of the square's sides: a unit axis.
  const SupportMargin full = horizontal_support(Vector3d(0.05, 0, 0), pocket_touches(Vector3d(0.05, 0, 0), false), 1e-9);
  EXPECT_NEAR(full.tip_direction.norm(), 1.0, 1e-12);
}

TEST(SupportMargin, TipsAwayFromAHullItHangsOutside) {
  // Outside a triangle near its corner (1, 0): away from that corner.
  const std::vector<Vector3d> triangle = {{1, 0, -1}, {-1, 1, -1}, {-1, -1, -1}};
  const SupportMargin out = horizontal_support(Vector3d(2, 0, 0), triangle, 1e-9);
  EXPECT_NEAR(out.margin_m, -1.0, 1e-12);
  EXPECT_NEAR(out.tip_direction.x(), 1.0, 1e-12);
  EXPECT_NEAR(out.tip_direction.y(), 0.0, 1e-12);
}

TEST(SupportMargin, TipsOffATwoSupportSaddleSideways) {
  // Right over the segment between its supports: perpendicular to it (the segment's left
  // normal, from its lower-x end); beside it: away from it.
  const std::vector<Vector3d> two = {{0.3, 0, -0.3}, {-0.3, 0, -0.3}};
  const SupportMargin over = horizontal_support(Vector3d::Zero(), two, 1e-9);
  EXPECT_NEAR(over.tip_direction.x(), 0.0, 1e-12);
  EXPECT_NEAR(over.tip_direction.y(), 1.0, 1e-12);
  const SupportMargin beside = horizontal_support(Vector3d(0, -0.1, 0), two, 1e-9);
  EXPECT_NEAR(beside.tip_direction.y(), -1.0, 1e-12);
  // Over one support: away from it, or +x right on top of it.
  EXPECT_NEAR(horizontal_support(Vector3d::Zero(), {{0.2, 0, -0.4}}, 1e-9).tip_direction.x(), -1.0, 1e-12);
  EXPECT_NEAR(horizontal_support(Vector3d::Zero(), {{0, 0, -0.5}}, 1e-9).tip_direction.x(), 1.0, 1e-12);
  EXPECT_EQ(horizontal_support(Vector3d::Zero(), {}, 1e-9).tip_direction, Eigen::Vector2d::Zero());
}

}  // namespace
}  // namespace packsim
