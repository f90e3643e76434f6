// Every range and consistency check on a ScenarioSpec that needs no geometry. Messages name
// the key, the bound with its unit (from the schema), and the value found:
//   particles.diameter must be > 0 m (got -0.005)
// Comparisons are written so that NaN fails them, and infinities are rejected too, so a
// spec built in code gets the same protection as one read from a file.
#include "scenario/validate.h"

#include <cmath>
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
  c.at_least("solver.balance_kick", s.balance_kick_m_per_s, 0);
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
  if (const auto& drift = spec.solver.settle_drift_m; drift && *drift > 0) {
    const double most_m = thaw_distance_m(spec) - particle_size_m(spec.particles);
    if (!(*drift < most_m)) {
      c.fail("solver.settle_drift", "must be < solver.thaw_distance - 1 particle size = " + shortest_number(most_m) + " m", *drift);
    }
  }
  check_stop(c, spec.stop);
  c.at_least("output.trajectory_interval", spec.output.trajectory_interval_s, 0);
  c.greater("output.timeseries_interval", spec.output.timeseries_interval_s, 0);
  c.at_least("output.checkpoint_every", spec.output.checkpoint_every, 0);
  c.at_least("output.alignment_every", spec.output.alignment_every, 0);
  c.at_least("output.checkpoint_interval", spec.output.checkpoint_interval_s, 0);
  check_render(c, spec.render);
  check_vibration(c, spec.vibration);
}

}  // namespace packsim
