// A triangle soup with shared vertices, in metres.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace packsim {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_m;
  std::vector<std::array<int, 3>> triangles;  // indices into vertices_m
};

}  // namespace packsim
