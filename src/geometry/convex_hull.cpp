#include "geometry/convex_hull.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "geometry/geometry_error.h"

namespace packsim {

namespace {

using Eigen::Vector3d;

// Distances below this fraction of the point set's extent count as zero: far above the
// round-off of the plane fits (~1e-16 relative), far below any wall a user means.
constexpr double kRelativeTolerance = 1e-9;

double extent_of(const std::vector<Vector3d>& points) {
  Vector3d lo = points.front(), hi = points.front();
  for (const Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).maxCoeff();
}

[[noreturn]] void throw_flat(const std::string& why) {
  throw GeometryError("container.vertices", "container vertices do not span a volume: " + why);
}

// Refit a face's plane from its three best-spread vertices: the triple that first revealed
// the face may be nearly collinear, which would leave the normal needlessly imprecise.
void refit(HullFace& face, const std::vector<Vector3d>& points) {
  const Vector3d& p0 = points[face.vertices.front()];
  int far = face.vertices.front();
  for (int i : face.vertices)
    if ((points[i] - p0).squaredNorm() > (points[far] - p0).squaredNorm()) far = i;
  const Vector3d e = points[far] - p0;
  Vector3d best = Vector3d::Zero();
  for (int i : face.vertices) {
    const Vector3d n = e.cross(points[i] - p0);
    if (n.squaredNorm() > best.squaredNorm()) best = n;
  }
  if (best.dot(face.outward_normal) < 0) best = -best;
  face.outward_normal = best.normalized();
  double sum = 0;
  for (int i : face.vertices) sum += face.outward_normal.dot(points[i]);
  face.offset_m = sum / face.vertices.size();
}

}  // namespace

std::vector<HullFace> convex_hull_faces(const std::vector<Vector3d>& points) {
  const int n = static_cast<int>(points.size());
  if (n < 4) throw_flat("need at least 4 points (got " + std::to_string(n) + ")");
  const double extent = extent_of(points);
  if (!(extent > 0) || !std::isfinite(extent)) throw_flat("all points coincide or are not finite");
  const double tol = kRelativeTolerance * extent;

  std::vector<HullFace> faces;
  std::vector<std::vector<char>> on_face;     // on_face[f][i]: point i lies on face f
  std::vector<std::vector<int>> faces_of(n);  // faces_of[i]: the faces point i lies on
  bool found_triangle = false;

  // Brute force: a triple spans a face when every point lies on one side of its plane.
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const Vector3d eij = points[j] - points[i];
      const double lij = eij.norm();
      if (lij <= tol) continue;
      for (int k = j + 1; k < n; ++k) {
        // Skip triples already on a known face (coplanar points would refind it).
        bool known = false;
        for (int f : faces_of[i])
          if (on_face[f][j] && on_face[f][k]) {
            known = true;
            break;
          }
        if (known) continue;
        Vector3d normal = eij.cross(points[k] - points[i]);
        // |cross| / |eij| is the distance of k from the line ij.
        if (normal.norm() <= tol * lij) continue;
        found_triangle = true;
        normal.normalize();
        const double offset = normal.dot(points[i]);
        bool any_above = false, any_below = false;
        for (int m = 0; m < n && !(any_above && any_below); ++m) {
          const double d = normal.dot(points[m]) - offset;
          any_above |= d > tol;
          any_below |= d < -tol;
        }
        if (any_above && any_below) continue;
        if (!any_above && !any_below) throw_flat("all points lie in one plane");
        HullFace face;
        face.outward_normal = any_above ? Vector3d(-normal) : normal;
        face.offset_m = face.outward_normal.dot(points[i]);
        std::vector<char> member(n, 0);
        for (int m = 0; m < n; ++m) {
          if (std::abs(face.outward_normal.dot(points[m]) - face.offset_m) <= tol) {
            member[m] = 1;
            face.vertices.push_back(m);
            faces_of[m].push_back(static_cast<int>(faces.size()));
          }
        }
        refit(face, points);
        faces.push_back(std::move(face));
        on_face.push_back(std::move(member));
      }
    }
  }
  if (!found_triangle) throw_flat("all points lie on one line");
  if (faces.size() < 4) throw_flat("the hull has fewer than 4 faces");
  return faces;
}

std::vector<int> hull_corner_indices(const std::vector<Vector3d>& points,
                                     const std::vector<HullFace>& faces) {
  const double tol = kRelativeTolerance * extent_of(points);
  std::vector<int> count(points.size(), 0);
  for (const HullFace& f : faces)
    for (int i : f.vertices) ++count[i];
  std::vector<int> corners;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (count[i] < 3) continue;
    bool copy = false;
    for (int c : corners) copy |= (points[c] - points[i]).norm() <= tol;
    if (!copy) corners.push_back(i);
  }
  return corners;
}

TriangleMesh convex_hull_mesh(const std::vector<Vector3d>& points) {
  const std::vector<HullFace> faces = convex_hull_faces(points);
  const std::vector<int> corners = hull_corner_indices(points, faces);
  std::vector<char> is_corner(points.size(), 0);
  for (int c : corners) is_corner[c] = 1;

  TriangleMesh mesh;
  mesh.vertices_m = points;
  for (const HullFace& f : faces) {
    std::vector<int> ring;
    for (int i : f.vertices)
      if (is_corner[i]) ring.push_back(i);
    // Order the corners counter-clockwise about the outward normal (u, v, n right-handed).
    Vector3d centre = Vector3d::Zero();
    for (int i : ring) centre += points[i];
    centre /= static_cast<double>(ring.size());
    const Vector3d u = (points[ring.front()] - centre).normalized();
    const Vector3d v = f.outward_normal.cross(u);
    auto angle = [&](int i) {
      const Vector3d d = points[i] - centre;
      return std::atan2(d.dot(v), d.dot(u));
    };
    std::sort(ring.begin(), ring.end(), [&](int a, int b) { return angle(a) < angle(b); });
    for (size_t k = 1; k + 1 < ring.size(); ++k)
      mesh.triangles.push_back({ring[0], ring[k], ring[k + 1]});
  }
  return mesh;
}

}  // namespace packsim
