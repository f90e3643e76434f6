// Whether a sphere rests stably under gravity (along -z) on the points where it touches its
// neighbours and the walls. All contact normals of a sphere pass through its centre, so
// without friction it is in equilibrium only if the centre's horizontal projection lies in the
// convex hull of the projected contact points at or below the centre, and stably so only if it
// lies strictly inside: on the hull's edge it is balanced on a saddle (for instance over a
// pocket with one of its four supports missing), and outside it only friction holds it.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace packsim {

// margin_m: the signed distance (m) from the centre's horizontal projection to the edge of
// the convex hull of the projected contact points that lie no higher than
// `above_tolerance_m` over the centre: positive inside, zero on the edge, negative outside
// (also for fewer than three points: minus the distance to their segment or point).
// -infinity with no such point.
// tip_direction: the horizontal direction in which the sphere would tip: out across the
// hull's nearest edge when the centre is inside (the side with the missing support), away
// from the hull when it is outside. On a hull of one or two points with the centre right
// over it (a sphere on top of another, or on a two-support saddle), every such direction
// is equally good; the one given is fixed by the points alone: +x over one point, the left
// normal of the segment (taken from its lower to its higher x) over two. Zero with no point.
struct SupportMargin {
  double margin_m;
  Eigen::Vector2d tip_direction;  // unit, or zero
};
SupportMargin horizontal_support(const Eigen::Vector3d& centre_m, const std::vector<Eigen::Vector3d>& contact_points_m,
                                 double above_tolerance_m);

}  // namespace packsim
