// A container wall as a half-space: points p with normal.dot(p) >= offset_m are inside.
// `normal` is unit length and points into the container.
#pragma once

#include <Eigen/Core>

namespace packsim {

struct Plane {
  Eigen::Vector3d normal{0, 0, 1};
  double offset_m = 0.0;

  // Signed distance of p from the wall, positive on the inside.
  double distance_m(const Eigen::Vector3d& p) const { return normal.dot(p) - offset_m; }
};

}  // namespace packsim
