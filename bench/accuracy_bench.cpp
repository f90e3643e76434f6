// What accuracy costs in time, on reference problems with known answers (docs/accuracy.md).
// For each solver setting (the defaults, then one knob changed at a time) it runs:
//   free_fall  a sphere falls 0.3 s: error of the height, over the distance fallen
//   bounce     a sphere dropped 5 d on a plane, restitution 0.5: rebound height / drop vs e^2
//   roll       a sphere on a 20 deg incline (mu 0.5): acceleration vs 5/7 g sin(theta)
//   slide      a cube on a 30 deg incline (mu 0.2): acceleration vs g (sin - mu cos)
//   pocket     a sphere settling on three touching fixed spheres: height vs d sqrt(2/3)
//   crystal    the ideal 8-layer HSP crystal (204 spheres) left 10 s: largest drift (in d)
//   overlap    the largest overlap in that crystal after 10 s (in d)
//   column     20 dice standing face on face, 10 s: the top die's distance off the axis (in e)
// and prints one CSV row per setting: errors (relative, or in d), steps, wall seconds, and the
// wall time as a ratio to the defaults measured in the same invocation.
// Usage: bench_accuracy [--only NAME]   (build/bench/bench_accuracy_double: the same, double Bullet)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "geometry/container_factory.h"
#include "geometry/hsp_lattice.h"
#include "sim/world.h"

namespace {

using namespace packsim;

constexpr double kG = 9.81, kPi = 3.14159265358979323846, kD = 0.005;

struct Knobs;
struct Setting {
  std::string name;
  std::function<void(Knobs&)> apply;
};

WorldSettings base_settings() {
  WorldSettings s;  // the defaults packsim runs with (scenarios/README.md)
  s.length_unit_m = kD;
  s.mass_unit_kg = 2500 * kPi * std::pow(kD, 3) / 6;
  s.gravity_m_per_s2 = kG;
  s.timestep_s = 1e-3;
  s.iterations = 10;
  s.sleeping = false;
  return s;
}

// One setting of the study: the engine's settings, and what the bodies carry: an optional
// soft contact (stiffness and damping of every body and wall) and the cube's rounding, which
// is its collision margin. (A sphere's margin is its radius in Bullet: no knob.)
struct Knobs {
  WorldSettings world = base_settings();
  std::optional<double> stiffness_n_per_m, damping_n_s_per_m;
  double cube_rounding_edges = 0.1;
};

ContactMaterial wall(const Knobs& k, double restitution = 0.5, double friction = 0.3) {
  ContactMaterial m;
  m.rolling_friction = 0;
  m.restitution = restitution;
  m.friction = friction;
  m.stiffness_n_per_m = k.stiffness_n_per_m;
  m.damping_n_s_per_m = k.damping_n_s_per_m;
  return m;
}

BodySpec sphere_at(const Knobs& k, const Eigen::Vector3d& p, double restitution = 0.5, double friction = 0.3) {
  BodySpec b;
  b.radius_m = kD / 2;
  b.mass_kg = 2500 * kPi * std::pow(kD, 3) / 6;
  b.position_m = p;
  b.material = wall(k, restitution, friction);
  return b;
}

struct Outcome {
  double error = 0;
  long steps = 0;
};

void run_for(World& w, double t_s, long& steps) {
  const long n = std::lround(t_s / w.settings().timestep_s);
  for (long i = 0; i < n; ++i) w.step();
  steps += n;
}

Outcome free_fall(const Knobs& k) {
  World w(k.world);
  const BodyId b = w.add_body(sphere_at(k, {0, 0, 0.5}));
  Outcome o;
  run_for(w, 0.3, o.steps);
  const double fallen = 0.5 * kG * 0.09;
  o.error = std::abs(w.state(b).position_m.z() - (0.5 - fallen)) / fallen;
  return o;
}

Outcome bounce(const Knobs& k) {
  const WorldSettings& s = k.world;
  World w(s);
  w.add_wall_planes({Plane{{0, 0, 1}, 0.0}}, wall(k));
  const double h0 = 5 * kD;
  const BodyId b = w.add_body(sphere_at(k, {0, 0, h0 + kD / 2}));
  Outcome o;
  double apex = 0;
  bool bounced = false;
  const long n = std::lround(0.6 / s.timestep_s);
  for (long i = 0; i < n; ++i) {
    w.step();
    ++o.steps;
    const BodyState st = w.state(b);
    if (!bounced && st.velocity_m_per_s.z() > 0) bounced = true;
    if (bounced) {
      if (st.velocity_m_per_s.z() <= 0) break;  // the rebound's apex
      apex = st.position_m.z() - kD / 2;
    }
  }
  // Restitution mixes to 0.5 for equal materials (docs/physics.md): rebound height e^2 h0.
  o.error = std::abs(apex / h0 - 0.25) / 0.25;
  return o;
}

Plane incline(double theta) { return Plane{{-std::sin(theta), 0, std::cos(theta)}, 0.0}; }

Outcome roll(const Knobs& k) {
  const double theta = 20 * kPi / 180, t = 0.3;
  World w(k.world);
  w.add_wall_planes({incline(theta)}, wall(k, 0, 0.5));
  const Eigen::Vector3d n(-std::sin(theta), 0, std::cos(theta));
  const BodyId b = w.add_body(sphere_at(k, n * (kD / 2), 0, 0.5));
  Outcome o;
  run_for(w, t, o.steps);
  const double a = 2 * (w.state(b).position_m - n * (kD / 2)).norm() / (t * t);
  const double exact = 5.0 / 7.0 * kG * std::sin(theta);
  o.error = std::abs(a - exact) / exact;
  return o;
}

Outcome slide(const Knobs& k) {
  const double theta = 30 * kPi / 180, mu = 0.2, t = 0.3, e = 0.016;
  WorldSettings cube_units = k.world;
  cube_units.length_unit_m = e;
  cube_units.mass_unit_kg = 1200 * e * e * e;
  World w(cube_units);
  w.add_wall_planes({incline(theta)}, wall(k, 0, mu));
  BodySpec b;
  b.shape = BodyShape::Box;
  b.half_extents_m = Eigen::Vector3d::Constant(e / 2);
  b.rounding_m = k.cube_rounding_edges * e;
  b.mass_kg = cube_units.mass_unit_kg;
  b.material = wall(k, 0, mu);
  const Eigen::Vector3d n(-std::sin(theta), 0, std::cos(theta));
  b.position_m = n * (e / 2);
  b.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(-theta, Eigen::Vector3d::UnitY()));
  const BodyId id = w.add_body(b);
  Outcome o;
  run_for(w, t, o.steps);
  const double a = 2 * (w.state(id).position_m - b.position_m).norm() / (t * t);
  const double exact = kG * (std::sin(theta) - mu * std::cos(theta));
  o.error = std::abs(a - exact) / exact;
  return o;
}

Outcome pocket(const Knobs& k) {
  World w(k.world);
  const double r = kD / std::sqrt(3.0);  // three touching spheres on a circle of radius d / sqrt 3
  for (int i = 0; i < 3; ++i) {
    const double phi = 2 * kPi * i / 3;
    w.freeze(w.add_body(sphere_at(k, {r * std::cos(phi), r * std::sin(phi), 0}, 0)));
  }
  // Released just above its rest height, restitution 0: it settles rather than bouncing out.
  const BodyId top = w.add_body(sphere_at(k, {0.0001, 0.00005, 0.85 * kD}, 0));
  Outcome o;
  run_for(w, 1.0, o.steps);
  o.error = std::abs(w.state(top).position_m.z() - kD * std::sqrt(2.0 / 3.0)) / kD;  // in d
  return o;
}

// A column: 20 rounded dice (0.1 e) standing face on face on a floor, 10 s: how far the top
// die wanders off the axis, in edges (below 1: it stands; more: it fell and slid away).
Outcome column(const Knobs& k) {
  const double e = 0.01;
  WorldSettings cube_units = k.world;
  cube_units.length_unit_m = e;
  cube_units.mass_unit_kg = 2500 * e * e * e;
  World w(cube_units);
  w.add_wall_planes({Plane{{0, 0, 1}, 0.0}}, wall(k));
  BodyId top = 0;
  for (int i = 0; i < 20; ++i) {
    BodySpec b;
    b.shape = BodyShape::Box;
    b.half_extents_m = Eigen::Vector3d::Constant(e / 2);
    b.rounding_m = 0.1 * e;
    b.mass_kg = cube_units.mass_unit_kg;
    b.material = wall(k);
    b.position_m = {0, 0, (i + 0.5) * e};
    top = w.add_body(b);
  }
  Outcome o;
  run_for(w, 10.0, o.steps);
  o.error = w.state(top).position_m.head<2>().norm() / e;
  return o;
}

struct CrystalOutcome {
  Outcome drift, overlap;
};

CrystalOutcome crystal(const Knobs& k) {
  ContainerSpec hsp;  // the default scenario's HSP (Table 1 No. 1, edge 30 d)
  hsp.kind = ContainerKind::Tetra1;
  hsp.edge_m = 0.15;
  World w(k.world);
  w.add_wall_planes(build_container(hsp, ".").wall_planes(), wall(k));
  const std::vector<LatticeNode> nodes = hsp_fcc_nodes(kD, 8);
  for (const LatticeNode& n : nodes) w.add_body(sphere_at(k, n.position_m));
  CrystalOutcome c;
  run_for(w, 10.0, c.drift.steps);
  for (BodyId id = 0; id < w.body_count(); ++id) {
    c.drift.error = std::max(c.drift.error, (w.state(id).position_m - nodes[size_t(id)].position_m).norm() / kD);
  }
  for (BodyId i = 0; i < w.body_count(); ++i) {
    for (BodyId j = i + 1; j < w.body_count(); ++j) {
      const double gap = (w.position_m(i) - w.position_m(j)).norm() - kD;
      c.overlap.error = std::max(c.overlap.error, -gap / kD);
    }
  }
  c.overlap.steps = c.drift.steps;
  return c;
}

std::string shortest(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Errors on reference problems with known answers, and their cost, for each solver setting "
               "(docs/accuracy.md). CSV on stdout."};
  std::string only;
  app.add_option("--only", only, "Run only the setting of this name");
  CLI11_PARSE(app, argc, argv);

  auto world = [](auto f) { return [f](Knobs& k) { f(k.world); }; };
  std::vector<Setting> settings = {{"default", [](Knobs&) {}}};
  for (double hz : {240.0, 500.0, 2000.0, 5000.0, 10000.0}) {
    settings.push_back({"dt=1/" + std::to_string(int(hz)), world([hz](WorldSettings& s) { s.timestep_s = 1 / hz; })});
  }
  settings.push_back({"substeps=4", world([](WorldSettings& s) { s.substeps = 4; })});
  for (int it : {5, 20, 50, 100}) {
    settings.push_back({"iterations=" + std::to_string(it), world([it](WorldSettings& s) { s.iterations = it; })});
  }
  settings.push_back({"split_impulse=off", world([](WorldSettings& s) { s.split_impulse = false; })});
  settings.push_back({"ccd=off", world([](WorldSettings& s) { s.ccd = false; })});
  settings.push_back({"speculative_contacts=off", world([](WorldSettings& s) { s.speculative_contacts = false; })});
  for (double hz : {2000.0, 10000.0}) {
    settings.push_back({"speculative_contacts=off dt=1/" + std::to_string(int(hz)), world([hz](WorldSettings& s) {
                          s.speculative_contacts = false, s.timestep_s = 1 / hz;
                        })});
  }
  settings.push_back({"friction=anchored", world([](WorldSettings& s) { s.friction = FrictionModel::Anchored; })});
  for (double erp : {0.05, 0.5, 0.8}) {
    settings.push_back({"erp=" + shortest(erp), world([erp](WorldSettings& s) { s.contact_erp = erp; })});
  }
  for (double cfm : {1e-5, 1e-4, 1e-3}) {
    settings.push_back({"cfm=" + shortest(cfm), world([cfm](WorldSettings& s) { s.contact_cfm = cfm; })});
  }
  // 2 g dt: the speed one step of gravity gives, twice; Bullet's own default is 0.2 d/s.
  settings.push_back({"restitution_threshold=2g*dt", world([](WorldSettings& s) {
                        s.restitution_threshold_m_per_s = 2 * kG * s.timestep_s;
                      })});
  // Soft contact: every body and wall carries k and c (pairs mix in series: k/2, c/2), damping
  // for a restitution near 0.5 (damping ratio 0.2 of the pair).
  for (double k_n_per_m : {1e2, 1e3, 1e4}) {
    settings.push_back({"soft k=" + shortest(k_n_per_m) + " N/m", [k_n_per_m](Knobs& k) {
                          k.stiffness_n_per_m = k_n_per_m;
                          k.damping_n_s_per_m = 2 * 0.2 * std::sqrt(k_n_per_m * k.world.mass_unit_kg);
                        }});
  }
  for (double r : {0.025, 0.0}) {
    settings.push_back({"cube rounding=" + shortest(r) + " e", [r](Knobs& k) { k.cube_rounding_edges = r; }});
  }
  settings.push_back({"sleeping=on", world([](WorldSettings& s) { s.sleeping = true; })});
  for (double v_d : {1.0, 10.0}) {
    settings.push_back({"sleeping=on sleep_linear=" + shortest(v_d) + " d/s",
                        world([v_d](WorldSettings& s) { s.sleeping = true, s.sleep_linear_m_per_s = v_d * kD; })});
  }
  for (double t : {0.02, 0.5}) {
    settings.push_back({"sleeping=on sleep_time=" + shortest(t) + " s",
                        world([t](WorldSettings& s) { s.sleeping = true, s.sleep_time_s = t; })});
  }

  std::printf("# precision %s, Bullet %d\n", World::bullet_precision(), World::bullet_version());
  std::printf("setting,free_fall,bounce,roll,slide,pocket_d,crystal_drift_d,crystal_overlap_d,column_e,steps,wall_s,wall_ratio\n");
  // The defaults run first and again last: the first run also warms caches and the CPU's
  // clock, so each ratio is to the mean of the two (both are printed).
  settings.push_back({"default (again)", [](Knobs&) {}});
  std::vector<std::string> rows;
  std::vector<double> walls;
  double default_wall_sum = 0;
  int default_runs = 0;
  for (const Setting& setting : settings) {
    const bool is_default = setting.name.rfind("default", 0) == 0;
    if (!only.empty() && setting.name != only && !is_default) continue;
    Knobs s;
    setting.apply(s);
    const auto start = std::chrono::steady_clock::now();
    const Outcome f = free_fall(s), b = bounce(s), r = roll(s), sl = slide(s), p = pocket(s);
    const CrystalOutcome c = crystal(s);
    const Outcome col = column(s);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (is_default) default_wall_sum += wall, ++default_runs;
    const long steps = f.steps + b.steps + r.steps + sl.steps + p.steps + c.drift.steps + col.steps;
    char row[512];
    std::snprintf(row, sizeof row, "%s,%.3g,%.3g,%.3g,%.3g,%.3g,%.3g,%.3g,%.3g,%ld,%.3f", setting.name.c_str(), f.error,
                  b.error, r.error, sl.error, p.error, c.drift.error, c.overlap.error, col.error, steps, wall);
    rows.push_back(row);
    walls.push_back(wall);
    if (isatty(2)) std::fprintf(stderr, "%s\n", row);  // progress, on a terminal only
  }
  const double default_wall = default_wall_sum / default_runs;
  for (size_t i = 0; i < rows.size(); ++i) std::printf("%s,%.3f\n", rows[i].c_str(), walls[i] / default_wall);
  return 0;
}
