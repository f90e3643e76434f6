#include "run/prepare_run.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "feeders/random_drop_feeder.h"
#include "geometry/container_factory.h"
#include "geometry/geometry_error.h"
#include "scenario/validate.h"

namespace packsim {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// Defaults that scale with the particle size d (documented in scenarios/README.md).
void resolve_defaults(ScenarioSpec& s, const Container& c) {
  const double d = particle_size_m(s.particles);
  if (!s.feed.height_m) s.feed.height_m = c.rim_height_m() - d;
  s.solver.sleep_linear_m_per_s = sleep_linear_m_per_s(s);
  s.solver.sleep_angular_rad_per_s = sleep_angular_rad_per_s(s);
  s.stop.rest_speed_m_per_s = rest_speed_m_per_s(s);
  s.solver.freeze = freeze_on(s);
  s.solver.settle_drift_m = settle_drift_m(s);
  s.solver.balance_kick_m_per_s = balance_kick_m_per_s(s);
  s.solver.freeze_distance_m = freeze_distance_m(s);
  s.solver.thaw_distance_m = thaw_distance_m(s);
  s.solver.freeze_margin_m = freeze_margin_m(s);
  s.solver.restitution_threshold_m_per_s = restitution_threshold_m_per_s(s);
  s.stop.time_s = stop_time_s(s);
}

// Densest packings: spheres at pi / sqrt(18) (Kepler's bound, proved by Hales 2005); cubes
// can fill space whole.
constexpr double kDensestSphereFraction = 0.74048048969306104;

// More particles than fit below the rim, at the densest packing there is, is no experiment.
void check_capacity(const ScenarioSpec& s, const Container& c, Diagnostics& diag) {
  const double fraction = s.particles.shape == ParticleShape::Sphere ? kDensestSphereFraction : 1.0;
  const double most = fraction * c.volume_m3() / particle_volume_m3(s.particles);
  if (double(s.particles.count) > most) {
    diag.error(location_of(s, "particles.count"), "particles.count",
               "must be <= " + fmt(std::floor(most)) + ", the particles that fit below the rim at the densest packing (" +
                   fmt(fraction) + " of the container's " + fmt(c.volume_m3()) + " m^3) (got " +
                   std::to_string(s.particles.count) + ")");
  }
}

// A run shorter than one step (validate() refuses one of more than 10^12 steps).
void check_steps(const ScenarioSpec& s, Diagnostics& diag) {
  if (s.stop.time_s.value() < s.solver.timestep_s) {
    diag.error(location_of(s, "stop.time"), "stop.time",
               "must be >= solver.timestep = " + fmt(s.solver.timestep_s) + " s (got " + fmt(s.stop.time_s.value()) + ")");
  }
}

// Shaking wider than the container itself moves the walls through the bed: no experiment.
void check_shaking_fits(const ScenarioSpec& s, const Container& c, Diagnostics& diag) {
  if (!s.vibration.amplitude_m) return;
  const double extent_m = (c.bounds_m().hi - c.bounds_m().lo).maxCoeff();
  if (*s.vibration.amplitude_m > extent_m) {
    diag.error(location_of(s, "vibration.amplitude"), "vibration.amplitude",
               "must be <= " + fmt(extent_m) + " m, the container's largest extent (got " + fmt(*s.vibration.amplitude_m) + ")");
  }
}

// The built container's size, whatever it was built from (a mesh's scale, hull vertices).
void check_container_extent(const Container& c, const ScenarioSpec& s, Diagnostics& diag) {
  const double extent_m = (c.bounds_m().hi - c.bounds_m().lo).maxCoeff();
  if (!(extent_m >= 1e-6 && extent_m <= 1e4)) {
    const char* key = s.container.kind == ContainerKind::Mesh ? "container.scale" : "container.kind";
    diag.error(location_of(s, key), key, "makes a container " + fmt(extent_m) + " m across; it must be 1e-6 ... 1e4 m");
  }
}

void check_feed_fits(const ScenarioSpec& s, const Container& c, Diagnostics& diag) {
  const double br = bounding_radius_m(s.particles);
  const double clearance = br + s.feed.clearance_m;
  const double z = s.feed.height_m.value();
  const std::string size_key = s.particles.shape == ParticleShape::Sphere ? "particles.diameter" : "particles.edge";
  if (z > c.rim_height_m() - br) {
    diag.error(location_of(s, "feed.height"), "feed.height",
               "feed.height must be <= " + fmt(c.rim_height_m() - br) +
                   " m (the rim height minus one particle's bounding radius) (got " + fmt(z) + ")");
    return;
  }
  const double area = c.feed_area_m2(z, clearance);
  if (area <= 0.0) {
    diag.error_sentence(location_of(s, size_key), size_key,
                        size_key + ": a particle of size " + fmt(particle_size_m(s.particles)) +
                            " m does not fit into the container (rim at " + fmt(c.rim_height_m()) +
                            " m, feed height " + fmt(z) + " m)");
    return;
  }
  const int batch = std::min(s.feed.batch, s.particles.count);  // a batch never holds more than there are
  const double needed = batch * kPi * std::pow(br + 0.5 * s.feed.clearance_m, 2);
  if (needed > kMaxFeedCoverage * area) {
    diag.error(location_of(s, "feed.batch"), "feed.batch",
               "feed.batch = " + std::to_string(s.feed.batch) + " particles cover " + fmt(needed) +
                   " m^2, more than " + fmt(kMaxFeedCoverage) + " of the feed cross-section (" +
                   fmt(area) + " m^2 at height " + fmt(z) +
                   " m); use a smaller batch or a larger container");
  }
}

}  // namespace

PreparedRun prepare_run(ScenarioSpec spec) {
  Diagnostics diag;
  validate(spec, diag);
  if (!diag.empty()) throw InputError{diag};

  const std::string dir = std::filesystem::path(spec.source_file).parent_path().string();
  std::optional<Container> container;
  try {
    container = build_container(spec.container, dir);
  } catch (const GeometryError& e) {
    diag.error_sentence(location_of(spec, e.key), e.key, e.key + ": " + e.what());
    throw InputError{diag};
  }
  resolve_defaults(spec, *container);
  check_feed_fits(spec, *container, diag);
  if (diag.empty()) check_capacity(spec, *container, diag);  // a particle that does not fit says so first
  check_shaking_fits(spec, *container, diag);
  check_steps(spec, diag);
  check_container_extent(*container, spec, diag);
  if (!diag.empty()) throw InputError{diag};
  return PreparedRun{std::move(spec), std::move(*container)};
}

}  // namespace packsim
