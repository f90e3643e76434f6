// A die's rounding is geometry the contacts see: a cube of edge e with edges and corners
// rounded by r, stood on an edge (turned 45 deg about x), reaches down (e/2 - r) sqrt 2 + r
// from its centre, not the sharp cube's e / sqrt 2. Placed between the two heights, without
// gravity and at rest, a rounded die is clear of what is under it and stays put, while a
// sharp one overlaps it and is pushed away.
#include "sim/world.h"

#include <cmath>

#include <gtest/gtest.h>

namespace packsim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEdge = 0.016, kRounding = 0.0016;  // the dice of scenarios/corner-dice.toml

WorldSettings weightless() {
  WorldSettings s;
  s.length_unit_m = kEdge;
  s.mass_unit_kg = 1200 * std::pow(kEdge, 3);
  s.gravity_m_per_s2 = 0;
  s.timestep_s = 5e-4;
  s.iterations = 20;
  s.sleeping = false;
  return s;
}

BodySpec die(const Eigen::Vector3d& centre_m, double rounding_m, double turn_about_x_rad) {
  BodySpec b;
  b.shape = BodyShape::Box;
  b.half_extents_m = Eigen::Vector3d::Constant(kEdge / 2);
  b.rounding_m = rounding_m;
  b.mass_kg = 1200 * std::pow(kEdge, 3);
  b.position_m = centre_m;
  b.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(turn_about_x_rad, Eigen::Vector3d::UnitX()));
  b.material.rolling_friction = 0.0;
  return b;
}

// Edge-down reach below the centre.
double edge_reach_m(double rounding_m) { return (kEdge / 2 - rounding_m) * std::sqrt(2.0) + rounding_m; }

// How far a die placed edge-down with its centre at `height_m` above the floor moves in 0.05 s.
double moved_on_floor_m(double rounding_m, double height_m) {
  World w(weightless());
  w.add_wall_planes({Plane{{0, 0, 1}, 0.0}}, ContactMaterial{});
  const BodyId b = w.add_body(die({0, 0, height_m}, rounding_m, kPi / 4));
  for (int i = 0; i < 100; ++i) w.step();
  return (w.state(b).position_m - Eigen::Vector3d(0, 0, height_m)).norm();
}

// The same, standing edge-down on the top face of a frozen die (a box-box contact).
double moved_on_die_m(double rounding_m, double height_above_face_m) {
  World w(weightless());
  const BodyId base = w.add_body(die({0, 0, 0}, rounding_m, 0));
  w.freeze(base);
  const Eigen::Vector3d start(0, 0, kEdge / 2 + height_above_face_m);
  const BodyId b = w.add_body(die(start, rounding_m, kPi / 4));
  for (int i = 0; i < 100; ++i) w.step();
  return (w.state(b).position_m - start).norm();
}

TEST(RoundedCube, AnEdgeReachesOnlyToItsRoundingOnAFloor) {
  // Rounded reach 0.6657 e, sharp 0.7071 e: 0.69 e is between them.
  const double between = 0.69 * kEdge;
  ASSERT_LT(edge_reach_m(kRounding), between);
  ASSERT_GT(edge_reach_m(0), between);
  EXPECT_LT(moved_on_floor_m(kRounding, between), 1e-4 * kEdge) << "a rounded die clear of the floor moved";
  EXPECT_GT(moved_on_floor_m(0, between), 0.005 * kEdge) << "a sharp die overlapping the floor was not pushed";
  // Just below its own reach, the rounded die is pushed too.
  EXPECT_GT(moved_on_floor_m(kRounding, edge_reach_m(kRounding) - 0.02 * kEdge), 0.005 * kEdge);
}

TEST(RoundedCube, AnEdgeReachesOnlyToItsRoundingOnAnotherDie) {
  const double between = 0.69 * kEdge;
  EXPECT_LT(moved_on_die_m(kRounding, between), 1e-4 * kEdge) << "a rounded die clear of the die below moved";
  EXPECT_GT(moved_on_die_m(0, between), 0.005 * kEdge) << "a sharp die overlapping the die below was not pushed";
  EXPECT_GT(moved_on_die_m(kRounding, edge_reach_m(kRounding) - 0.02 * kEdge), 0.005 * kEdge);
}

}  // namespace
}  // namespace packsim
