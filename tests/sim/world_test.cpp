// World against closed-form motion. Lengths in SI; the World's internal unit is the
// particle size d, as in a run.
#include "sim/world.h"

#include <cmath>

#include <gtest/gtest.h>

namespace packsim {
namespace {

constexpr double kG = 9.81;
constexpr double kPi = 3.14159265358979323846;
constexpr double kD = 0.005;  // the paper's 5 mm spheres

WorldSettings test_settings(double dt_s, double size_m = kD) {
  WorldSettings s;
  s.length_unit_m = size_m;
  s.mass_unit_kg = 2500 * kPi * std::pow(size_m, 3) / 6;
  s.gravity_m_per_s2 = kG;
  s.timestep_s = dt_s;
  s.iterations = 10;
  s.sleeping = false;  // these tests start bodies at rest on purpose
  return s;
}

BodySpec sphere_at(const Eigen::Vector3d& p, double d = kD) {
  BodySpec b;
  b.shape = BodyShape::Sphere;
  b.radius_m = d / 2;
  b.mass_kg = 2500 * kPi * std::pow(d, 3) / 6;
  b.position_m = p;
  b.material.rolling_friction = 0.0;
  return b;
}

void run_for(World& w, double t_s) {
  const int n = int(std::lround(t_s / w.settings().timestep_s));
  for (int i = 0; i < n; ++i) w.step();
}

TEST(FreeFall, MatchesBallisticMotion) {
  const double t_s = 0.3, z0_m = 0.5;
  for (double dt_s : {1.0 / 240, 1e-3}) {
    World w(test_settings(dt_s));
    const BodyId b = w.add_body(sphere_at({0, 0, z0_m}));
    run_for(w, t_s);
    // Semi-implicit Euler falls an extra g*dt*t/2; allow exactly that, plus float round-off:
    // each step rounds the position (~z0/d = 100 units) to 2^-24 relative, n steps at most n times.
    const double exact = z0_m - 0.5 * kG * t_s * t_s;
    const double n_steps = t_s / dt_s;
    const double roundoff = n_steps * std::ldexp(z0_m, -24);
    EXPECT_NEAR(w.state(b).position_m.z(), exact, 0.5 * kG * dt_s * t_s + roundoff) << "dt " << dt_s;
    EXPECT_NEAR(w.state(b).velocity_m_per_s.z(), -kG * t_s, 1e-4 * kG * t_s) << "dt " << dt_s;
  }
}

TEST(RestingContact, SphereOnPlaneBarelyPenetrates) {
  World w(test_settings(1e-3));
  w.add_wall_planes({Plane{{0, 0, 1}, 0.0}}, ContactMaterial{});
  const BodyId b = w.add_body(sphere_at({0, 0, 2 * kD}));
  run_for(w, 1.0);
  const BodyState s = w.state(b);
  // Bullet resolves penetration with split impulse; at rest the overlap should be a tiny
  // fraction of d (the probe of this container measured ~0.002 d at this step).
  EXPECT_LT(std::abs(s.position_m.z() - kD / 2), 0.01 * kD);
  EXPECT_LT(s.velocity_m_per_s.norm(), 0.01 * kD / 1e-3);
}

// Inclined plane through the origin rising along +x at angle theta: inward normal
// (-sin, 0, cos); down-slope direction (-cos, 0, -sin).
Plane incline(double theta) { return Plane{{-std::sin(theta), 0, std::cos(theta)}, 0.0}; }

TEST(Incline, SphereRollsWithFiveSeventhsOfGSinTheta) {
  const double theta = 20.0 * kPi / 180, t_s = 0.3;
  World w(test_settings(1e-3));
  ContactMaterial grip;
  grip.friction = 0.5;  // rolling without slip needs mu >= (2/7) tan(theta) = 0.10
  grip.rolling_friction = 0.0;
  grip.restitution = 0.0;
  w.add_wall_planes({incline(theta)}, grip);
  const Eigen::Vector3d normal = incline(theta).normal;
  const Eigen::Vector3d down(-std::cos(theta), 0, -std::sin(theta));
  BodySpec s = sphere_at(normal * (kD / 2));
  s.material = grip;
  const BodyId b = w.add_body(s);
  run_for(w, t_s);
  const double travelled = (w.state(b).position_m - normal * (kD / 2)).dot(down);
  const double expected = 0.5 * (5.0 / 7.0) * kG * std::sin(theta) * t_s * t_s;
  // 1 %: the time discretisation alone gives dt/t = 0.3 %; the rest is the solver's
  // contact and friction rows at 10 iterations.
  EXPECT_NEAR(travelled, expected, 0.01 * expected);
  // And it rolls: angular speed matches v / r within the same tolerance.
  const double v = w.state(b).velocity_m_per_s.norm();
  EXPECT_NEAR(w.state(b).angular_velocity_rad_per_s.norm() * kD / 2, v, 0.01 * v);
}

// The groove of the HSP's edge MA (walls AMB and AMC), inclined at 45 degrees: spheres that
// land near an edge roll into it and stack there (docs/lab/2026-12-17-flagship-studies.md, "Fourteen seeds"). A
// sphere alone in it must move down, at least as fast as rolling without slip on both walls
// and at most as fast as sliding without friction. Rolling on two contacts turns about
// n1 - n2 with effective radius R cos(phi/2), phi the angle between the wall normals, so
// a_roll = g sin(alpha) / (1 + (2/5) / cos^2(phi/2)); with mu = 0.3 the Table A1 sphere
// cannot roll (per unit mass it would need 4.5 m/s^2 of friction; mu (N1 + N2) gives 4.0), so it
// slips.
TEST(Groove, SphereInTheHspEdgeGrooveMovesDownBetweenRollingAndFrictionlessSliding) {
  const double s2 = std::sqrt(2.0), s3 = std::sqrt(3.0), t_s = 0.2, R = kD / 2;
  const Eigen::Vector3d n_amb(0, s2 / s3, 1 / s3), n_amc(1 / s2, -1 / s2, 0);  // inward, through M
  const Eigen::Vector3d down_edge = Eigen::Vector3d(1, 1, -s2) / 2;            // from A towards M
  World w(test_settings(1e-3));
  const ContactMaterial glass;  // Table A1: mu 0.3, rolling 0.001, e 0.5
  w.add_wall_planes({Plane{n_amb, 0}, Plane{n_amc, 0}}, glass);
  const double cos_phi = n_amb.dot(n_amc);
  // 20 d up the edge, touching both walls: the offset a n_amb + a n_amc with a (1 + cos phi) = R.
  const Eigen::Vector3d start = -20 * kD * down_edge + R / (1 + cos_phi) * (n_amb + n_amc);
  BodySpec s = sphere_at(start);
  s.material = glass;
  const BodyId b = w.add_body(s);
  run_for(w, t_s);
  const Eigen::Vector3d end = w.state(b).position_m;
  const double g_along = kG * (-down_edge.z());  // g sin(alpha)
  const double cos2_half_phi = (1 + cos_phi) / 2;
  const double rolled = 0.5 * g_along / (1 + 0.4 / cos2_half_phi) * t_s * t_s;
  const double slid = 0.5 * g_along * t_s * t_s;
  const double travelled = (end - start).dot(down_edge);
  EXPECT_GT(travelled, rolled);
  EXPECT_LT(travelled, slid);
  // And it stays in the groove: on both walls, within the resting overlap of a contact.
  EXPECT_NEAR(n_amb.dot(end), R, 0.01 * kD);
  EXPECT_NEAR(n_amc.dot(end), R, 0.01 * kD);
}

// A rounded cube sliding face down 0.3 s on a 30 degree incline with mu 0.3 (identical wall
// and cube friction mix to mu itself), under the given friction model.
struct SlidingCube {
  double travelled_m;          // down the slope
  double coulomb_m;            // 1/2 g (sin - mu cos) t^2
  double pyramid_m;            // the same with sqrt(2) mu: a friction pyramid's diagonal
  Eigen::Quaterniond orientation;
  Eigen::Vector3d slope_normal;
};

SlidingCube slide_cube(FrictionModel friction) {
  const double theta = 30.0 * kPi / 180, mu = 0.3, t_s = 0.3, edge = 0.01;
  WorldSettings settings = test_settings(1e-3, edge);
  settings.friction = friction;
  World w(settings);
  ContactMaterial m;
  m.friction = mu;
  m.rolling_friction = 0.0;
  m.restitution = 0.0;
  w.add_wall_planes({incline(theta)}, m);
  const Eigen::Vector3d normal = incline(theta).normal;
  const Eigen::Vector3d down(-std::cos(theta), 0, -std::sin(theta));
  BodySpec c;
  c.shape = BodyShape::Box;
  c.half_extents_m = Eigen::Vector3d::Constant(edge / 2);
  c.rounding_m = 0.02 * edge;
  c.mass_kg = 2500 * std::pow(edge, 3);
  c.position_m = normal * (edge / 2);
  // Face down on the slope: rotate the cube by -theta about y so its -z face lies on it.
  c.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(-theta, Eigen::Vector3d::UnitY()));
  c.material = m;
  const BodyId b = w.add_body(c);
  run_for(w, t_s);
  const double g_t2 = 0.5 * kG * t_s * t_s;
  return {(w.state(b).position_m - c.position_m).dot(down), g_t2 * (std::sin(theta) - mu * std::cos(theta)),
          g_t2 * (std::sin(theta) - std::sqrt(2.0) * mu * std::cos(theta)), w.state(b).orientation, normal};
}

TEST(Incline, CubeSlidesWithFriction) {
  const SlidingCube c = slide_cube(FrictionModel::Sliding);
  EXPECT_NEAR(c.travelled_m, c.coulomb_m, 0.02 * c.coulomb_m);  // 2 %: four contact points, one friction pyramid each
  // It slides face down, it does not tip: the cube's bottom face normal stays on the slope
  // normal within 1 degree. (It does yaw about that normal, ~8 degrees in 0.3 s, with
  // anchored friction too: docs/physics.md.)
  const Eigen::Vector3d bottom_axis = c.orientation * Eigen::Vector3d(0, 0, 1);
  EXPECT_GT(bottom_axis.dot(c.slope_normal), std::cos(1.0 * kPi / 180));
}

// Anchored friction (two fixed rows per contact point, friction_model.h) clamps each row at
// mu N, so a cube sliding at an angle to its rows feels between mu N and sqrt(2) mu N.
TEST(Incline, CubeSlidesWithAnchoredFrictionWithinItsFrictionPyramid) {
  const SlidingCube c = slide_cube(FrictionModel::Anchored);
  std::printf("anchored: travelled %.3f of the Coulomb distance (pyramid bound %.3f)\n", c.travelled_m / c.coulomb_m,
              c.pyramid_m / c.coulomb_m);
  EXPECT_LE(c.travelled_m, 1.02 * c.coulomb_m);
  EXPECT_GE(c.travelled_m, 0.98 * c.pyramid_m);
}

// Impacts slower than solver.restitution_threshold are inelastic; faster ones rebound.
TEST(Restitution, ImpactsSlowerThanTheThresholdDoNotBounce) {
  const double drop_m = 0.2 * kD;  // impact at sqrt(2 g h) = 0.14 m/s
  const double impact_m_per_s = std::sqrt(2 * kG * drop_m);
  for (const double threshold : {0.5 * impact_m_per_s, 2.0 * impact_m_per_s}) {
    WorldSettings settings = test_settings(1e-3);
    settings.restitution_threshold_m_per_s = threshold;
    World w(settings);
    ContactMaterial bouncy;
    bouncy.rolling_friction = 0.0;
    bouncy.restitution = 0.8;
    w.add_wall_planes({Plane{{0, 0, 1}, 0.0}}, bouncy);
    BodySpec s = sphere_at({0, 0, kD / 2 + drop_m});
    s.material = bouncy;
    const BodyId b = w.add_body(s);
    double up_m_per_s = 0;
    for (int i = 0; i < 200; ++i) {
      w.step();
      up_m_per_s = std::max(up_m_per_s, w.state(b).velocity_m_per_s.z());
    }
    if (threshold < impact_m_per_s) {
      // Rebound speed e v; at 1 ms Bullet's speculative contact takes a little (docs/accuracy.md).
      EXPECT_NEAR(up_m_per_s, 0.8 * impact_m_per_s, 0.15 * 0.8 * impact_m_per_s) << "threshold " << threshold;
    } else {
      EXPECT_LT(up_m_per_s, 0.05 * impact_m_per_s) << "threshold " << threshold;
    }
  }
}

TEST(EffectSelection, NoRollingFrictionMeansNoRollingRows) {
  for (double mu_r : {0.0, 0.01}) {
    World w(test_settings(1e-3));
    ContactMaterial m;
    m.rolling_friction = mu_r;
    w.add_wall_planes({Plane{{0, 0, 1}, 0.0}}, m);
    BodySpec s = sphere_at({0, 0, kD});
    s.material = m;
    w.add_body(s);
    run_for(w, 0.2);
    const auto effects = w.active_effects();
    const bool listed = std::find(effects.begin(), effects.end(), "rolling_friction") != effects.end();
    EXPECT_GT(w.solver_counters().contact_rows, 0u);
    if (mu_r == 0.0) {
      EXPECT_EQ(w.solver_counters().rolling_friction_rows, 0u);
      EXPECT_FALSE(listed);
    } else {
      EXPECT_GT(w.solver_counters().rolling_friction_rows, 0u);
      EXPECT_TRUE(listed);
    }
  }
}

TEST(EffectSelection, SoftContactOnlyWhenNamed) {
  World w(test_settings(1e-3));
  w.add_body(sphere_at({0, 0, 0}));
  auto effects = w.active_effects();
  EXPECT_EQ(std::count(effects.begin(), effects.end(), "soft_contact"), 0);
  BodySpec soft = sphere_at({0, 0, 2 * kD});
  soft.material.stiffness_n_per_m = 1e4;
  soft.material.damping_n_s_per_m = 1.0;
  w.add_body(soft);
  effects = w.active_effects();
  EXPECT_EQ(std::count(effects.begin(), effects.end(), "soft_contact"), 1);
}

TEST(Sleeping, RestingBodiesFallAsleepAndStayPut) {
  WorldSettings s = test_settings(1e-3);
  s.sleeping = true;
  s.sleep_linear_m_per_s = 3 * kD;
  s.sleep_time_s = 0.1;
  World w(s);
  w.add_wall_planes({Plane{{0, 0, 1}, 0.0}}, ContactMaterial{});
  const BodyId b = w.add_body(sphere_at({0, 0, kD}));
  run_for(w, 1.0);
  EXPECT_TRUE(w.all_asleep());
  EXPECT_EQ(w.kinetic_energy_j(), 0.0);
  EXPECT_NEAR(w.state(b).position_m.z(), kD / 2, 0.01 * kD);
}

TEST(KineticEnergy, TranslationAndRotation) {
  WorldSettings s = test_settings(1e-3);
  s.gravity_m_per_s2 = 0;
  World w(s);
  BodySpec b = sphere_at({0, 0, 0});
  b.velocity_m_per_s = {0.2, 0, 0};
  b.angular_velocity_rad_per_s = {0, 0, 10};
  w.add_body(b);
  const double inertia = 0.4 * b.mass_kg * std::pow(kD / 2, 2);
  const double expected = 0.5 * b.mass_kg * 0.04 + 0.5 * inertia * 100;
  EXPECT_NEAR(w.kinetic_energy_j(), expected, 1e-5 * expected);  // float Bullet: 1e-5 relative
}

TEST(Precision, ThisBinaryIsFloat) { EXPECT_STREQ(World::bullet_precision(), "float"); }

}  // namespace
}  // namespace packsim

namespace packsim {
namespace {

TEST(Freezing, FrozenBodyHoldsStillAndSupportsThenThawsAndFalls) {
  World w(test_settings(1e-3));
  const BodyId base = w.add_body(sphere_at({0, 0, 0.05}));
  w.freeze(base);
  EXPECT_TRUE(w.is_frozen(base));
  EXPECT_EQ(w.frozen_count(), 1);
  EXPECT_EQ(w.awake_count(), 0);
  // A sphere dropped onto the frozen one comes to rest on top of it.
  const BodyId top = w.add_body(sphere_at({0, 0, 0.05 + 1.5 * kD}));
  run_for(w, 0.5);
  EXPECT_NEAR(w.position_m(base).z(), 0.05, 1e-12);  // static: not moved by gravity or the impact
  EXPECT_NEAR(w.position_m(top).z(), 0.05 + kD, 0.01 * kD);
  // Thawed, it falls freely again (no floor): ballistic within the Euler error.
  w.thaw(base);
  EXPECT_FALSE(w.is_frozen(base));
  run_for(w, 0.1);
  EXPECT_NEAR(w.position_m(base).z(), 0.05 - 0.5 * kG * 0.01, 0.5 * kG * 1e-3 * 0.1 + 1e-6);
}

}  // namespace
}  // namespace packsim
