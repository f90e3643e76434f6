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

// Vertices per run of a RunPolygon: a clip costs a box test per run plus the vertices of the
// runs it cuts, so runs of ~sqrt(m) vertices suit the m of ten thousand or so a 10 000-sided
// cylinder's section reaches.
constexpr size_t kRunLength = 64;

// A convex polygon as runs of consecutive vertices, each with a bounding box, clipped by one
// half-plane after another exactly as Sutherland-Hodgman clips it (the same vertices, from
// the same arithmetic), but skipping each run whose box lies inside the half-plane: the
// plain clip walks every vertex for every wall, O(walls x vertices), which took 0.5 s for
// the section of a 10 000-sided cylinder.
class RunPolygon {
 public:
  explicit RunPolygon(const Polygon& poly) { runs_.push_back(make_run(poly)); }

  size_t size() const {
    size_t count = 0;
    for (const Run& run : runs_) count += run.vertices.size();
    return count;
  }

  Polygon vertices() const {
    Polygon all;
    for (const Run& run : runs_) all.insert(all.end(), run.vertices.begin(), run.vertices.end());
    return all;
  }

  // Keeps the part where n.(x, y) >= rhs (Sutherland-Hodgman, one edge).
  void clip(const Vector2d& n, double rhs);

 private:
  struct Run {
    Polygon vertices;
    Vector2d lo, hi;  // bounding box: it may be larger than the vertices, never smaller
  };

  static Run make_run(Polygon vertices) {
    Run run{std::move(vertices), Vector2d::Zero(), Vector2d::Zero()};
    if (!run.vertices.empty()) run.lo = run.hi = run.vertices.front();
    for (const Vector2d& p : run.vertices) {
      run.lo = run.lo.cwiseMin(p);
      run.hi = run.hi.cwiseMax(p);
    }
    return run;
  }

  // Whether every vertex in the box has n.p - rhs >= 0 as computed, with a margin far above
  // the round-off of either side (~1e-16 of the numbers involved).
  static bool inside(const Run& run, const Vector2d& n, double rhs) {
    const Vector2d centre = 0.5 * (run.lo + run.hi), half = 0.5 * (run.hi - run.lo);
    const double reach = n.cwiseAbs().dot(half);
    const double margin = 1e-12 * (n.cwiseAbs().dot(centre.cwiseAbs()) + reach + std::abs(rhs));
    return n.dot(centre) - reach - rhs >= margin;
  }

  void rebalance();

  std::vector<Run> runs_;
};

void RunPolygon::clip(const Vector2d& n, double rhs) {
  auto value = [&](const Vector2d& p) { return n.dot(p) - rhs; };
  // Plain Sutherland-Hodgman keeps `out.back()` to drop a repeated vertex; here it is `last`.
  bool any = false;
  Vector2d last;
  auto push = [&](Polygon& to, const Vector2d& p) {
    if (any && p == last) return;
    to.push_back(p);
    last = p;
    any = true;
  };
  const Vector2d first = runs_.front().vertices.front();  // the edge back to it closes the polygon
  const double first_value = value(first);
  bool reshaped = false;
  for (size_t r = 0; r < runs_.size(); ++r) {
    Run& run = runs_[r];
    const bool last_run = r + 1 == runs_.size();
    const Vector2d next = last_run ? first : runs_[r + 1].vertices.front();
    const double next_value = last_run ? first_value : value(next);
    if (inside(run, n, rhs)) {
      // Every vertex is kept and no edge inside the run is cut. Consecutive vertices of the
      // polygon never repeat (pushes drop repeats), so only the first can equal `last`.
      const Vector2d tail = run.vertices.back();
      if (any && run.vertices.front() == last) {
        run.vertices.erase(run.vertices.begin());  // the box still bounds what is left
        reshaped = true;
      }
      last = tail;
      any = true;
      if (next_value < 0) {
        const double vp = value(tail);
        const Vector2d cut = tail + (vp / (vp - next_value)) * (next - tail);
        push(run.vertices, cut);
        run.lo = run.lo.cwiseMin(cut);
        run.hi = run.hi.cwiseMax(cut);
      }
      continue;
    }
    Polygon kept;
    kept.reserve(run.vertices.size() + 2);
    double vp = value(run.vertices.front());
    for (size_t k = 0; k < run.vertices.size(); ++k) {
      const Vector2d& p = run.vertices[k];
      const bool inner = k + 1 < run.vertices.size();
      const Vector2d& q = inner ? run.vertices[k + 1] : next;
      const double vq = inner ? value(q) : next_value;
      if (vp >= 0) push(kept, p);
      if ((vp >= 0) != (vq >= 0)) push(kept, p + (vp / (vp - vq)) * (q - p));
      vp = vq;
    }
    run = make_run(std::move(kept));
    reshaped = true;
  }
  if (reshaped) rebalance();
  // As the plain clip: a last vertex equal to the first closes the polygon twice.
  if (size() > 1 && runs_.front().vertices.front() == runs_.back().vertices.back()) {
    runs_.back().vertices.pop_back();
    rebalance();
  }
}

// Drops empty runs, splits long ones and joins short neighbours, so that the runs stay near
// kRunLength however the clips cut them. Does nothing (and allocates nothing) when they are.
void RunPolygon::rebalance() {
  bool fine = true;
  for (size_t r = 0; r < runs_.size() && fine; ++r) {
    const size_t length = runs_[r].vertices.size();
    fine = length > 0 && length <= 2 * kRunLength &&
           (r == 0 || runs_[r - 1].vertices.size() + length > kRunLength);
  }
  if (fine) return;
  std::vector<Run> runs;
  for (Run& run : runs_) {
    if (run.vertices.empty()) continue;
    if (!runs.empty() && runs.back().vertices.size() + run.vertices.size() <= kRunLength) {
      Run& joined = runs.back();
      joined.vertices.insert(joined.vertices.end(), run.vertices.begin(), run.vertices.end());
      joined.lo = joined.lo.cwiseMin(run.lo);
      joined.hi = joined.hi.cwiseMax(run.hi);
      continue;
    }
    if (run.vertices.size() <= 2 * kRunLength) {
      runs.push_back(std::move(run));
      continue;
    }
    for (size_t begin = 0; begin < run.vertices.size(); begin += kRunLength) {
      const size_t end = std::min(run.vertices.size(), begin + kRunLength);
      runs.push_back(make_run(Polygon(run.vertices.begin() + begin, run.vertices.begin() + end)));
    }
  }
  runs_ = std::move(runs);
  if (runs_.empty()) runs_.push_back(make_run({}));
}

Polygon clip_square(const std::vector<Plane>& planes, double z_m, double clearance_m,
                    const Vector2d& lo, const Vector2d& hi) {
  RunPolygon poly(Polygon{lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}});  // counter-clockwise
  for (const Plane& w : planes) {
    // n.(x, y, z) >= offset + c  <=>  n_xy.(x, y) >= offset + c - n_z z
    poly.clip(w.normal.head<2>(), w.offset_m + clearance_m - w.normal.z() * z_m);
    if (poly.size() < 3) return {};
  }
  return poly.vertices();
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
