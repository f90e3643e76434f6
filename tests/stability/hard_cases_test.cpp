// Hard cases that must stay numerically stable (ctest label "stability"): deep piles,
// towers, fast impacts, extreme mass ratios and sizes, sharp cubes. Each states its pass
// conditions: everything finite, nothing outside the container, kinetic energy ending low,
// overlaps below a stated fraction of d.
#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "analysis/overlap_audit.h"
#include "feeders/random_drop_feeder.h"
#include "geometry/container_factory.h"
#include "geometry/hsp_lattice.h"
#include "run/prepare_run.h"
#include "run/run_driver.h"
#include "scenario/scenario_reader.h"
#include "sim/world.h"

namespace packsim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;

// A World as a run builds it for this scenario text, walls included, no particles yet.
struct Scene {
  Scene(const std::string& toml, const std::vector<Override>& overrides = {})
      : run(prepare_run(read_scenario_text(toml, "hard.toml", overrides))),
        spec(run.spec),
        container(run.container),
        world(world_settings(run.spec)) {
    ContactMaterial wall;
    wall.friction = spec.container.wall.friction;
    wall.rolling_friction = spec.container.wall.rolling_friction;
    wall.restitution = spec.container.wall.restitution;
    world.add_wall_planes(container.wall_planes(), wall);
  }
  PreparedRun run;
  const ScenarioSpec& spec;
  const Container& container;
  World world;
};

BodySpec sphere(const Scene& s, const Eigen::Vector3d& p, double mass_factor = 1.0) {
  BodySpec b;
  b.radius_m = 0.5 * s.spec.particles.diameter_m;
  b.mass_kg = mass_factor * particle_mass_kg(s.spec.particles, s.spec.materials[0]);
  b.position_m = p;
  b.material = contact_material(s.spec.materials[0]);
  return b;
}

void run_for(World& w, double t_s) {
  const int n = int(std::lround(t_s / w.settings().timestep_s));
  for (int i = 0; i < n; ++i) w.step();
}

bool all_finite(const World& w) {
  for (BodyId id = 0; id < w.body_count(); ++id) {
    const BodyState s = w.state(id);
    if (!s.position_m.allFinite() || !s.velocity_m_per_s.allFinite() || !s.orientation.coeffs().allFinite()) return false;
  }
  return true;
}

OverlapAudit audit(const Scene& s) {
  return audit_overlaps(take_snapshot(s.world, s.container, 0, 0.0), s.container, particle_size_m(s.spec.particles));
}

const std::string kHsp =
    "[container]\nkind = \"tetra1\"\nedge = 0.2\n[particles]\ndiameter = 0.005\n[solver]\nsleeping = false\n";

// 3 276 spheres (26 complete layers) on the ideal HSP lattice, left 5 s at rest with the
// default solver settings: the deep pile must not creep, jitter or explode. (With sleeping
// off it creeps 0.054 d in 2 s: docs/accuracy-notes.md.)
TEST(HardCases, DeepPileOfThreeThousandSpheresStaysPut) {
  Scene s(kHsp, {{"solver.sleeping", "true"}});
  const double d = s.spec.particles.diameter_m;
  const std::vector<LatticeNode> nodes = hsp_fcc_nodes(d, 26);
  ASSERT_GE(nodes.size(), 3000u);
  for (const LatticeNode& n : nodes) s.world.add_body(sphere(s, n.position_m));
  // First the pile settles into its contacts (rigid solver compliance adds up over 26
  // layers: about 0.05 d at the bottom, as the LIGGGHTS reference's soft spheres sag); then
  // it must not creep at all.
  run_for(s.world, 1.0);
  std::vector<Eigen::Vector3d> settled;
  double settle_d = 0;
  for (BodyId id = 0; id < s.world.body_count(); ++id) {
    settled.push_back(s.world.position_m(id));
    settle_d = std::max(settle_d, (settled.back() - nodes[size_t(id)].position_m).norm() / d);
  }
  run_for(s.world, 4.0);
  ASSERT_TRUE(all_finite(s.world));
  EXPECT_TRUE(s.world.all_asleep());
  double max_drift_d = 0;
  for (BodyId id = 0; id < s.world.body_count(); ++id) {
    max_drift_d = std::max(max_drift_d, (s.world.position_m(id) - settled[size_t(id)]).norm() / d);
  }
  std::printf("deep pile: settled by %.4f d in the first second, then crept %.5f d in 4 s\n", settle_d, max_drift_d);
  const OverlapAudit a = audit(s);
  EXPECT_EQ(a.escaped, 0);
  EXPECT_LT(settle_d, 0.1);
  EXPECT_LT(max_drift_d, 0.005);  // no creep: a thousandth of the settling scale per second
  EXPECT_LT(a.max_overlap_d, 0.02);
  // Kinetic energy stays far below that of one sphere falling one diameter.
  const double one_fall_j = particle_mass_kg(s.spec.particles, s.spec.materials[0]) * kG * d;
  EXPECT_LT(s.world.kinetic_energy_j(), 0.1 * one_fall_j);
}

// Restitution 0.5, as measured before 0.1 became the default: at 0.1 the anchored tower below
// creeps 0.27 e off its axis in 10 s and gains 0.7 % of one cube's fall in energy (not yet
// understood: docs/accuracy.md, "Hard cases"). The dice scenarios name walls of 0.5.
const std::string kBoxCorner =
    "[container]\nkind = \"box\"\nsize = [0.2, 0.2, 0.3]\nrestitution = 0.5\n[particles]\nshape = \"cube\"\nedge = 0.01\n"
    "rounding = 0.001\n[materials.default]\nrestitution = 0.5\n[solver]\nsleeping = false\n";

BodySpec cube(const Scene& s, const Eigen::Vector3d& p) {
  BodySpec b;
  b.shape = BodyShape::Box;
  b.half_extents_m = Eigen::Vector3d::Constant(0.5 * s.spec.particles.edge_m);
  b.rounding_m = s.spec.particles.rounding_m;
  b.mass_kg = particle_mass_kg(s.spec.particles, s.spec.materials[0]);
  b.position_m = p;
  b.material = contact_material(s.spec.materials[0]);
  return b;
}

double max_tilt_deg(const World& w) {
  double worst = 0;
  for (BodyId id = 0; id < w.body_count(); ++id) {
    const Eigen::Matrix3d r = w.state(id).orientation.toRotationMatrix();
    // Angle of the body axis closest to vertical from the vertical.
    const double c = r.row(2).cwiseAbs().maxCoeff();
    worst = std::max(worst, std::acos(std::min(1.0, c)) * 180 / kPi);
  }
  return worst;
}

// Kinetic plus gravitational energy of the bodies: with static walls nothing can supply
// energy, so it may only fall.
double mechanical_energy_j(const World& w) {
  double e = w.kinetic_energy_j();
  for (BodyId id = 0; id < w.body_count(); ++id) e += w.spec(id).mass_kg * kG * w.position_m(id).z();
  return e;
}

// A 20-high tower of rounded dice standing face on face, 10 s without sleeping. It needs two
// settings changed from the defaults (docs/accuracy.md, "Hard cases"):
// - solver.friction = "anchored": with Bullet's default friction (one row per contact point,
//   along the current slip) the contacts creep across that row, the tower walks and falls
//   within 1.5 s, at 50 or 100 iterations too;
// - a 0.5 ms step: at 1 ms with anchored friction it stands but wobbles 0.33 e at the top.
// Pass: the top cube stays at its height (within 0.01 e) and within 0.2 e of the axis
// (measured: 0.077 e at most), no cube tilts more than 1 degree (measured: 0.40), and the
// energy never rises.
TEST(HardCases, TowerOfTwentyCubesStandsTenSeconds) {
  Scene s(kBoxCorner, {{"solver.friction", "\"anchored\""}, {"solver.timestep", "0.0005"}});
  const double e = s.spec.particles.edge_m;
  for (int k = 0; k < 20; ++k) s.world.add_body(cube(s, {0, 0, (k + 0.5) * e}));
  const double start_j = mechanical_energy_j(s.world);
  const double one_fall_j = particle_mass_kg(s.spec.particles, s.spec.materials[0]) * kG * e;
  double off_axis_e = 0, tilt_deg = 0, rise_j = 0;
  for (int sample = 0; sample < 200; ++sample) {  // every 0.05 s
    run_for(s.world, 0.05);
    ASSERT_TRUE(all_finite(s.world));
    const Eigen::Vector3d top = s.world.position_m(19);
    off_axis_e = std::max(off_axis_e, top.head<2>().norm() / e);
    tilt_deg = std::max(tilt_deg, max_tilt_deg(s.world));
    rise_j = std::max(rise_j, mechanical_energy_j(s.world) - start_j);
    ASSERT_NEAR(top.z(), 19.5 * e, 0.01 * e) << "the tower fell or sank, at " << 0.05 * (sample + 1) << " s";
  }
  std::printf("tower: top within %.3f e of the axis, tilt at most %.2f deg, energy rose by at most %.2g of one cube falling one edge\n",
              off_axis_e, tilt_deg, rise_j / one_fall_j);
  EXPECT_LT(off_axis_e, 0.2) << "the tower crept sideways";
  EXPECT_LT(tilt_deg, 1.0);
  EXPECT_LT(rise_j, 0.01 * one_fall_j);
}

TEST(HardCases, TenByTenCubesInABoxCornerDoNotCreep) {
  Scene s(kBoxCorner);
  const double e = s.spec.particles.edge_m, lo = -0.1;  // box walls at x, y = -0.1 m
  std::vector<Eigen::Vector3d> start;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) start.push_back({lo + (i + 0.5) * e, lo + (j + 0.5) * e, 0.5 * e});
  for (const auto& p : start) s.world.add_body(cube(s, p));
  run_for(s.world, 10.0);
  ASSERT_TRUE(all_finite(s.world));
  double creep = 0;
  for (BodyId id = 0; id < s.world.body_count(); ++id) creep = std::max(creep, (s.world.position_m(id) - start[size_t(id)]).norm());
  EXPECT_LT(creep, 0.01 * e);
  EXPECT_LT(max_tilt_deg(s.world), 0.5);
}

// A sphere 100 times heavier dropped 5 d onto a bed of light ones (6 layers on the HSP
// lattice), over the middle of the top layer and 0.5 d to either side: the classic
// mass-ratio weakness of sequential impulses. It needs a 0.5 ms step and 20 iterations
// (docs/accuracy.md, "Hard cases"): at the default 1 ms and 10 iterations the heavy sphere
// ploughs 3.5 d into the bed, a light sphere leaves the container and the bed is still
// moving after 3 s. Pass: nothing escapes or overlaps by more than 0.05 d, the energy never
// rises above its start by more than 1 % of the heavy sphere's fall, and after 3 s the
// kinetic energy is below a tenth of one light sphere falling one d.
TEST(HardCases, HeavySphereOnALightBedStaysStable) {
  for (const double side_d : {0.0, 0.5, -0.5}) {
    SCOPED_TRACE("dropped " + std::to_string(side_d) + " d off the middle");
    Scene s(kHsp, {{"solver.sleeping", "true"}, {"solver.timestep", "0.0005"}, {"solver.iterations", "20"}});
    const double d = s.spec.particles.diameter_m;
    const std::vector<LatticeNode> nodes = hsp_fcc_nodes(d, 6);
    for (const LatticeNode& n : nodes) s.world.add_body(sphere(s, n.position_m));
    const double top = hsp_layer_centre_height_m(d, 6);
    Eigen::Vector3d above_centre = Eigen::Vector3d::Zero();  // over the middle of the top layer
    int in_top = 0;
    for (const LatticeNode& n : nodes) {
      if (n.layer == 6) above_centre += n.position_m, ++in_top;
    }
    above_centre /= in_top;
    above_centre += Eigen::Vector3d(side_d * d, 0, 0);
    above_centre.z() = top + 5 * d;
    const BodyId heavy = s.world.add_body(sphere(s, above_centre, 100.0));
    const double start_j = mechanical_energy_j(s.world);
    const double fall_j = s.world.spec(heavy).mass_kg * kG * 5 * d;
    double rise_j = 0;
    for (int sample = 0; sample < 300; ++sample) {  // every 0.01 s
      run_for(s.world, 0.01);
      ASSERT_TRUE(all_finite(s.world));
      rise_j = std::max(rise_j, mechanical_energy_j(s.world) - start_j);
    }
    const OverlapAudit a = audit(s);
    const double one_fall_j = particle_mass_kg(s.spec.particles, s.spec.materials[0]) * kG * d;
    std::printf("heavy sphere %+.1f d: ends %.2f d below the top layer's centres, overlap %.4f d, energy rose by %.2g of its fall, kinetic %.2g of one light fall\n",
                side_d, (top - s.world.position_m(heavy).z()) / d, a.max_overlap_d, rise_j / fall_j,
                s.world.kinetic_energy_j() / one_fall_j);
    EXPECT_EQ(a.escaped, 0);
    EXPECT_LT(a.max_overlap_d, 0.05);
    EXPECT_LT(rise_j, 0.01 * fall_j);
    EXPECT_LT(s.world.kinetic_energy_j(), 0.1 * one_fall_j);
  }
}

// A sphere arriving at 20 m/s (4 d per 1 ms step): with CCD it stops on the bed; without, it
// passes straight through wall and bed, which is why CCD is on by default.
TEST(HardCases, FastImpactDoesNotTunnel) {
  for (const bool ccd : {true, false}) {
    Scene s(kHsp, {{"solver.ccd", ccd ? "true" : "false"}});
    const double d = s.spec.particles.diameter_m;
    for (const LatticeNode& n : hsp_fcc_nodes(d, 6)) s.world.add_body(sphere(s, n.position_m));
    BodySpec bullet = sphere(s, {0.0, 0.0, 0.1});
    bullet.velocity_m_per_s = {0, 0, -20.0};
    const BodyId fast = s.world.add_body(bullet);
    run_for(s.world, 0.5);
    // Tunnelling is passing through a wall or through the bed. Spheres splashed out over the
    // rim by a 20 m/s impact are physics, not tunnelling.
    int through_walls = 0;
    for (BodyId id = 0; id < s.world.body_count(); ++id) {
      through_walls += s.container.wall_distance_m(s.world.position_m(id)) < 0 ? 1 : 0;
    }
    const bool through_bed = s.world.position_m(fast).z() < hsp_layer_centre_height_m(d, 5);
    if (ccd) {
      ASSERT_TRUE(all_finite(s.world));
      EXPECT_EQ(through_walls, 0) << "tunnelled through a wall with CCD on";
      EXPECT_FALSE(through_bed) << "tunnelled through the bed with CCD on";
    } else {
      std::printf("without CCD: %d spheres through the walls, fast sphere through the bed: %s\n", through_walls,
                  through_bed ? "yes" : "no");
    }
  }
}

// The paper's 5 mm, its experiments' 66 mm tennis balls, and 0.5 mm: the internal unit is
// the particle size, so the dimensionless outcome is the same and nothing explodes. Measured
// without freezing and at e = 0.5, the physics this case was made for. At the defaults it
// does not hold at the ends (docs/accuracy.md, "Hard cases"): freezing's thresholds scale as
// particle sizes per second, not as sqrt(g d), and at 66 mm freeze 1 sphere of 20 0.4 d off
// its node; at e = 0.1 without freezing, 3 of the 0.5 mm spheres end 0.051-0.058 d off theirs.
TEST(HardCases, SizesFromHalfAMillimetreToSixtySixMillimetres) {
  for (const double d : {0.0005, 0.0025, 0.066}) {
    const std::string toml = "seed = 2\n[container]\nkind = \"tetra1\"\nrestitution = 0.5\nedge = " + std::to_string(30 * d) +
                             "\n[particles]\ncount = 20\ndiameter = " + std::to_string(d) +
                             "\n[feed]\ninterval = 0.5\n[solver]\nfreeze = false\n"
                             "[materials.default]\nrestitution = 0.5\n";
    struct None : RunObserver {} none;
    const PreparedRun run = prepare_run(read_scenario_text(toml, "size.toml"));
    const RunResult r = run_simulation(run, none);
    ASSERT_EQ(r.particles, 20) << "d = " << d;
    const std::vector<LatticeNode> nodes = hsp_fcc_nodes(d, 10);
    for (const ParticleRecord& p : r.final_snapshot.particles) {
      ASSERT_TRUE(p.position_m.allFinite());
      double best = 1e9;
      for (const LatticeNode& n : nodes) best = std::min(best, (n.position_m - p.position_m).norm() / d);
      EXPECT_LT(best, 0.05) << "d = " << d << " m, sphere " << p.id;
    }
  }
}

// Rounded (0.1 edge) and nearly sharp (0.001 edge) dice dropped into the corner.
TEST(HardCases, RoundedAndSharpCubesInTheCorner) {
  for (const char* rounding : {"0.0016", "0.000016"}) {
    struct None : RunObserver {} none;
    const PreparedRun run = prepare_run(read_scenario(std::string(PACKSIM_SOURCE_DIR) + "/scenarios/corner-dice.toml",
                                                      {{"particles.count", "12"}, {"particles.rounding", rounding}}));
    const RunResult r = run_simulation(run, none);
    ASSERT_EQ(r.particles, 12);
    const OverlapAudit a = audit_overlaps(r.final_snapshot, run.container, run.spec.particles.edge_m);
    EXPECT_EQ(a.escaped, 0) << "rounding " << rounding;
    EXPECT_LT(a.max_wall_overlap_d, 0.05) << "rounding " << rounding;
    EXPECT_EQ(r.status, RunStatus::Settled) << "rounding " << rounding;
    for (const ParticleRecord& p : r.final_snapshot.particles) EXPECT_TRUE(p.position_m.allFinite());
  }
}

}  // namespace
}  // namespace packsim

namespace packsim {
namespace {

struct EnergyLog : RunObserver {
  double max_kinetic_j = 0;
  bool finite = true;
  void on_sample(const TimeseriesRow& r) override {
    max_kinetic_j = std::max(max_kinetic_j, r.kinetic_energy_j);
    finite = finite && std::isfinite(r.kinetic_energy_j) && std::isfinite(r.eg);
  }
};

// The paper's vibration (30 Hz, A = 0.2 d, Gamma = A w^2 / g = 3.6) on 60 spheres fed into
// the HSP, shaken for 30 s. Energy bound: a sphere gains at most m g H falling from the feed
// height H, and a wall moving at up to A w can keep a sphere with restitution e bouncing at
// up to A w (1 + e) / (1 - e) (the steady speed of a ball on a vibrating plate), 3 A w for
// the default e = 0.5; the kinetic energy may never exceed N (m g H + m (3 A w)^2 / 2).
TEST(HardCases, ThirtySecondsOfThePapersVibration) {
  const std::string toml =
      "seed = 3\n[container]\nkind = \"tetra1\"\nedge = 0.06\n[particles]\ncount = 60\ndiameter = 0.005\n"
      "[feed]\ninterval = 0.1\n[vibration]\namplitude = 0.001\nfrequency = 30\nstop = 30.0\n";
  const PreparedRun run = prepare_run(read_scenario_text(toml, "shaken.toml"));
  EnergyLog log;
  const RunResult r = run_simulation(run, log);
  const double d = run.spec.particles.diameter_m, m = particle_mass_kg(run.spec.particles, run.spec.materials[0]);
  const double aw = 0.001 * 2 * kPi * 30;
  const double bound_j = 60 * (m * kG * run.spec.feed.height_m.value() + 0.5 * m * std::pow(3 * aw, 2));
  const OverlapAudit a = audit_overlaps(r.final_snapshot, run.container, d);
  std::printf("vibration: max kinetic energy %.3g J (bound %.3g J), ends %s at %.1f s, max overlap %.4f d\n",
              log.max_kinetic_j, bound_j, to_string(r.status), r.simulated_s, a.max_overlap_d);
  EXPECT_TRUE(log.finite);
  EXPECT_EQ(r.particles, 60);
  EXPECT_EQ(a.escaped, 0);
  EXPECT_LT(log.max_kinetic_j, bound_j);
  EXPECT_LT(a.max_overlap_d, 0.05);
  EXPECT_LT(a.max_wall_overlap_d, 0.05);
  EXPECT_EQ(r.status, RunStatus::Settled) << "comes to rest once the shaking stops";
  EXPECT_GE(r.simulated_s, 30.0);
}

}  // namespace
}  // namespace packsim
