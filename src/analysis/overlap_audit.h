// The overlap and escape audit of a packing: the deepest sphere-sphere and particle-wall
// overlaps as fractions of the particle size d, and the particles outside the container.
#pragma once

#include <vector>

#include "geometry/container.h"
#include "io/snapshot.h"

namespace packsim {

struct OverlapAudit {
  double max_overlap_d = 0;       // max over sphere pairs of (r_i + r_j - distance) / d, >= 0
  double max_wall_overlap_d = 0;  // max over particles of penetration into a wall / d, >= 0
  int escaped = 0;                // particles whose centre is outside the cavity or above the rim
  std::vector<bool> escaped_flags;
  // Particles touching a wall: closest surface point within touch_tolerance_d * d of a wall.
  std::vector<bool> touching_wall;
};

// Cubes: wall overlap from their (rounded) corners; cube-cube overlap is not measured
// (max_overlap_d stays 0 for cubes; documented).
OverlapAudit audit_overlaps(const Snapshot& packing, const Container& container, double d_m,
                            double touch_tolerance_d = 0.05);

}  // namespace packsim
