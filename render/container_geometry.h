// The container as the renderer draws it: wall triangles (translucent faces) and the edges
// that outline it (drawn as lines). Convex containers: the hull faces without the open top,
// every hull edge (the rim included). Mesh containers: the wall triangles, and the edges
// where the walls fold by more than kFeatureAngleDeg or end (the rim), so a 64-sided
// cylinder shows its rims and floor, not its 64 seams.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/container.h"
#include "geometry/triangle_mesh.h"

namespace packsim::render {

inline constexpr double kFeatureAngleDeg = 20.0;

struct ContainerGeometry {
  TriangleMesh walls;  // wound counter-clockwise seen from outside the cavity
  std::vector<std::array<Eigen::Vector3d, 2>> edges_m;
};

ContainerGeometry container_geometry(const Container& container);

}  // namespace packsim::render
