// What a run will cost, told before it starts (packsim validate): the most steps it can take
// and a wall-time range from per-step costs measured on the project's 2-core machine.
#pragma once

#include <cstdint>
#include <string>

#include "run/prepare_run.h"

namespace packsim {

struct CostEstimate {
  std::int64_t max_steps = 0;  // stop.time / solver.timestep: idle skipping only lowers it
  double wall_low_s = 0, wall_high_s = 0;
  // The middle of the range (geometric mean): what "likely" means in the warning.
  double likely_wall_s() const;
};

CostEstimate estimate_cost(const PreparedRun& run);

// "12 s", "3.5 min", "2.1 h".
std::string duration_text(double seconds);

}  // namespace packsim
