#include "geometry/support_margin.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace packsim {

namespace {

using Point2 = Eigen::Vector2d;

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Andrew's monotone chain: the hull's corners counter-clockwise, collinear points dropped.
std::vector<Point2> convex_hull_2d(std::vector<Point2> p) {
  std::sort(p.begin(), p.end(), [](const Point2& a, const Point2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Point2> hull(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (size_t i = p.size() - 1, lower = k + 1; i > 0; --i) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

double distance_to_segment(const Point2& a, const Point2& b) {
  const Point2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp(-a.dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab).norm();
}

}  // namespace

double horizontal_support_margin_m(const Eigen::Vector3d& centre_m, const std::vector<Eigen::Vector3d>& contact_points_m,
                                   double above_tolerance_m) {
  std::vector<Point2> below;  // relative to the centre, so the centre is the origin
  for (const Eigen::Vector3d& p : contact_points_m) {
    if (p.z() - centre_m.z() <= above_tolerance_m) below.emplace_back(p.x() - centre_m.x(), p.y() - centre_m.y());
  }
  if (below.empty()) return -std::numeric_limits<double>::infinity();
  const std::vector<Point2> hull = convex_hull_2d(below);
  if (hull.size() == 1) return -hull[0].norm();
  if (hull.size() == 2) return -distance_to_segment(hull[0], hull[1]);
  const Point2 origin(0, 0);
  double margin = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < hull.size(); ++i) {
    const Point2& a = hull[i];
    const Point2& b = hull[(i + 1) % hull.size()];
    // Distance of the origin to the left of edge a->b (inside, for a counter-clockwise hull).
    margin = std::min(margin, cross(a, b, origin) / (b - a).norm());
  }
  if (margin >= 0) return margin;
  // Outside: the distance to the hull, negated.
  double outside = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < hull.size(); ++i) outside = std::min(outside, distance_to_segment(hull[i], hull[(i + 1) % hull.size()]));
  return -outside;
}

}  // namespace packsim
