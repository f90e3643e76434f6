#include "analysis/overlap_audit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "analysis/neighbor_index.h"

namespace packsim {

namespace {

using Eigen::Vector3d;

bool is_cube(const ParticleRecord& p) { return p.half_extents_m.maxCoeff() > 0; }

// Walls as the header describes them, for one container.
class WallGauge {
 public:
  WallGauge(const Container& container, double d_m)
      : container_(container),
        rim_m_(container.rim_height_m()),
        // "Just under the rim": far below any particle size, far above round-off.
        below_rim_m_(container.rim_height_m() - 1e-6 * d_m) {}

  // Signed clearance of a point from the walls, positive inside.
  double clearance_m(const Vector3d& q) const {
    const double distance = container_.wall_distance_m(q);
    if (container_.is_convex() || q.z() < rim_m_) return distance;
    return over_opening(q) ? std::abs(distance) : -std::abs(distance);
  }

  // Escape test for a centre.
  bool escaped(const Vector3d& c, double d_m) const {
    if (c.z() > rim_m_ + d_m) return true;
    if (container_.is_convex() || c.z() < rim_m_) return container_.wall_distance_m(c) < 0;
    return !over_opening(c);
  }

 private:
  bool over_opening(const Vector3d& q) const {
    return container_.wall_distance_m(Vector3d(q.x(), q.y(), below_rim_m_)) >= 0;
  }
  const Container& container_;
  double rim_m_;
  double below_rim_m_;
};

// Least wall clearance of a particle's surface: sphere centre minus radius, or the least
// clearance of the outer box's eight corners.
double wall_gap_m(const ParticleRecord& p, const WallGauge& walls) {
  if (!is_cube(p)) return walls.clearance_m(p.position_m) - p.radius_m;
  const Eigen::Matrix3d rot = p.orientation.normalized().toRotationMatrix();
  double gap = std::numeric_limits<double>::infinity();
  for (int corner = 0; corner < 8; ++corner) {
    const Vector3d local((corner & 1) ? p.half_extents_m.x() : -p.half_extents_m.x(),
                         (corner & 2) ? p.half_extents_m.y() : -p.half_extents_m.y(),
                         (corner & 4) ? p.half_extents_m.z() : -p.half_extents_m.z());
    gap = std::min(gap, walls.clearance_m(p.position_m + rot * local));
  }
  return gap;
}

}  // namespace

OverlapAudit audit_overlaps(const Snapshot& packing, const Container& container, double d_m,
                            double touch_tolerance_d) {
  if (!(d_m > 0))
    throw std::invalid_argument("audit_overlaps: d must be > 0 m (got " + std::to_string(d_m) +
                                ")");
  if (!(touch_tolerance_d >= 0))
    throw std::invalid_argument("audit_overlaps: touch tolerance must be >= 0 d (got " +
                                std::to_string(touch_tolerance_d) + ")");
  const std::vector<ParticleRecord>& particles = packing.particles;
  const int n = static_cast<int>(particles.size());
  OverlapAudit audit;
  audit.escaped_flags.assign(n, false);
  audit.touching_wall.assign(n, false);

  // Walls and escape, particle by particle.
  const WallGauge walls(container, d_m);
  for (int i = 0; i < n; ++i) {
    const ParticleRecord& p = particles[i];
    const double gap = wall_gap_m(p, walls);
    audit.touching_wall[i] = gap < touch_tolerance_d * d_m;
    audit.escaped_flags[i] = walls.escaped(p.position_m, d_m);
    if (audit.escaped_flags[i]) {
      ++audit.escaped;
    } else if (-gap / d_m > audit.max_wall_overlap_d) {
      audit.max_wall_overlap_d = -gap / d_m;
      audit.max_wall_overlap_particle = i;
    }
  }

  // Sphere pairs: two spheres overlap only closer than r_i + r_max, so one radius search
  // per sphere over a k-d tree of the sphere centres finds every overlapping pair.
  std::vector<int> sphere;  // snapshot index of each tree point
  std::vector<Vector3d> centres;
  double r_max = 0;
  for (int i = 0; i < n; ++i) {
    if (is_cube(particles[i])) continue;
    sphere.push_back(i);
    centres.push_back(particles[i].position_m);
    r_max = std::max(r_max, particles[i].radius_m);
  }
  const NeighborIndex index(std::move(centres));
  std::vector<int> near;
  for (int a = 0; a < index.size(); ++a) {
    const ParticleRecord& pa = particles[sphere[a]];
    index.within(pa.position_m, pa.radius_m + r_max, near);
    for (int b : near) {
      if (b <= a) continue;  // each pair once, and not with itself
      const ParticleRecord& pb = particles[sphere[b]];
      const double overlap_d =
          (pa.radius_m + pb.radius_m - (pa.position_m - pb.position_m).norm()) / d_m;
      if (overlap_d > audit.max_overlap_d) {
        audit.max_overlap_d = overlap_d;
        audit.max_overlap_pair = {sphere[a], sphere[b]};
      }
    }
  }
  return audit;
}

}  // namespace packsim
