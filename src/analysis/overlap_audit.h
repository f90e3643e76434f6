// The overlap and escape audit of a packing: the deepest sphere-sphere and particle-wall
// overlaps as fractions of the particle size d, and the particles outside the container.
//
// Walls. A particle's wall clearance is the signed distance of a point from the walls,
// positive inside (Container::wall_distance_m): convex containers take the nearest wall
// plane, extended beyond the rim; mesh containers the nearest wall triangle, and above the
// rim, where the closed mesh calls every point outside, its distance counts as inside when
// the point lies over the rim opening (the point straight below it, just under the rim, is
// inside the cavity).
// - Spheres: clearance of the centre minus the radius; exact for convex containers and for
//   mesh walls near the centre.
// - Cubes (half_extents > 0): the least clearance of the eight corners of the outer box,
//   centre + orientation * (+-hx, +-hy, +-hz). The rounded cube lies inside that box (the
//   dump carries the outer half extents, not the rounding), so the overlap is an upper bound
//   and the gap a lower bound; for plane walls they are exact for the box. Cube-cube and
//   cube-sphere overlaps are not measured.
//
// Escape. A centre has escaped when it is outside the cavity (clearance < 0), or more than d
// above the rim. A centre above the rim but at most d above it and inside the walls (the
// extended planes of a convex container; over the opening of a mesh one) has not: it is a
// particle resting on a heap that rises past the rim, or one still falling in. Escaped
// particles are counted, and left out of max_wall_overlap_d (their "overlap" would be their
// distance outside, not a penetration).
#pragma once

#include <array>
#include <vector>

#include "geometry/container.h"
#include "io/snapshot.h"

namespace packsim {

struct OverlapAudit {
  double max_overlap_d = 0;       // max over sphere pairs of (r_i + r_j - distance) / d, >= 0
  double max_wall_overlap_d = 0;  // max over non-escaped particles of wall penetration / d, >= 0
  int escaped = 0;                // particles whose centre is outside the cavity or above the rim
  std::vector<bool> escaped_flags;
  // Particles touching a wall: wall gap (clearance minus radius, or least corner clearance)
  // below touch_tolerance_d * d, overlapping ones included. Geometric only: an escaped
  // particle far above the opening is not touching, so an "interior" selection should
  // exclude escaped_flags as well.
  std::vector<bool> touching_wall;
  // Where the maxima are (snapshot indices), -1 when there is no overlap at all.
  std::array<int, 2> max_overlap_pair{-1, -1};
  int max_wall_overlap_particle = -1;
};

// Throws std::invalid_argument unless d_m > 0 and touch_tolerance_d >= 0.
OverlapAudit audit_overlaps(const Snapshot& packing, const Container& container, double d_m,
                            double touch_tolerance_d = 0.05);

}  // namespace packsim
