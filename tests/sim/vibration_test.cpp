// A vibrating floor z_f = A sin(w t) against the closed form: a sphere resting on it rides
// along while the floor's downward acceleration A w^2 sin(w t) stays below g (Gamma =
// A w^2 / g < 1), and leaves it at the phase sin(phi0) = 1 / Gamma when Gamma > 1, with the
// floor's velocity A w cos(phi0), so its bottom then rises to A sin(phi0) + (A w cos phi0)^2 / 2g.
// A wall teleported without velocity would not launch it at all.
#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

namespace packsim {
namespace {

constexpr double kG = 9.81, kPi = 3.14159265358979323846;
constexpr double kD = 0.005, kA = 0.2 * kD;  // the paper's amplitude, 0.2 d

struct Flight {
  double max_gap_m = 0;     // largest distance between the sphere's bottom and the floor
  double max_bottom_m = 0;  // highest bottom above the floor's mean position, first period
};

// The sphere starts resting on the floor at its mean position; restitution 0, so the floor's
// first upward stroke carries it instead of bouncing it.
Flight shake(double gamma, double periods) {
  const double w = std::sqrt(gamma * kG / kA);  // A w^2 = Gamma g
  const double period = 2 * kPi / w;
  WorldSettings s;
  s.length_unit_m = kD;
  s.mass_unit_kg = 2500 * kPi * std::pow(kD, 3) / 6;
  s.gravity_m_per_s2 = kG;
  s.timestep_s = period / 400;
  s.sleeping = false;
  s.moving_walls = true;
  World world(s);
  ContactMaterial m;
  m.restitution = 0;
  m.rolling_friction = 0;
  world.add_wall_planes({Plane{{0, 0, 1}, 0.0}}, m);
  BodySpec b;
  b.radius_m = kD / 2;
  b.mass_kg = s.mass_unit_kg;
  b.position_m = {0, 0, kD / 2};
  b.material = m;
  const BodyId id = world.add_body(b);
  Flight f;
  const int steps = int(std::lround(periods * 400));
  for (int i = 1; i <= steps; ++i) {
    const double t = i * s.timestep_s;
    world.move_walls_to({0, 0, kA * std::sin(w * t)});
    world.step();
    const double bottom = world.state(id).position_m.z() - kD / 2;
    f.max_gap_m = std::max(f.max_gap_m, bottom - world.wall_offset_m().z());
    if (i <= 400) f.max_bottom_m = std::max(f.max_bottom_m, bottom);
  }
  return f;
}

TEST(Vibration, BelowOneGTheSphereRidesTheFloor) {
  const Flight f = shake(0.5, 10);
  EXPECT_LT(f.max_gap_m, 0.01 * kD) << "left a floor whose acceleration never exceeds g";
  EXPECT_NEAR(f.max_bottom_m, kA, 0.01 * kD) << "rides the floor to its crest";
}

TEST(Vibration, AboveOneGItTakesOffAtTheClosedFormPhaseAndHeight) {
  for (double gamma : {2.0, 3.6}) {  // 3.6: the paper's A = 0.2 d at 30 Hz
    const double phi0 = std::asin(1 / gamma);
    const double w = std::sqrt(gamma * kG / kA);
    const double v0 = kA * w * std::cos(phi0);
    const double expected = kA * std::sin(phi0) + v0 * v0 / (2 * kG);
    const Flight f = shake(gamma, 1);
    std::printf("Gamma %.1f: bottom rises to %.4f mm, closed form %.4f mm\n", gamma, 1e3 * f.max_bottom_m, 1e3 * expected);
    EXPECT_NEAR(f.max_bottom_m, expected, 0.005 * expected) << "Gamma " << gamma;  // measured: 0.01 %
    EXPECT_GT(f.max_gap_m, 0.1 * kD) << "Gamma " << gamma;
  }
}

TEST(Vibration, StaticWallsCannotBeMoved) {
  World world{WorldSettings{}};
  EXPECT_THROW(world.move_walls_to({0, 0, 1e-3}), std::logic_error);
}

}  // namespace
}  // namespace packsim
