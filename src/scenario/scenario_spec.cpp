#include "scenario/scenario_spec.h"

#include <algorithm>

namespace packsim {

double particle_size_m(const ParticlesSpec& p) {
  return p.shape == ParticleShape::Sphere ? p.diameter_m : p.edge_m;
}

// Speeds scale with the particle so the same scenario works at any size (scenarios/README.md).
double default_sleep_linear_m_per_s(const ParticlesSpec& p) { return 3.0 * particle_size_m(p); }
double default_rest_speed_m_per_s(const ParticlesSpec& p) { return 1.0 * particle_size_m(p); }

double sleep_linear_m_per_s(const ScenarioSpec& s) {
  return s.solver.sleep_linear_m_per_s.value_or(default_sleep_linear_m_per_s(s.particles));
}
double sleep_angular_rad_per_s(const ScenarioSpec& s) {
  return s.solver.sleep_angular_rad_per_s.value_or(kDefaultSleepAngularRadPerS);
}
double restitution_threshold_m_per_s(const ScenarioSpec& s) {
  return s.solver.restitution_threshold_m_per_s.value_or(kDefaultRestitutionThresholdSizesPerS * particle_size_m(s.particles));
}

double stop_time_s(const ScenarioSpec& s) {
  if (s.stop.time_s) return *s.stop.time_s;
  // count and batch are 1 ... 10^8 once validated; in 64 bits, so no spec overflows here.
  const long long batch = std::max(1, s.feed.batch);
  const long long batches = (static_cast<long long>(s.particles.count) + batch - 1) / batch;
  return static_cast<double>(batches - 1) * s.feed.interval_s + kDefaultStopAfterFeedS;
}
double rest_speed_m_per_s(const ScenarioSpec& s) {
  return s.stop.rest_speed_m_per_s.value_or(default_rest_speed_m_per_s(s.particles));
}
double freeze_distance_m(const ScenarioSpec& s) {
  return s.solver.freeze_distance_m.value_or(kDefaultFreezeDistanceSizes * particle_size_m(s.particles));
}
double freeze_margin_m(const ScenarioSpec& s) {
  return s.solver.freeze_margin_m.value_or(kDefaultFreezeMarginSizes * particle_size_m(s.particles));
}
bool freeze_on(const ScenarioSpec& s) { return s.solver.freeze.value_or(s.particles.shape == ParticleShape::Sphere); }
double settle_drift_m(const ScenarioSpec& s) { return s.solver.settle_drift_m.value_or(0.0); }
double balance_kick_m_per_s(const ScenarioSpec& s) {
  return s.solver.balance_kick_m_per_s.value_or(kDefaultBalanceKickSizesPerS * particle_size_m(s.particles));
}
double thaw_distance_m(const ScenarioSpec& s) {
  return s.solver.thaw_distance_m.value_or(kDefaultThawDistanceSizes * particle_size_m(s.particles));
}

const char* to_string(ContainerKind k) {
  switch (k) {
    case ContainerKind::Tetra1: return "tetra1";
    case ContainerKind::Tetra2: return "tetra2";
    case ContainerKind::Tetra3: return "tetra3";
    case ContainerKind::Tetra4: return "tetra4";
    case ContainerKind::Tetra5: return "tetra5";
    case ContainerKind::Corner: return "corner";
    case ContainerKind::Box: return "box";
    case ContainerKind::Cylinder: return "cylinder";
    case ContainerKind::Hull: return "hull";
    case ContainerKind::Mesh: return "mesh";
  }
  return "?";
}

const char* to_string(ParticleShape s) { return s == ParticleShape::Sphere ? "sphere" : "cube"; }
const char* to_string(Precision p) { return p == Precision::Float ? "float" : "double"; }
const char* to_string(StopWhen w) { return w == StopWhen::Settled ? "settled" : "time"; }

}  // namespace packsim
