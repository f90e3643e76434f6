// Local packing fraction of each particle: its volume over the volume of its Voronoi cell,
// with the container walls as cutting planes (Voro++, Rycroft, Chaos 19, 041111 (2009)).
// The paper reports 0.740 +- 0.005 for the interior particles of its crystal.
//
// - The tessellation is of the centres (not the radical tessellation): right for equal
//   spheres, the paper's case.
// - Cells are cut by every wall plane of a convex container (extended past the rim) and by a
//   horizontal plane at the highest particle top (max z_i + r_i; for a cube, its highest
//   corner), which closes the open top. Past Voro++'s limit of 2 048 walls the cuts are made
//   after Voro++ computes each cell (the same cells to round-off). Mesh containers have no planes: their cells are cut by
//   the bounding box of the container and the particles, 1e-9 d wider on every side, and by
//   the same top plane (documented limitation: curved or concave walls are not followed).
// - Particle volume: 4/3 pi r^3 for a sphere; for a cube (half_extents > 0) the outer box,
//   8 hx hy hz, since the dump does not carry the rounding: an upper bound on the rounded
//   cube's volume, by 2.4 % for the default rounding of a tenth of the edge.
// - NaN for a particle whose centre is outside a convex container's walls (it takes no part
//   in the tessellation, so it cannot steal volume from the particles inside), and wherever
//   Voro++ returns no cell (e.g. two centres at one point).
// Coordinates are scaled to units of the largest particle size before they reach Voro++,
// whose tolerances are absolute (1e-11).
#pragma once

#include <array>
#include <vector>

#include "geometry/container.h"
#include "io/snapshot.h"

namespace packsim {

// Voro++'s blocks along x, y, z for `particles` particles in a box of `extent` (any unit):
// about 5 particles per block, 1 ... 10^4 per axis, never more in all than the particles need
// (an axis too short for a block gets one).
std::array<int, 3> voronoi_blocks(const Eigen::Vector3d& extent, int particles);

// One value per particle, in snapshot order.
std::vector<double> voronoi_local_packing_fraction(const Snapshot& packing,
                                                   const Container& container);

}  // namespace packsim
