// Every range and consistency check on a ScenarioSpec that needs no geometry. Messages name
// the key, the bound with its unit (from the schema), and the value found:
//   particles.diameter must be > 0 m (got -0.005)
// Comparisons are written so that NaN fails them, and infinities are rejected too, so a
// spec built in code gets the same protection as one read from a file.
#include "scenario/validate.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>

#include "geometry/container_factory.h"
#include "scenario/number_format.h"
#include "scenario/scenario_schema.h"

namespace packsim {

SourceLoc location_of(const ScenarioSpec& spec, const std::string& key) {
  const auto it = spec.locations.find(key);
  if (it != spec.locations.end()) return it->second;
  return SourceLoc{spec.source_file, 0, 0, ""};
}

namespace {

class Checker {
 public:
  Checker(const ScenarioSpec& spec, Diagnostics& diag) : spec_(spec), diag_(diag) {}

  void greater(const std::string& key, double x, double bound) {
    if (!(std::isfinite(x) && x > bound)) fail(key, "must be > " + with_unit(key, bound), x);
  }
  void at_least(const std::string& key, double x, double bound) {
    if (!(std::isfinite(x) && x >= bound)) fail(key, "must be >= " + with_unit(key, bound), x);
  }
  void within(const std::string& key, double x, double lo, double hi) {
    if (!(x >= lo && x <= hi)) {
      fail(key, "must be in [" + shortest_number(lo) + ", " + shortest_number(hi) + "]" + unit_suffix(key),
           x);
    }
  }
  void within_count(const std::string& key, long long x, long long lo, long long hi) {
    if (!(x >= lo && x <= hi)) {
      fail_at(key, key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " + std::to_string(x) + ")");
    }
  }
  void optional_greater(const std::string& key, const std::optional<double>& x, double bound) {
    if (x) greater(key, *x, bound);
  }
  void optional_at_least(const std::string& key, const std::optional<double>& x, double bound) {
    if (x) at_least(key, *x, bound);
  }

  void fail(const std::string& key, const std::string& expected, double got) {
    fail_at(key, key, expected + " (got " + shortest_number(got) + ")");
  }
  // An error on `key`, shown where `key` was written, else where `fallback` was (the
  // missing half of a pair points at the half that is there).
  void fail_at(const std::string& key, const std::string& fallback, const std::string& message) {
    const bool written = spec_.locations.count(key) != 0;
    diag_.error(location_of(spec_, written ? key : fallback), key, message);
  }

 private:
  static std::string unit_suffix(const std::string& key) {
    const std::string unit = schema::unit_of_key(key);
    return unit.empty() ? "" : " " + unit;
  }
  static std::string with_unit(const std::string& key, double bound) {
    return shortest_number(bound) + unit_suffix(key);
  }

  const ScenarioSpec& spec_;
  Diagnostics& diag_;
};

// Sliding and rolling friction >= 0 and restitution in [0, 1], for walls and materials.
template <class M>
void check_surface(Checker& c, const std::string& prefix, const M& m) {
  c.at_least(prefix + "friction", m.friction, 0);
  c.at_least(prefix + "rolling_friction", m.rolling_friction, 0);
  c.within(prefix + "restitution", m.restitution, 0, 1);
}

void check_container(Checker& c, const ContainerSpec& s) {
  switch (s.kind) {
    case ContainerKind::Box: {
      const auto& v = s.size_m;
      bool ok = true;
      for (double x : v) ok = ok && std::isfinite(x) && x > 0;
      if (!ok) {
        c.fail_at("container.size", "container.kind",
                  "must have all 3 components > 0 m (got [" + shortest_number(v[0]) + ", " +
                      shortest_number(v[1]) + ", " + shortest_number(v[2]) + "])");
      }
      break;
    }
    case ContainerKind::Cylinder:
      c.greater("container.radius", s.radius_m, 0);
      c.greater("container.height", s.height_m, 0);
      c.at_least("container.sides", s.sides, 8);
      // Only with a valid radius and height, which the bound is a function of.
      if (std::isfinite(s.radius_m) && s.radius_m > 0 && std::isfinite(s.height_m) && s.height_m > 0) {
        const int most = max_cylinder_sides(s.radius_m, s.height_m);
        if (s.sides > most) {
          c.fail_at("container.sides", "container.kind",
                    "must be <= " + std::to_string(most) + " for radius " + shortest_number(s.radius_m) +
                        " m and height " + shortest_number(s.height_m) +
                        " m: with more, neighbouring sides come within 1e-9 of the container's size "
                        "of one plane, which the hull merges, and the prism matches the cylinder "
                        "closer than that (got " + std::to_string(s.sides) + ")");
        }
      }
      break;
    case ContainerKind::Hull:
      if (s.vertices_m.size() < 4) {
        c.fail_at("container.vertices", "container.kind",
                  "must have at least 4 points to enclose a volume (got " +
                      std::to_string(s.vertices_m.size()) + ")");
      }
      break;
    case ContainerKind::Mesh:
      if (s.file.empty()) {
        c.fail_at("container.file", "container.kind",
                  "must name a mesh file when container.kind = \"mesh\" (got nothing)");
      }
      c.greater("container.scale", s.scale, 0);
      break;
    default:  // tetra1..5, corner
      c.greater("container.edge", s.edge_m, 0);
  }
  check_surface(c, "container.", s.wall);
}

void check_particles(Checker& c, const ParticlesSpec& p) {
  c.at_least("particles.count", p.count, 1);
  if (p.shape == ParticleShape::Sphere) {
    c.greater("particles.diameter", p.diameter_m, 0);
    return;
  }
  c.greater("particles.edge", p.edge_m, 0);
  c.at_least("particles.rounding", p.rounding_m, 0);
  // A rounding radius of edge/2 already turns the cube into a sphere; beyond it there is
  // no cube left.
  if (p.rounding_m >= 0 && std::isfinite(p.edge_m) && p.edge_m > 0 && !(p.rounding_m < p.edge_m / 2)) {
    c.fail("particles.rounding",
           "must be < particles.edge / 2 = " + shortest_number(p.edge_m / 2) + " m", p.rounding_m);
  }
}

void check_materials(Checker& c, const std::vector<MaterialSpec>& materials) {
  if (materials.empty()) {
    c.fail_at("materials", "materials",
              "must define at least one material, e.g. [materials.glass] (got none)");
  }
  std::set<std::string> names;
  for (const MaterialSpec& m : materials) {
    const std::string p = "materials." + m.name + ".";
    if (!names.insert(m.name).second) c.fail_at("materials." + m.name, "materials", "is defined twice");
    c.greater(p + "density", m.density_kg_per_m3, 0);
    check_surface(c, p, m);
    c.optional_greater(p + "stiffness", m.stiffness_n_per_m, 0);
    c.optional_at_least(p + "damping", m.damping_n_s_per_m, 0);
    // A soft contact is a spring and a damper: one without the other is incomplete.
    if (m.stiffness_n_per_m && !m.damping_n_s_per_m)
      c.fail_at(p + "damping", p + "stiffness",
                "must be given in N s/m together with " + p + "stiffness (got nothing)");
    if (m.damping_n_s_per_m && !m.stiffness_n_per_m)
      c.fail_at(p + "stiffness", p + "damping",
                "must be given in N/m together with " + p + "damping (got nothing)");
    c.greater(p + "fraction", m.fraction, 0);
  }
}

void check_feed(Checker& c, const FeedSpec& f) {
  c.at_least("feed.batch", f.batch, 1);
  c.greater("feed.interval", f.interval_s, 0);
  c.optional_greater("feed.height", f.height_m, 0);
  c.optional_greater("feed.above_bed", f.above_bed_m, 0);
  c.at_least("feed.clearance", f.clearance_m, 0);
  c.at_least("feed.speed", f.speed_m_per_s, 0);
  c.at_least("feed.spin", f.spin_rad_per_s, 0);
}

void check_solver(Checker& c, const SolverSpec& s) {
  c.greater("solver.timestep", s.timestep_s, 0);
  c.at_least("solver.substeps", s.substeps, 1);
  c.at_least("solver.iterations", s.iterations, 1);
  c.optional_greater("solver.sleep_linear", s.sleep_linear_m_per_s, 0);
  c.optional_greater("solver.sleep_angular", s.sleep_angular_rad_per_s, 0);
  c.optional_greater("solver.freeze_distance", s.freeze_distance_m, 0);
  c.optional_greater("solver.thaw_distance", s.thaw_distance_m, 0);
  c.optional_at_least("solver.settle_drift", s.settle_drift_m, 0);
  c.greater("solver.freeze_interval", s.freeze_interval_s, 0);
  c.at_least("solver.balance_hold", s.balance_hold_s, 0);
  c.optional_at_least("solver.balance_kick", s.balance_kick_m_per_s, 0);
  if (s.freeze_margin_m && !std::isfinite(*s.freeze_margin_m)) c.fail("solver.freeze_margin", "must be a finite number", *s.freeze_margin_m);
  c.greater("solver.sleep_time", s.sleep_time_s, 0);
  if (!(s.erp > 0 && s.erp <= 1)) c.fail("solver.erp", "must be in (0, 1]", s.erp);
  c.at_least("solver.cfm", s.cfm, 0);
  c.optional_at_least("solver.restitution_threshold", s.restitution_threshold_m_per_s, 0);
}

void check_stop(Checker& c, const StopSpec& s) {
  c.optional_greater("stop.time", s.time_s, 0);
  if (s.when == StopWhen::Time && !s.time_s)
    c.fail_at("stop.time", "stop.when", "must be given in s when stop.when = \"time\" (got nothing)");
  c.optional_greater("stop.rest_speed", s.rest_speed_m_per_s, 0);
  c.at_least("stop.rest_time", s.rest_time_s, 0);
}

// Numbers only: the view and color_by words are checked by the renderer's own parsers
// (render/frame_recorder.cpp) when the run is prepared, before anything is written.
void check_render(Checker& c, const RenderSpec& r) {
  c.optional_greater("render.interval", r.interval_s, 0);
  c.within("render.width", r.width_px, 16, 8192);
  c.within("render.height", r.height_px, 16, 8192);
  c.within("render.supersample", r.supersample, 1, 4);
  c.greater("render.fps", r.fps, 0);
}

void check_vibration(Checker& c, const VibrationSpec& v) {
  if (!v.amplitude_m) return;
  c.optional_greater("vibration.amplitude", v.amplitude_m, 0);
  c.greater("vibration.frequency", v.frequency_hz, 0);
  c.at_least("vibration.start", v.start_s, 0);
  c.optional_greater("vibration.stop", v.stop_s, v.start_s);
  const double length = std::sqrt(v.direction[0] * v.direction[0] + v.direction[1] * v.direction[1] +
                                  v.direction[2] * v.direction[2]);
  if (!(length > 0) || !std::isfinite(length)) {
    c.fail_at("vibration.direction", "vibration.direction", "must be a non-zero vector [x, y, z] (got a zero one)");
  }
}

// Settings that are well formed but describe no physics the solver can follow, each with
// its reason (scenarios/README.md, "Settings that mean nothing"). Each rule skips values the
// range checks above already refuse, so a problem is reported once.
namespace sense {

// A time step must resolve a particle's fall through its own size, the quickest motion every
// scene with gravity has: at most a quarter of that time (the default 1 ms is 1/32 of it for
// 5 mm spheres). Step by step a body then moves at most a small fraction of its size.
constexpr double kStepsPerOwnFall = 4;
// A shaken wall follows A sin(2 pi f t) in steps: 10 per period keep the velocity the contacts
// see within 2 % of the true one (central difference, (2 pi / n)^2 / 24).
constexpr double kStepsPerShakingPeriod = 10;
// Magnitudes beyond which a value is a typo rather than an experiment.
constexpr double kMaxGravityMPerS2 = 1e4;         // 1000 g, beyond any geotechnical centrifuge
constexpr double kMinDensityKgPerM3 = 1;          // about air; expanded polystyrene is 15
constexpr double kMaxDensityKgPerM3 = 1e5;        // osmium, the densest element, is 22 590
constexpr double kMinParticleSizeM = 1e-6;        // 1 um: below it grains cohere (van der Waals)
constexpr double kMaxParticleSizeM = 10;          // boulders
constexpr double kMaxFeedSpeedMPerS = 100;
constexpr double kMaxFeedSpinRadPerS = 1e4;
constexpr double kMinContainerSizeM = 1e-6;       // container lengths, as the particles'
constexpr double kMaxContainerSizeM = 1e4;        // 10 km: past it float Bullet cannot place a sphere
constexpr int kMaxIterations = 10000;             // the accuracy study finds no gain past 50
constexpr double kMaxFriction = 10;               // no real pair of surfaces grips 10 times its load
constexpr double kMaxRollingFriction = 1;         // rolling torque beyond the normal force times radius
constexpr double kMaxCfm = 1;                     // Bullet's constraint softness; 1e-3 is already soft
constexpr double kMaxFraction = 1e6;              // feed fractions are relative: their sum must stay finite
constexpr double kMaxMeshScale = 1e6, kMinMeshScale = 1e-6;  // km from mm, um from m
// A step moves a thrown particle or a shaken wall at most a quarter of a particle size.
constexpr double kMaxSizesPerStep = 0.25;
constexpr int kMaxSubsteps = 1000;
// Steps of one run: at the fastest step measured (20 us, run/cost_estimate.cpp) 10^12 take
// 230 days of a core; the count stays far from int64's 9.2e18, which the step counters use.
constexpr double kMaxSteps = 1e12;
// Counts are held in int: far below 2^31, so that batch arithmetic cannot overflow; 10^8
// particles would also take some 100 GiB.
constexpr int kMaxParticleCount = 100000000;

// A derived bound, to three figures: the message says what to aim for, not a digit string.
std::string approx(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

template <class M>
void check_surface_magnitudes(Checker& c, const std::string& prefix, const M& m) {
  if (std::isfinite(m.friction) && m.friction > kMaxFriction) c.within(prefix + "friction", m.friction, 0, kMaxFriction);
  if (std::isfinite(m.rolling_friction) && m.rolling_friction > kMaxRollingFriction) {
    c.within(prefix + "rolling_friction", m.rolling_friction, 0, kMaxRollingFriction);
  }
}

// A soft contact (a spring k and a damper c on a particle of mass m) must hold the particle
// up: its own weight sinks it by at most a tenth of its size (m g / k). Bullet applies the
// spring implicitly (as ERP and CFM), so a period shorter than a step is stable and only makes
// the contact rigid; a stiffness past kMaxStiffnessNPerM (a hundred times a steel ball's) and
// a damping ratio c / (2 sqrt(m k)) past 10 (a dashpot that never springs back) are typos.
constexpr double kMaxStiffnessNPerM = 1e10;
void check_soft_contact(Checker& c, const std::string& prefix, const MaterialSpec& m, const ScenarioSpec& s) {
  if (!m.stiffness_n_per_m || !m.damping_n_s_per_m) return;
  const double k = *m.stiffness_n_per_m, damping = *m.damping_n_s_per_m, size_m = particle_size_m(s.particles);
  const double volume_m3 = s.particles.shape == ParticleShape::Sphere ? 0.5235987755982988 * size_m * size_m * size_m
                                                                       : size_m * size_m * size_m;
  const double mass_kg = m.density_kg_per_m3 * volume_m3;
  if (!(std::isfinite(k) && k > 0 && std::isfinite(mass_kg) && mass_kg > 0)) return;
  if (k > kMaxStiffnessNPerM) {
    c.within(prefix + "stiffness", k, 0, kMaxStiffnessNPerM);
  } else if (s.gravity_m_per_s2 > 0 && mass_kg * s.gravity_m_per_s2 / k > 0.1 * size_m) {
    c.fail(prefix + "stiffness",
           "must be >= " + approx(mass_kg * s.gravity_m_per_s2 / (0.1 * size_m)) +
               " N/m: a particle's weight must not sink it into its support by more than a tenth of its size",
           k);
  }
  if (std::isfinite(damping) && damping > 20 * std::sqrt(mass_kg * k)) {
    c.fail(prefix + "damping", "must be <= " + approx(20 * std::sqrt(mass_kg * k)) + " N s/m, 10 times critical damping", damping);
  }
}

// Container lengths in metres that a run can hold (the range checks above refuse <= 0).
void check_container_sizes(Checker& c, const ContainerSpec& k) {
  auto length = [&](const std::string& key, double x) {
    if (std::isfinite(x) && x > 0 && !(x >= kMinContainerSizeM && x <= kMaxContainerSizeM)) {
      c.within(key, x, kMinContainerSizeM, kMaxContainerSizeM);
    }
  };
  switch (k.kind) {
    case ContainerKind::Box:
      for (double x : k.size_m) {
        if (std::isfinite(x) && x > 0 && !(x >= kMinContainerSizeM && x <= kMaxContainerSizeM)) {
          c.fail_at("container.size", "container.kind",
                    "must have all 3 components in [" + shortest_number(kMinContainerSizeM) + ", " +
                        shortest_number(kMaxContainerSizeM) + "] m (got " + shortest_number(x) + ")");
          break;
        }
      }
      break;
    case ContainerKind::Cylinder:
      length("container.radius", k.radius_m);
      length("container.height", k.height_m);
      break;
    case ContainerKind::Hull:
      for (const auto& v : k.vertices_m) {
        for (double x : v) {
          if (!(std::abs(x) <= kMaxContainerSizeM)) {
            c.fail_at("container.vertices", "container.kind",
                      "must have coordinates within +-" + shortest_number(kMaxContainerSizeM) + " m (got " +
                          shortest_number(x) + ")");
            return;
          }
        }
      }
      break;
    case ContainerKind::Mesh:
      break;  // its size is known once the file is read
    default:
      length("container.edge", k.edge_m);
  }
}

void check(Checker& c, const ScenarioSpec& s) {
  const double dt = s.solver.timestep_s;
  const bool dt_ok = std::isfinite(dt) && dt > 0;
  const double size_m = particle_size_m(s.particles);
  const bool size_ok = std::isfinite(size_m) && size_m > 0;
  const double g = s.gravity_m_per_s2;

  if (std::isfinite(g) && g > kMaxGravityMPerS2) c.fail("gravity", "must be <= " + shortest_number(kMaxGravityMPerS2) + " m/s^2 (1000 g)", g);
  if (size_ok && !(size_m >= kMinParticleSizeM && size_m <= kMaxParticleSizeM)) {
    const std::string key = s.particles.shape == ParticleShape::Sphere ? "particles.diameter" : "particles.edge";
    c.within(key, size_m, kMinParticleSizeM, kMaxParticleSizeM);
  }
  for (const MaterialSpec& m : s.materials) {
    const std::string p = "materials." + m.name + ".";
    const double rho = m.density_kg_per_m3;
    if (std::isfinite(rho) && rho > 0 && !(rho >= kMinDensityKgPerM3 && rho <= kMaxDensityKgPerM3)) {
      c.within(p + "density", rho, kMinDensityKgPerM3, kMaxDensityKgPerM3);
    }
    check_surface_magnitudes(c, p, m);
    if (std::isfinite(m.fraction) && m.fraction > kMaxFraction) c.within(p + "fraction", m.fraction, 0, kMaxFraction);
    check_soft_contact(c, p, m, s);
  }
  check_surface_magnitudes(c, "container.", s.container.wall);
  if (s.solver.cfm > kMaxCfm && std::isfinite(s.solver.cfm)) c.within("solver.cfm", s.solver.cfm, 0, kMaxCfm);
  if (s.container.kind == ContainerKind::Mesh && std::isfinite(s.container.scale) && s.container.scale > 0 &&
      !(s.container.scale >= kMinMeshScale && s.container.scale <= kMaxMeshScale)) {
    c.within("container.scale", s.container.scale, kMinMeshScale, kMaxMeshScale);
  }
  if (s.container.file.find('\0') != std::string::npos) {
    c.fail_at("container.file", "container.file", "must be a file name without NUL characters");
  }
  check_container_sizes(c, s.container);
  if (s.particles.count > kMaxParticleCount) c.within_count("particles.count", s.particles.count, 1, kMaxParticleCount);
  if (s.feed.batch > kMaxParticleCount) c.within_count("feed.batch", s.feed.batch, 1, kMaxParticleCount);
  if (s.feed.speed_m_per_s > kMaxFeedSpeedMPerS) c.within("feed.speed", s.feed.speed_m_per_s, 0, kMaxFeedSpeedMPerS);
  if (s.feed.spin_rad_per_s > kMaxFeedSpinRadPerS) c.within("feed.spin", s.feed.spin_rad_per_s, 0, kMaxFeedSpinRadPerS);
  if (s.solver.iterations > kMaxIterations) c.within_count("solver.iterations", s.solver.iterations, 1, kMaxIterations);
  if (s.solver.substeps > kMaxSubsteps) c.within_count("solver.substeps", s.solver.substeps, 1, kMaxSubsteps);
  // The renderer draws width x supersample pixels a side, up to OpenGL's texture limit.
  const int render_limit_px = 16384;
  for (const auto& [key, px] : {std::pair<const char*, int>{"render.width", s.render.width_px}, {"render.height", s.render.height_px}}) {
    if (s.render.supersample >= 1 && s.render.supersample <= 4 && px * s.render.supersample > render_limit_px) {
      c.fail(key, "times render.supersample (" + std::to_string(s.render.supersample) + ") must be <= " +
                      std::to_string(render_limit_px) + " px, the largest image the renderer can draw", px);
    }
  }
  if (!dt_ok) return;

  // The time step against the motion it must resolve.
  if (size_ok && std::isfinite(g) && g > 0 && g <= kMaxGravityMPerS2) {
    const double own_fall_s = std::sqrt(2 * size_m / g);
    if (dt > own_fall_s / kStepsPerOwnFall) {
      c.fail("solver.timestep",
             "must be <= " + approx(own_fall_s / kStepsPerOwnFall) + " s, a quarter of the " +
                 approx(own_fall_s) + " s a particle takes to fall its own size (" + shortest_number(size_m) +
                 " m at " + shortest_number(g) + " m/s^2), or the steps do not resolve the motion",
             dt);
    }
  }
  if (size_ok) {
    const double throw_m_per_s = s.feed.speed_m_per_s + s.feed.spin_rad_per_s * size_m / 2;
    const bool throw_in_range = s.feed.speed_m_per_s <= kMaxFeedSpeedMPerS && s.feed.spin_rad_per_s <= kMaxFeedSpinRadPerS;
    if (throw_in_range && std::isfinite(throw_m_per_s) && throw_m_per_s * dt > kMaxSizesPerStep * size_m) {
      c.fail("feed.speed",
             "must be <= " + approx(kMaxSizesPerStep * size_m / dt) + " m/s (with feed.spin's rim speed): a step of " +
                 shortest_number(dt) + " s must not move a thrown particle more than a quarter of its size",
             s.feed.speed_m_per_s);
    }
    if (s.vibration.amplitude_m && std::isfinite(*s.vibration.amplitude_m)) {
      const double wall_m_per_s = 6.283185307179586 * s.vibration.frequency_hz * *s.vibration.amplitude_m;
      if (std::isfinite(wall_m_per_s) && wall_m_per_s * dt > kMaxSizesPerStep * size_m) {
        c.fail("vibration.amplitude",
               "must be <= " + approx(kMaxSizesPerStep * size_m / (dt * 6.283185307179586 * s.vibration.frequency_hz)) +
                   " m: the shaken walls' peak speed 2 pi f A must move them at most a quarter of a particle size a step",
               *s.vibration.amplitude_m);
      }
    }
  }
  // The run's length, stop.time as prepare_run resolves it (30 s after the last batch when
  // unset), in steps. Unset, a huge feed.interval is what is wrong.
  const bool counts_ok = s.particles.count >= 1 && s.feed.batch >= 1 && s.particles.count <= kMaxParticleCount &&
                         s.feed.batch <= kMaxParticleCount;
  const bool end_ok = s.stop.time_s ? std::isfinite(*s.stop.time_s) && *s.stop.time_s > 0
                                    : counts_ok && std::isfinite(s.feed.interval_s) && s.feed.interval_s > 0;
  if (end_ok && !(stop_time_s(s) / dt <= kMaxSteps)) {
    // To three figures, as a user writes it ("1e9", not "1e+09").
    const double most_s = std::strtod(approx(kMaxSteps * dt).c_str(), nullptr);
    const std::string most = "must be <= " + shortest_number(most_s) + " s, " + shortest_number(kMaxSteps) +
                             " steps of solver.timestep = " + shortest_number(dt) + " s";
    if (s.stop.time_s) {
      c.fail("stop.time", most, *s.stop.time_s);
    } else {
      // Shown at the step when it was given, else at the feed interval that makes the run long.
      c.fail_at("stop.time", s.locations.count("solver.timestep") ? "solver.timestep" : "feed.interval",
                most + " (got " + shortest_number(stop_time_s(s)) +
                    " s, what it resolves to when unset: 30 s after the last batch, fed every feed.interval)");
    }
  }
  if (std::isfinite(s.feed.interval_s) && s.feed.interval_s > 0 && dt > s.feed.interval_s) {
    c.fail("solver.timestep", "must be <= feed.interval = " + shortest_number(s.feed.interval_s) + " s, or batches are fed between steps", dt);
  }
  if (s.vibration.amplitude_m && std::isfinite(s.vibration.frequency_hz) && s.vibration.frequency_hz > 0) {
    const double steps = 1 / (s.vibration.frequency_hz * dt);
    if (steps < kStepsPerShakingPeriod) {
      c.fail("vibration.frequency",
             "must be <= " + approx(1 / (kStepsPerShakingPeriod * dt)) + " Hz: one period must span at least " +
                 shortest_number(kStepsPerShakingPeriod) + " steps of solver.timestep = " + shortest_number(dt) +
                 " s (it spans " + approx(steps) + ")",
             s.vibration.frequency_hz);
    }
  }
  // Outputs sampled faster than the state changes: one row or frame per step at most.
  const std::pair<const char*, double> intervals[] = {{"output.timeseries_interval", s.output.timeseries_interval_s},
                                                      {"output.trajectory_interval", s.output.trajectory_interval_s},
                                                      {"render.interval", s.render.interval_s.value_or(0)}};
  for (const auto& [key, interval_s] : intervals) {
    if (std::isfinite(interval_s) && interval_s > 0 && interval_s < dt) {
      c.fail(key, "must be >= solver.timestep = " + shortest_number(dt) + " s: the state changes once a step", interval_s);
    }
  }
}

}  // namespace sense

}  // namespace

void validate(const ScenarioSpec& spec, Diagnostics& diag) {
  Checker c(spec, diag);
  // Resolved scenarios write the seed back as a TOML integer, which is signed 64-bit.
  if (spec.seed > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
    c.fail_at("seed", "seed", "must be <= 9223372036854775807 (got " + std::to_string(spec.seed) + ")");
  // Gravity pulls along -z; a negative value would lift the bed out of the container.
  c.at_least("gravity", spec.gravity_m_per_s2, 0);
  check_container(c, spec.container);
  check_particles(c, spec.particles);
  check_materials(c, spec.materials);
  check_feed(c, spec.feed);
  check_solver(c, spec.solver);
  // A body thaws its frozen neighbours as it leaves its settling ball (run/freezer.h): to
  // reach all it could touch before it leaves the next one, the ball must fit in the margin
  // the thaw distance keeps beyond touching.
  if (const double drift_m = settle_drift_m(spec); drift_m > 0) {
    const double most_m = thaw_distance_m(spec) - particle_size_m(spec.particles);
    if (!(drift_m < most_m)) {
      c.fail("solver.settle_drift", "must be < solver.thaw_distance - 1 particle size = " + shortest_number(most_m) + " m", drift_m);
    }
  }
  check_stop(c, spec.stop);
  c.at_least("output.trajectory_interval", spec.output.trajectory_interval_s, 0);
  c.at_least("output.trajectory_start", spec.output.trajectory_start_s, 0);
  c.greater("output.timeseries_interval", spec.output.timeseries_interval_s, 0);
  c.at_least("output.checkpoint_every", spec.output.checkpoint_every, 0);
  c.at_least("output.alignment_every", spec.output.alignment_every, 0);
  c.at_least("output.checkpoint_interval", spec.output.checkpoint_interval_s, 0);
  check_render(c, spec.render);
  check_vibration(c, spec.vibration);
  sense::check(c, spec);
}

}  // namespace packsim
