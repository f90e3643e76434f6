#include "analysis/bulk_solid_fraction.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace packsim {

namespace {

// Inside the rounded box of half extents `half` and rounding r, in its body frame.
bool inside_rounded_box(const Eigen::Vector3d& q, const Eigen::Vector3d& half, double r) {
  const Eigen::Vector3d outside = (q.cwiseAbs() - (half - Eigen::Vector3d::Constant(r))).cwiseMax(0.0);
  return outside.squaredNorm() <= r * r;
}

}  // namespace

double solid_fraction_in(const Snapshot& packing, const Aabb& region_m, double rounding_m, double cell_m) {
  const Eigen::Vector3d extent = region_m.hi - region_m.lo;
  if (!(extent.minCoeff() > 0) || !(cell_m > 0)) return 0;
  // Grid point k sits at lo + (k + 1/2) cell along each axis.
  const Eigen::Array3i cells = (extent / cell_m).array().floor().cast<int>().max(1);
  long long covered = 0;
  for (const ParticleRecord& p : packing.particles) {
    const bool sphere = p.radius_m > 0;
    const double reach = sphere ? p.radius_m : p.half_extents_m.norm();
    const Eigen::Matrix3d to_body = p.orientation.normalized().toRotationMatrix().transpose();
    Eigen::Array3i from, to;
    for (int a = 0; a < 3; ++a) {
      from[a] = std::max(0, int(std::floor((p.position_m[a] - reach - region_m.lo[a]) / cell_m - 0.5)));
      to[a] = std::min(cells[a] - 1, int(std::ceil((p.position_m[a] + reach - region_m.lo[a]) / cell_m - 0.5)));
    }
    for (int i = from[0]; i <= to[0]; ++i) {
      for (int j = from[1]; j <= to[1]; ++j) {
        for (int k = from[2]; k <= to[2]; ++k) {
          const Eigen::Vector3d x = region_m.lo + cell_m * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
          const Eigen::Vector3d rel = x - p.position_m;
          const bool in = sphere ? rel.squaredNorm() <= p.radius_m * p.radius_m
                                 : inside_rounded_box(to_body * rel, p.half_extents_m, rounding_m);
          covered += in ? 1 : 0;
        }
      }
    }
  }
  return double(covered) / (double(cells[0]) * double(cells[1]) * double(cells[2]));
}

std::optional<Aabb> bulk_region(const Snapshot& packing, const Aabb& inner_m, double size_m) {
  const Eigen::Vector3d span = inner_m.hi - inner_m.lo;
  const int per_layer = std::max(1, int(std::lround(span.x() * span.y() / (size_m * size_m))));
  if (int(packing.particles.size()) < per_layer) return std::nullopt;
  std::vector<double> z;
  for (const ParticleRecord& p : packing.particles) z.push_back(p.position_m.z());
  std::sort(z.begin(), z.end(), std::greater<double>());
  double top = 0;
  for (int i = 0; i < per_layer; ++i) top += z[size_t(i)];
  top /= per_layer;
  Aabb region;
  region.lo = inner_m.lo + Eigen::Vector3d(size_m, size_m, size_m);
  region.hi = Eigen::Vector3d(inner_m.hi.x() - size_m, inner_m.hi.y() - size_m, top - size_m);
  if (region.hi.z() - region.lo.z() < size_m || region.hi.x() <= region.lo.x() || region.hi.y() <= region.lo.y()) {
    return std::nullopt;
  }
  return region;
}

}  // namespace packsim
