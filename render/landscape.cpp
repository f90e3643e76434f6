#include "render/landscape.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace packsim::render {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

RestingHeight::RestingHeight(const Snapshot& bed, const Container& container, double radius_m)
    : walls_(container.wall_planes()), rim_m_(container.rim_height_m()), radius_m_(radius_m) {
  if (!container.is_convex()) throw std::invalid_argument("the landscape needs a convex container (its walls as planes)");
  double r_max = 0;
  for (const ParticleRecord& p : bed.particles) {
    if (p.radius_m <= 0) continue;
    balls_.push_back({p.position_m.x(), p.position_m.y(), p.position_m.z(), p.radius_m});
    r_max = std::max(r_max, p.radius_m);
  }
  // A query touches balls within r_max + r horizontally: one cell of that size each way.
  cell_m_ = std::max(r_max + radius_m, 1e-12);
  if (balls_.empty()) return;
  double x1 = -kInf, y1 = -kInf;
  x0_ = y0_ = kInf;
  for (const Ball& b : balls_) {
    x0_ = std::min(x0_, b.x);
    y0_ = std::min(y0_, b.y);
    x1 = std::max(x1, b.x);
    y1 = std::max(y1, b.y);
  }
  nx_ = static_cast<int>((x1 - x0_) / cell_m_) + 1;
  ny_ = static_cast<int>((y1 - y0_) / cell_m_) + 1;
  cells_.assign(std::size_t(nx_) * ny_, {});
  for (int k = 0; k < static_cast<int>(balls_.size()); ++k) {
    const int i = static_cast<int>((balls_[k].x - x0_) / cell_m_), j = static_cast<int>((balls_[k].y - y0_) / cell_m_);
    cells_[std::size_t(j) * nx_ + i].push_back(k);
  }
}

std::optional<double> RestingHeight::at(double x, double y) const {
  double z = -kInf, z_max = kInf;
  for (const Plane& w : walls_) {
    const Eigen::Vector3d& n = w.normal;
    const double needed = w.offset_m + radius_m_ - n.x() * x - n.y() * y;  // n_z z must reach this
    // Vertical walls (|n_z| < 1e-9) bound no height: they allow (x, y) or not; 1e-12 m of
    // slack keeps positions exactly touching a wall. Overhanging walls bound it from above.
    if (n.z() > 1e-9) z = std::max(z, needed / n.z());
    else if (n.z() < -1e-9) z_max = std::min(z_max, needed / n.z());
    else if (needed > 1e-12) return std::nullopt;
  }
  z = std::max(z, on_particles_m(x, y));
  // No support at all, wedged under an overhang, or at rest above the rim.
  if (!(z > -kInf) || z > z_max || z > rim_m_) return std::nullopt;
  return z;
}

double RestingHeight::on_particles_m(double x, double y) const {
  double z = -kInf;
  if (balls_.empty()) return z;
  const int ci = static_cast<int>(std::floor((x - x0_) / cell_m_)), cj = static_cast<int>(std::floor((y - y0_) / cell_m_));
  for (int j = std::max(cj - 1, 0); j <= std::min(cj + 1, ny_ - 1); ++j) {
    for (int i = std::max(ci - 1, 0); i <= std::min(ci + 1, nx_ - 1); ++i) {
      for (int k : cells_[std::size_t(j) * nx_ + i]) {
        const Ball& b = balls_[k];
        const double reach = b.r + radius_m_;
        const double rho2 = (x - b.x) * (x - b.x) + (y - b.y) * (y - b.y);
        if (rho2 < reach * reach) z = std::max(z, b.z + std::sqrt(reach * reach - rho2));
      }
    }
  }
  return z;
}

LandscapeGrid sample_landscape(const RestingHeight& h, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                               double step_m) {
  LandscapeGrid g;
  g.x0_m = lo.x();
  g.y0_m = lo.y();
  g.step_m = step_m;
  g.nx = static_cast<int>(std::floor((hi.x() - lo.x()) / step_m + 1e-9)) + 1;
  g.ny = static_cast<int>(std::floor((hi.y() - lo.y()) / step_m + 1e-9)) + 1;
  g.z_m.resize(std::size_t(g.nx) * g.ny);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::optional<double> z = h.at(g.x0_m + i * step_m, g.y0_m + j * step_m);
      g.z_m[std::size_t(j) * g.nx + i] = z ? *z : std::numeric_limits<double>::quiet_NaN();
    }
  }
  return g;
}

namespace {

double height_or_inf(const RestingHeight& h, double x, double y) {
  const std::optional<double> z = h.at(x, y);
  return z ? *z : kInf;
}

// Compass search: try the 8 neighbours at distance s, move to the lowest if lower, else halve s.
// The height is a maximum of smooth pieces, so its minimum is usually a kink where several
// contacts meet; a derivative-free search does not mind.
Eigen::Vector3d refine(const RestingHeight& h, double x, double y, double step) {
  double z = height_or_inf(h, x, y);
  for (double s = step; s > 1e-4 * step;) {
    double best = z, bx = x, by = y;
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        if (!di && !dj) continue;
        const double zz = height_or_inf(h, x + di * s, y + dj * s);
        if (zz < best) {
          best = zz;
          bx = x + di * s;
          by = y + dj * s;
        }
      }
    }
    if (best < z) {
      z = best;
      x = bx;
      y = by;
    } else {
      s *= 0.5;
    }
  }
  return {x, y, z};
}

}  // namespace

std::vector<Eigen::Vector3d> landscape_minima(const RestingHeight& h, const LandscapeGrid& g, double merge_m) {
  auto value = [&](int i, int j) {
    const double z = g.at(i, j);
    return std::isnan(z) ? kInf : z;
  };
  std::vector<Eigen::Vector3d> found;
  for (int j = 1; j + 1 < g.ny; ++j) {
    for (int i = 1; i + 1 < g.nx; ++i) {
      const double z = value(i, j);
      if (!(z < kInf)) continue;
      // Ties broken by grid order, so a flat pocket gives one candidate, not several.
      bool lowest = true;
      for (int dj = -1; dj <= 1 && lowest; ++dj) {
        for (int di = -1; di <= 1 && lowest; ++di) {
          if (!di && !dj) continue;
          const double zz = value(i + di, j + dj);
          const bool before = dj < 0 || (dj == 0 && di < 0);
          lowest = before ? z < zz : z <= zz;
        }
      }
      if (lowest) found.push_back(refine(h, g.x0_m + i * g.step_m, g.y0_m + j * g.step_m, g.step_m));
    }
  }
  // Candidates refined into the same pocket become one (the lowest).
  std::sort(found.begin(), found.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.z() < b.z(); });
  std::vector<Eigen::Vector3d> merged;
  for (const Eigen::Vector3d& p : found) {
    bool near = false;
    for (const Eigen::Vector3d& q : merged) near = near || (p.head<2>() - q.head<2>()).norm() < merge_m;
    if (!near) merged.push_back(p);
  }
  return merged;
}

}  // namespace packsim::render
