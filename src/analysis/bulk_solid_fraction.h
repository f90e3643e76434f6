// Bulk solid fraction: the share of a measurement box filled by particles, the number the
// random-packing literature quotes (spheres ~0.55-0.64, cubes ~0.57-0.64). The box stays a
// particle size away from the side walls and the floor and a particle size below the top of
// the bed, where walls and the free surface order or thin the packing.
#pragma once

#include <optional>

#include "geometry/container.h"
#include "io/snapshot.h"

namespace packsim {

// Volume fraction of `region` covered by the particles, by midpoint sampling on a cubic grid
// of spacing `cell_m` (each particle visits only the grid points of its bounding box, so the
// cost is O(N (size / cell)^3); cell = size / 40 gives < 0.3 % error on a full region).
// Cubes are rounded boxes: the inner box (half extents minus `rounding_m`) grown by a sphere
// of radius `rounding_m`, as Bullet sees them. Overlaps are counted twice (audited
// packings overlap by < 1 % of d).
// Grid cells per particle size for the analysis: 24 keeps the sampling error of a full region
// under 0.5 % (tests/analysis/bulk_solid_fraction_test.cpp) at ~40 000 point tests per cube.
constexpr double kBulkCellsPerSize = 24;

double solid_fraction_in(const Snapshot& packing, const Aabb& region_m, double rounding_m, double cell_m);

// The measurement box of a packing in an axis-aligned box container (`inner` its cavity):
// one particle size in from the side walls and the floor, up to one size below the bed's
// top, taken as the mean centre height of its highest layer's worth of particles (cavity
// floor area / size^2 of them). None when that leaves less than one size of height.
std::optional<Aabb> bulk_region(const Snapshot& packing, const Aabb& inner_m, double size_m);

}  // namespace packsim
