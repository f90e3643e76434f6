#include "run/cost_estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace packsim {

namespace {

// Wall time of one step: a fixed part and a part per dynamic body (one core of the 2-core
// machine of docs/performance.md, from four runs' summaries: the default scenario at 300
// spheres with and without freezing, the flagship cut to 1 500 spheres, a shaken run of 200).
// The model is within 2x of each; the range below widens it by 2 each way.
constexpr double kStepCostS = 20e-6;
constexpr double kBodyStepCostS = 3e-6;
constexpr double kSpread = 2;
// Dynamic bodies per step: a frozen bed leaves the few that are landing or rolling (5 ... 15
// measured); without freezing, or while the walls shake, a quarter of the bed to all of it.
constexpr double kFrozenBedLow = 5, kFrozenBedHigh = 15;

}  // namespace

double CostEstimate::likely_wall_s() const { return std::sqrt(wall_low_s * wall_high_s); }

CostEstimate estimate_cost(const PreparedRun& run) {
  const ScenarioSpec& s = run.spec;
  CostEstimate e;
  e.max_steps = std::int64_t(std::ceil(s.stop.time_s.value() / s.solver.timestep_s));
  const double steps = double(e.max_steps) * s.solver.substeps;  // each substep costs a step
  const bool frozen_bed = freeze_on(s) && !s.vibration.amplitude_m;
  const double n = s.particles.count;
  const double bodies_low = frozen_bed ? std::min(n, kFrozenBedLow) : n / 4;
  const double bodies_high = frozen_bed ? std::min(n, kFrozenBedHigh) : n;
  e.wall_low_s = steps * (kStepCostS + kBodyStepCostS * bodies_low) / kSpread;
  e.wall_high_s = steps * (kStepCostS + kBodyStepCostS * bodies_high) * kSpread;
  return e;
}

std::string duration_text(double seconds) {
  char text[32];
  if (seconds < 90) std::snprintf(text, sizeof text, "%.2g s", seconds);
  else if (seconds < 5400) std::snprintf(text, sizeof text, "%.2g min", seconds / 60);
  else std::snprintf(text, sizeof text, "%.2g h", seconds / 3600);
  return text;
}

}  // namespace packsim
