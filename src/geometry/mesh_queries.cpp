#include "geometry/mesh_queries.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

namespace packsim {

namespace {

using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

}  // namespace

Vector3d closest_point_on_triangle(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                                   const Vector3d& c) {
  // Voronoi regions of the vertices, then of the edges, else the face (Ericson 5.1.5).
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double denom = d1 - d3;
    return denom > 0 ? Vector3d(a + (d1 / denom) * ab) : a;
  }
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double denom = d2 - d6;
    return denom > 0 ? Vector3d(a + (d2 / denom) * ac) : a;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double denom = (d4 - d3) + (d5 - d6);
    return denom > 0 ? Vector3d(b + ((d4 - d3) / denom) * (c - b)) : b;
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) {
    // Degenerate (zero-area) triangle that fell through: nearest of its three edges.
    auto on_segment = [&](const Vector3d& s, const Vector3d& e) {
      const Vector3d d = e - s;
      const double len2 = d.squaredNorm();
      const double t = len2 > 0 ? std::clamp((p - s).dot(d) / len2, 0.0, 1.0) : 0.0;
      return Vector3d(s + t * d);
    };
    Vector3d best = on_segment(a, b);
    for (const Vector3d& q : {on_segment(b, c), on_segment(c, a)})
      if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
    return best;
  }
  const double v = vb / sum, w = vc / sum;
  return a + ab * v + ac * w;
}

double distance_to_mesh_m(const TriangleMesh& mesh, const Vector3d& p) {
  double best2 = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    const Vector3d q = closest_point_on_triangle(p, mesh.vertices_m[t[0]], mesh.vertices_m[t[1]],
                                                 mesh.vertices_m[t[2]]);
    best2 = std::min(best2, (q - p).squaredNorm());
  }
  return std::sqrt(best2);
}

double winding_number(const TriangleMesh& mesh, const Vector3d& p) {
  double total = 0;
  for (const auto& t : mesh.triangles) {
    const Vector3d a = mesh.vertices_m[t[0]] - p;
    const Vector3d b = mesh.vertices_m[t[1]] - p;
    const Vector3d c = mesh.vertices_m[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    // Solid angle of the triangle seen from p (Van Oosterom & Strackee, IEEE TBME 30, 125
    // (1983)); atan2 keeps the sign and stays accurate near +-pi.
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    total += 2.0 * std::atan2(numerator, denominator);
  }
  return total / (4.0 * kPi);
}

bool is_inside(const TriangleMesh& closed_mesh, const Vector3d& p) {
  return winding_number(closed_mesh, p) > 0.5;
}

double signed_volume_m3(const TriangleMesh& closed_mesh) {
  if (closed_mesh.vertices_m.empty()) return 0.0;
  // Cones from a vertex of the mesh rather than the origin: smaller round-off far from it.
  const Vector3d o = closed_mesh.vertices_m.front();
  double six_v = 0;
  for (const auto& t : closed_mesh.triangles) {
    six_v += (closed_mesh.vertices_m[t[0]] - o)
                 .dot((closed_mesh.vertices_m[t[1]] - o).cross(closed_mesh.vertices_m[t[2]] - o));
  }
  return six_v / 6.0;
}

double volume_below_m3(const TriangleMesh& closed_mesh, double z_m) {
  if (closed_mesh.vertices_m.empty()) return 0.0;
  // Apex of the cones: on the cutting plane, above the mesh's first vertex.
  const Vector3d& v0 = closed_mesh.vertices_m.front();
  const Vector3d o(v0.x(), v0.y(), z_m);
  double six_v = 0;
  std::vector<Vector3d> poly;
  for (const auto& t : closed_mesh.triangles) {
    // Clip the triangle to z <= z_m (Sutherland-Hodgman against one plane).
    poly.clear();
    for (int k = 0; k < 3; ++k) {
      const Vector3d& p = closed_mesh.vertices_m[t[k]];
      const Vector3d& q = closed_mesh.vertices_m[t[(k + 1) % 3]];
      const bool p_in = p.z() <= z_m, q_in = q.z() <= z_m;
      if (p_in) poly.push_back(p);
      if (p_in != q_in) {
        const double s = (z_m - p.z()) / (q.z() - p.z());
        Vector3d x = p + s * (q - p);
        x.z() = z_m;  // exactly on the plane, so its cone contribution is exact
        poly.push_back(x);
      }
    }
    for (size_t k = 1; k + 1 < poly.size(); ++k)
      six_v += (poly[0] - o).dot((poly[k] - o).cross(poly[k + 1] - o));
  }
  return six_v / 6.0;
}

bool orient_outward(TriangleMesh& closed_mesh) {
  if (signed_volume_m3(closed_mesh) >= 0) return false;
  for (auto& t : closed_mesh.triangles) std::swap(t[1], t[2]);
  return true;
}

}  // namespace packsim
