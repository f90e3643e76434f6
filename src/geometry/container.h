// Container: the cavity particles are poured into, with an open top at rim_height_m.
// Either convex (walls are half-spaces, exact for spheres along edges and in the apex)
// or a closed triangle mesh with its top face removed. Frame: z up, gravity along -z;
// for Table 1 containers the apex M is at the origin.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/plane.h"
#include "geometry/triangle_mesh.h"

namespace packsim {

struct Aabb {
  Eigen::Vector3d lo{0, 0, 0};
  Eigen::Vector3d hi{0, 0, 0};
};

class Container {
 public:
  // Convex: the hull of `vertices_m`; its horizontal top face is left open. Throws
  // GeometryError("container.vertices") when the points span no volume or the hull has no
  // face with outward normal +z (to 1e-9).
  static Container convex(std::string kind, std::vector<Eigen::Vector3d> vertices_m);
  // Mesh: a closed mesh whose horizontal top face (the triangles lying in z = max z, to 1e-6
  // of the mesh size) is removed. An inward-wound mesh is reversed first. Throws
  // GeometryError("container.file") when there is no such top face or no enclosed volume.
  static Container from_mesh(std::string kind, TriangleMesh closed_mesh);

  const std::string& kind() const { return kind_; }
  bool is_convex() const { return mesh_walls_.triangles.empty(); }
  // Inward half-spaces, without the open top (convex containers only).
  const std::vector<Plane>& wall_planes() const { return planes_; }
  // Wall triangles, without the open top (mesh containers only).
  const TriangleMesh& wall_mesh() const { return mesh_walls_; }
  // Hull corners (convex: input points inside a face or an edge are dropped) or mesh vertices.
  const std::vector<Eigen::Vector3d>& vertices_m() const { return vertices_; }
  double rim_height_m() const { return bounds_.hi.z(); }
  const Aabb& bounds_m() const { return bounds_; }

  // True when p is inside the cavity, strictly below the rim, and at least clearance_m from
  // every wall. Mesh containers: inside by winding number, O(triangles) per call.
  bool contains(const Eigen::Vector3d& p, double clearance_m) const;
  // Distance from p to the nearest wall, positive inside and negative outside (ignores the top).
  // Convex: the smallest signed distance to a wall plane (exact inside; outside it is a lower
  // bound of the true distance, and above the rim it stays positive within the extended walls).
  // Mesh: distance to the nearest wall triangle, negative outside the closed mesh, which
  // includes every point above the rim.
  double wall_distance_m(const Eigen::Vector3d& p) const;
  // Area of the horizontal cross-section at height z where a centre can sit at clearance_m
  // from every wall, in m^2 (exact polygon for convex containers, a 256x256 raster of
  // contains() over the bounds for meshes, error ~ perimeter x bounds/256). 0 at and above
  // the rim, as contains().
  double feed_area_m2(double z_m, double clearance_m) const;
  // Cavity volume below height z (m^3); z above the rim gives the whole cavity. Exact for
  // both kinds: convex by Gauss quadrature of the piecewise-quadratic section area, mesh by
  // clipping the closed mesh at z.
  double volume_below_m3(double z_m) const;
  // The whole cavity (m^3), in O(n log n) for convex containers (a pyramid from the corners'
  // centroid on each hull face), where volume_below_m3 costs a section per vertex height.
  // Equal to volume_below_m3(rim) up to round-off.
  double volume_m3() const;

 private:
  std::string kind_;
  std::vector<Plane> planes_;
  TriangleMesh mesh_walls_;
  TriangleMesh closed_mesh_;  // mesh containers: the closed mesh, for inside tests
  std::vector<Eigen::Vector3d> vertices_;
  Aabb bounds_;
};

// The horizontal section of a convex container at height z, shrunk by clearance_m, as a
// counter-clockwise polygon (empty when nothing fits): {(x, y) : n.(x, y, z) >= offset +
// clearance for every plane}, by Sutherland-Hodgman clipping of a square. It knows nothing of
// the rim. A wall set that leaves the section unbounded gets it cut at |x|, |y| <= 1e6 m.
std::vector<Eigen::Vector2d> convex_section(const std::vector<Plane>& planes, double z_m,
                                            double clearance_m);
// Shoelace area of a simple polygon, either winding (the absolute value), in m^2.
double polygon_area(const std::vector<Eigen::Vector2d>& polygon);

}  // namespace packsim
