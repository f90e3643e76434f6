#include "render/container_geometry.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "geometry/convex_hull.h"

namespace packsim::render {

namespace {

// A face's vertices in counter-clockwise order seen from outside (along -normal).
std::vector<int> ordered_face(const HullFace& face, const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i : face.vertices) centroid += points[i];
  centroid /= static_cast<double>(face.vertices.size());
  const Eigen::Vector3d n = face.outward_normal;
  const Eigen::Vector3d u = (std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(n).normalized();
  const Eigen::Vector3d v = n.cross(u);
  std::vector<std::pair<double, int>> by_angle;
  for (int i : face.vertices) {
    const Eigen::Vector3d q = points[i] - centroid;
    by_angle.emplace_back(std::atan2(q.dot(v), q.dot(u)), i);
  }
  std::sort(by_angle.begin(), by_angle.end());
  std::vector<int> ordered;
  for (const auto& [angle, i] : by_angle) {
    // Coincident copies of a corner would make zero-length edges.
    if (ordered.empty() || (points[i] - points[ordered.back()]).norm() > 1e-12) ordered.push_back(i);
  }
  return ordered;
}

ContainerGeometry convex_geometry(const Container& container) {
  ContainerGeometry g;
  const std::vector<Eigen::Vector3d>& points = container.vertices_m();
  g.walls.vertices_m = points;
  std::map<std::pair<int, int>, bool> seen;
  const double size = (container.bounds_m().hi - container.bounds_m().lo).norm();
  for (const HullFace& face : convex_hull_faces(points)) {
    const std::vector<int> ring = ordered_face(face, points);
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const int a = ring[k], b = ring[(k + 1) % ring.size()];
      if (seen.emplace(std::minmax(a, b), true).second) g.edges_m.push_back({points[a], points[b]});
    }
    // The open top: the horizontal face at the rim with its normal up.
    const bool top = face.outward_normal.z() > 1 - 1e-9 &&
                     std::abs(face.offset_m - container.rim_height_m()) < 1e-9 * std::max(size, 1.0);
    if (top) continue;
    for (std::size_t k = 1; k + 1 < ring.size(); ++k) g.walls.triangles.push_back({ring[0], ring[k], ring[k + 1]});
  }
  return g;
}

Eigen::Vector3d triangle_normal(const TriangleMesh& m, const std::array<int, 3>& t) {
  return (m.vertices_m[t[1]] - m.vertices_m[t[0]]).cross(m.vertices_m[t[2]] - m.vertices_m[t[0]]).normalized();
}

ContainerGeometry mesh_geometry(const Container& container) {
  ContainerGeometry g;
  g.walls = container.wall_mesh();
  std::map<std::pair<int, int>, std::vector<int>> triangles_of_edge;
  for (int t = 0; t < static_cast<int>(g.walls.triangles.size()); ++t) {
    const auto& tri = g.walls.triangles[t];
    for (int k = 0; k < 3; ++k) triangles_of_edge[std::minmax(tri[k], tri[(k + 1) % 3])].push_back(t);
  }
  const double cos_feature = std::cos(kFeatureAngleDeg * 3.14159265358979323846 / 180);
  for (const auto& [edge, tris] : triangles_of_edge) {
    bool draw = tris.size() != 2;  // the rim (one triangle), or a non-manifold seam
    if (!draw) {
      draw = triangle_normal(g.walls, g.walls.triangles[tris[0]]).dot(triangle_normal(g.walls, g.walls.triangles[tris[1]])) <
             cos_feature;
    }
    if (draw) g.edges_m.push_back({g.walls.vertices_m[edge.first], g.walls.vertices_m[edge.second]});
  }
  return g;
}

}  // namespace

ContainerGeometry container_geometry(const Container& container) {
  return container.is_convex() ? convex_geometry(container) : mesh_geometry(container);
}

}  // namespace packsim::render
