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

// The point of segment a-b nearest the origin.
Point2 nearest_on_segment(const Point2& a, const Point2& b) {
  const Point2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp(-a.dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

// Points nearer than this (relative to the hull's size) count as right below the centre.
constexpr double kOverTheHull = 1e-9;

// Tipping away from the nearest point `q` of a hull outside which (or on which) the centre
// lies; `fallback` when the centre is right over q.
Point2 away_from(const Point2& q, double hull_size, const Point2& fallback) {
  const double n = q.norm();
  return n > kOverTheHull * hull_size ? Point2(-q / n) : fallback;
}

}  // namespace

SupportMargin horizontal_support(const Eigen::Vector3d& centre_m, const std::vector<Eigen::Vector3d>& contact_points_m,
                                 double above_tolerance_m) {
  std::vector<Point2> below;  // relative to the centre, so the centre is the origin
  for (const Eigen::Vector3d& p : contact_points_m) {
    if (p.z() - centre_m.z() <= above_tolerance_m) below.emplace_back(p.x() - centre_m.x(), p.y() - centre_m.y());
  }
  if (below.empty()) return {-std::numeric_limits<double>::infinity(), Point2::Zero()};
  const std::vector<Point2> hull = convex_hull_2d(below);
  double size = 0;
  for (const Point2& p : hull) size = std::max(size, p.norm());
  if (hull.size() == 1) return {-hull[0].norm(), away_from(hull[0], size, Point2(1, 0))};
  if (hull.size() == 2) {
    const Point2 q = nearest_on_segment(hull[0], hull[1]);
    const Point2 along = (hull[1] - hull[0]).normalized();  // the hull sorts by x: from lower x
    return {-q.norm(), away_from(q, size, Point2(-along.y(), along.x()))};
  }
  const Point2 origin(0, 0);
  SupportMargin inside{std::numeric_limits<double>::infinity(), Point2::Zero()};
  for (size_t i = 0; i < hull.size(); ++i) {
    const Point2& a = hull[i];
    const Point2& b = hull[(i + 1) % hull.size()];
    // Distance of the origin to the left of edge a->b (inside, for a counter-clockwise hull).
    const double length = (b - a).norm();
    const double left = cross(a, b, origin) / length;
    // The edge's right normal points outwards.
    if (left < inside.margin_m) inside = {left, Point2(b.y() - a.y(), a.x() - b.x()) / length};
  }
  if (inside.margin_m >= 0) return inside;
  // Outside: the distance to the hull, negated, and away from its nearest point.
  Point2 nearest = nearest_on_segment(hull.back(), hull.front());
  for (size_t i = 0; i + 1 < hull.size(); ++i) {
    const Point2 q = nearest_on_segment(hull[i], hull[i + 1]);
    if (q.squaredNorm() < nearest.squaredNorm()) nearest = q;
  }
  return {-nearest.norm(), away_from(nearest, size, inside.tip_direction)};
}

}  // namespace packsim
