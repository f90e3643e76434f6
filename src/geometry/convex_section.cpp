// convex_section() and polygon_area() from container.h.
#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/container.h"

namespace packsim {

namespace {

using Eigen::Vector2d;

// Half-width of the first square clipped: wider than any container (sections wider than
// this, which only unbounded wall sets have, are cut off here).
constexpr double kHalfWidth_m = 1e6;

using Polygon = std::vector<Vector2d>;

// Keeps the part of `poly` where n.(x, y) >= rhs (Sutherland-Hodgman, one edge).
Polygon clip(const Polygon& poly, const Vector2d& n, double rhs) {
  Polygon out;
  const size_t count = poly.size();
  auto push = [&](const Vector2d& p) {
    if (out.empty() || p != out.back()) out.push_back(p);
  };
  for (size_t k = 0; k < count; ++k) {
    const Vector2d& p = poly[k];
    const Vector2d& q = poly[(k + 1) % count];
    const double vp = n.dot(p) - rhs, vq = n.dot(q) - rhs;
    if (vp >= 0) push(p);
    if ((vp >= 0) != (vq >= 0)) push(p + (vp / (vp - vq)) * (q - p));
  }
  if (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

Polygon clip_square(const std::vector<Plane>& planes, double z_m, double clearance_m,
                    const Vector2d& lo, const Vector2d& hi) {
  Polygon poly{lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};  // counter-clockwise
  for (const Plane& w : planes) {
    // n.(x, y, z) >= offset + c  <=>  n_xy.(x, y) >= offset + c - n_z z
    poly = clip(poly, w.normal.head<2>(), w.offset_m + clearance_m - w.normal.z() * z_m);
    if (poly.size() < 3) return {};
  }
  return poly;
}

}  // namespace

std::vector<Vector2d> convex_section(const std::vector<Plane>& planes, double z_m,
                                     double clearance_m) {
  // Pass 1 on a huge square locates the section, but each cut vertex is interpolated along
  // an edge ~1e6 m long, so it carries ~1e-10 m of round-off. Pass 2 re-clips a square just
  // around that result, which brings the error down to round-off of the section's own size.
  const Vector2d big(kHalfWidth_m, kHalfWidth_m);
  const Polygon rough = clip_square(planes, z_m, clearance_m, -big, big);
  if (rough.empty()) return {};
  Vector2d lo = rough.front(), hi = rough.front();
  for (const Vector2d& p : rough) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double margin =
      0.01 * (hi - lo).maxCoeff() + 16 * kHalfWidth_m * std::numeric_limits<double>::epsilon();
  const Vector2d pad(margin, margin);
  return clip_square(planes, z_m, clearance_m, (lo - pad).cwiseMax(-big), (hi + pad).cwiseMin(big));
}

double polygon_area(const std::vector<Vector2d>& polygon) {
  // Shoelace formula; the absolute value, so either winding gives the area.
  double twice = 0;
  const size_t n = polygon.size();
  for (size_t k = 0; k < n; ++k) {
    const Vector2d& p = polygon[k];
    const Vector2d& q = polygon[(k + 1) % n];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * std::abs(twice);
}

}  // namespace packsim
