#include "geometry/container.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>  // cross products

#include "geometry/convex_hull.h"
#include "geometry/geometry_error.h"
#include "geometry/mesh_queries.h"

namespace packsim {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// A hull face is the open top when its outward normal is +z to this tolerance.
constexpr double kTopNormalTolerance = 1e-9;
// Mesh coordinates come through assimp as floats (~6e-8 relative), so a mesh vertex counts
// as on the rim within this fraction of the mesh's extent.
constexpr double kMeshRimRelativeTolerance = 1e-6;
// Raster resolution for mesh feed areas (per side).
constexpr int kRasterCells = 256;

Aabb bounds_of(const std::vector<Vector3d>& points) {
  Aabb box;
  if (points.empty()) return box;
  box.lo = box.hi = points.front();
  for (const Vector3d& p : points) {
    box.lo = box.lo.cwiseMin(p);
    box.hi = box.hi.cwiseMax(p);
  }
  return box;
}

}  // namespace

Container Container::convex(std::string kind, std::vector<Vector3d> vertices_m) {
  const std::vector<HullFace> faces = convex_hull_faces(vertices_m);
  Container c;
  c.kind_ = std::move(kind);
  bool has_top = false;
  for (const HullFace& f : faces) {
    if (f.outward_normal.z() > 1.0 - kTopNormalTolerance) {
      has_top = true;  // the open top: not a wall
      continue;
    }
    c.planes_.push_back(Plane{-f.outward_normal, -f.offset_m});
  }
  if (!has_top) {
    throw GeometryError("container.vertices",
                        "the convex hull of the container vertices has no horizontal top face "
                        "(the open top must be a hull face at the highest z with its normal "
                        "along +z)");
  }
  for (int i : hull_corner_indices(vertices_m, faces)) c.vertices_.push_back(vertices_m[i]);
  c.bounds_ = bounds_of(c.vertices_);
  return c;
}

Container Container::from_mesh(std::string kind, TriangleMesh closed_mesh) {
  if (closed_mesh.triangles.empty())
    throw GeometryError("container.file", "container mesh has no triangles");
  orient_outward(closed_mesh);
  if (!(signed_volume_m3(closed_mesh) > 0))
    throw GeometryError("container.file", "container mesh encloses no volume");

  Container c;
  c.kind_ = std::move(kind);
  c.bounds_ = bounds_of(closed_mesh.vertices_m);
  const double z_top = c.bounds_.hi.z();
  const double tol = kMeshRimRelativeTolerance * (c.bounds_.hi - c.bounds_.lo).maxCoeff();

  // Drop the triangles lying in the plane z = z_top: together they are the open top.
  c.mesh_walls_.vertices_m = closed_mesh.vertices_m;
  int top_count = 0;
  for (const auto& t : closed_mesh.triangles) {
    bool on_top = true;
    for (int k : t) on_top &= closed_mesh.vertices_m[k].z() >= z_top - tol;
    if (on_top)
      ++top_count;
    else
      c.mesh_walls_.triangles.push_back(t);
  }
  if (top_count == 0) {
    throw GeometryError("container.file",
                        "container mesh has no horizontal face at its highest z to leave open "
                        "as the top (the cavity must be closed by a flat lid at z = " +
                            std::to_string(z_top) + " m)");
  }
  c.vertices_ = closed_mesh.vertices_m;
  c.closed_mesh_ = std::move(closed_mesh);
  return c;
}

bool Container::contains(const Vector3d& p, double clearance_m) const {
  if (!(p.z() < rim_height_m())) return false;
  if (is_convex()) {
    for (const Plane& w : planes_)
      if (w.distance_m(p) < clearance_m) return false;
    return true;
  }
  // Cheap rejections first: the bounding box, then the wall distance, then the winding number.
  if ((p.array() < bounds_.lo.array()).any() || (p.array() > bounds_.hi.array()).any())
    return false;
  if (distance_to_mesh_m(mesh_walls_, p) < clearance_m) return false;
  return is_inside(closed_mesh_, p);
}

double Container::wall_distance_m(const Vector3d& p) const {
  if (is_convex()) {
    double d = std::numeric_limits<double>::infinity();
    for (const Plane& w : planes_) d = std::min(d, w.distance_m(p));
    return d;
  }
  // The sign comes from the closed mesh, so for a mesh, points above the rim count as outside.
  const double d = distance_to_mesh_m(mesh_walls_, p);
  return is_inside(closed_mesh_, p) ? d : -d;
}

double Container::feed_area_m2(double z_m, double clearance_m) const {
  if (!(z_m < rim_height_m())) return 0.0;  // as contains(): nothing sits at or above the rim
  if (is_convex()) return polygon_area(convex_section(planes_, z_m, clearance_m));
  // Mesh: count raster cell centres that contains() accepts. Error ~ perimeter * cell size.
  const Vector3d lo = bounds_.lo, hi = bounds_.hi;
  const double dx = (hi.x() - lo.x()) / kRasterCells, dy = (hi.y() - lo.y()) / kRasterCells;
  int inside = 0;
  for (int i = 0; i < kRasterCells; ++i) {
    for (int j = 0; j < kRasterCells; ++j) {
      const Vector3d p(lo.x() + (i + 0.5) * dx, lo.y() + (j + 0.5) * dy, z_m);
      inside += contains(p, clearance_m) ? 1 : 0;
    }
  }
  return inside * dx * dy;
}

double Container::volume_below_m3(double z_m) const {
  const double top = std::min(z_m, rim_height_m());
  if (!(top > bounds_.lo.z())) return 0.0;
  if (!is_convex()) return packsim::volume_below_m3(closed_mesh_, top);  // exact, by clipping

  // Convex: the section area is quadratic in z between consecutive vertex heights, so a
  // two-point Gauss-Legendre rule per interval is exact. (Simpson would be too, but it
  // samples the interval ends, where a flat bottom face makes the section degenerate.)
  std::vector<double> heights{bounds_.lo.z(), top};
  for (const Vector3d& v : vertices_)
    if (v.z() > bounds_.lo.z() && v.z() < top) heights.push_back(v.z());
  std::sort(heights.begin(), heights.end());
  const double g = 0.5 / std::sqrt(3.0);  // Gauss points at mid +- g * width
  double volume = 0;
  for (size_t k = 0; k + 1 < heights.size(); ++k) {
    const double z0 = heights[k], z1 = heights[k + 1], w = z1 - z0;
    if (!(w > 0)) continue;
    const double mid = 0.5 * (z0 + z1);
    const double a1 = polygon_area(convex_section(planes_, mid - g * w, 0.0));
    const double a2 = polygon_area(convex_section(planes_, mid + g * w, 0.0));
    volume += 0.5 * w * (a1 + a2);
  }
  return volume;
}

double Container::volume_m3() const {
  if (!is_convex()) return volume_below_m3(rim_height_m());
  Vector3d centre = Vector3d::Zero();
  for (const Vector3d& v : vertices_) centre += v;
  centre /= double(vertices_.size());
  double volume = 0;
  for (const HullFace& f : convex_hull_faces(vertices_)) {
    // The face's corners in order around their centroid, then its area as a fan.
    Vector3d c = Vector3d::Zero();
    for (int i : f.vertices) c += vertices_[size_t(i)];
    c /= double(f.vertices.size());
    const Vector3d u = (vertices_[size_t(f.vertices[0])] - c).normalized(), w = f.outward_normal.cross(u);
    std::vector<std::pair<double, Vector3d>> ring;
    for (int i : f.vertices) {
      const Vector3d d = vertices_[size_t(i)] - c;
      ring.emplace_back(std::atan2(d.dot(w), d.dot(u)), vertices_[size_t(i)]);
    }
    std::sort(ring.begin(), ring.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    double area = 0;
    for (size_t k = 0; k < ring.size(); ++k) {
      area += 0.5 * (ring[k].second - c).cross(ring[(k + 1) % ring.size()].second - c).dot(f.outward_normal);
    }
    volume += area * (f.offset_m - f.outward_normal.dot(centre)) / 3;
  }
  return volume;
}

}  // namespace packsim
