#include "analysis/voronoi_packing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <voro++.hh>

namespace packsim {

namespace {

using Eigen::Vector3d;

// Voro++ sorts particles into blocks; about five per block is its documented sweet spot.
constexpr double kParticlesPerBlock = 5.0;
// Mesh containers: the bounding box is widened by this many particle sizes, so that no
// centre lies on its faces (Voro++ drops particles outside its box).
constexpr double kBoxPadding = 1e-9;

bool is_cube(const ParticleRecord& p) { return p.half_extents_m.maxCoeff() > 0; }

double volume_m3(const ParticleRecord& p) {
  if (is_cube(p)) return 8 * p.half_extents_m.prod();
  return 4.0 / 3.0 * M_PI * p.radius_m * p.radius_m * p.radius_m;
}

// Half extent of a particle along z: the radius, or the highest corner of a rotated box.
double half_height_m(const ParticleRecord& p) {
  if (!is_cube(p)) return p.radius_m;
  const Eigen::Matrix3d rot = p.orientation.normalized().toRotationMatrix();
  return rot.row(2).cwiseAbs().dot(p.half_extents_m);
}

// Particle size: a sphere's diameter, a box's longest edge. The largest is the length unit
// handed to Voro++.
double size_m(const ParticleRecord& p) {
  return is_cube(p) ? 2 * p.half_extents_m.maxCoeff() : 2 * p.radius_m;
}

}  // namespace

std::array<int, 3> voronoi_blocks(const Eigen::Vector3d& extent, int particles) {
  // Blocks of ~5 particles: the box's volume shared out over the axes that are long enough for
  // a block, round(extent * per_length) >= 1 of them. An axis too short for one gets one and
  // leaves the whole share to the others; else a flat box (point particles on one level, whose
  // top plane is their level) got a grid as fine as its thickness over its whole area:
  // ~(n / 5 / thickness)^(2/3) blocks, 2 x 10^7 and gigabytes for 1 000 points (found by
  // fuzz_dump).
  std::array<int, 3> blocks{1, 1, 1};
  bool one[3] = {false, false, false};
  const double wanted = particles / kParticlesPerBlock;
  for (int pass = 0; pass < 3; ++pass) {
    double volume = 1;
    int axes = 0;
    for (int a = 0; a < 3; ++a)
      if (!one[a]) volume *= extent[a], ++axes;
    if (axes == 0 || !(volume > 0) || !std::isfinite(volume)) break;
    const double per_length = std::pow(wanted / volume, 1.0 / axes);
    bool dropped = false;
    for (int a = 0; a < 3; ++a) {
      if (one[a]) continue;
      const double count = std::round(extent[a] * per_length);
      if (!(count >= 1)) one[a] = dropped = true;
      blocks[a] = static_cast<int>(std::clamp(count, 1.0, 1e4));
    }
    if (!dropped) break;
    for (int a = 0; a < 3; ++a)
      if (!one[a]) blocks[a] = 1;
  }
  return blocks;
}

std::vector<double> voronoi_local_packing_fraction(const Snapshot& packing,
                                                   const Container& container) {
  const std::vector<ParticleRecord>& particles = packing.particles;
  const int n = static_cast<int>(particles.size());
  std::vector<double> fraction(n, std::numeric_limits<double>::quiet_NaN());
  if (n == 0) return fraction;

  // Which particles take part: all, except centres outside a convex container's walls.
  std::vector<bool> inside(n, true);
  if (container.is_convex())
    for (int i = 0; i < n; ++i)
      for (const Plane& w : container.wall_planes())
        if (w.distance_m(particles[i].position_m) < 0) inside[i] = false;

  // Length unit, origin, top cut and bounding box.
  double unit_m = 0;
  double top_m = -std::numeric_limits<double>::infinity();
  Vector3d lo = container.bounds_m().lo, hi = container.bounds_m().hi;
  for (int i = 0; i < n; ++i) {
    if (!inside[i]) continue;
    const ParticleRecord& p = particles[i];
    unit_m = std::max(unit_m, size_m(p));
    top_m = std::max(top_m, p.position_m.z() + half_height_m(p));
    lo = lo.cwiseMin(p.position_m);
    hi = hi.cwiseMax(p.position_m);
  }
  if (top_m == -std::numeric_limits<double>::infinity()) return fraction;  // none inside
  if (!(unit_m > 0)) unit_m = std::max((hi - lo).maxCoeff(), 1e-300);      // point particles
  hi.z() = top_m;
  const Vector3d origin = lo;
  // Scaled coordinates: (p - origin) / unit. Voro++'s tolerances are absolute (1e-11).
  auto scaled = [&](const Vector3d& p) -> Vector3d { return (p - origin) / unit_m; };
  const Vector3d box_lo = scaled(lo) - Vector3d::Constant(kBoxPadding);
  const Vector3d box_hi = scaled(hi) + Vector3d::Constant(kBoxPadding);

  const Vector3d extent = box_hi - box_lo;
  const std::array<int, 3> blocks = voronoi_blocks(extent, n);
  voro::container cells(box_lo.x(), box_hi.x(), box_lo.y(), box_hi.y(), box_lo.z(), box_hi.z(),
                        blocks[0], blocks[1], blocks[2], false, false, false, 8);

  // Cutting planes. Voro++'s wall_plane(n, a) keeps x . n < a with n outward; a Plane keeps
  // n_in . p >= offset, i.e. (-n_in) . x <= -(offset - n_in . origin) / unit when scaled.
  struct Cut {
    Vector3d outward;
    double a;
  };
  std::vector<Cut> cuts;
  if (container.is_convex())
    for (const Plane& w : container.wall_planes())
      cuts.push_back({-w.normal, -(w.offset_m - w.normal.dot(origin)) / unit_m});
  cuts.push_back({Vector3d(0, 0, 1), (top_m - origin.z()) / unit_m});
  // Voro++ takes at most voro::max_wall_size walls (2 048, a constant of the installed
  // library) and ends the program past it. Up to it the cuts are Voro++'s own walls; past it
  // (a cylinder of more than 2 046 sides) each computed cell is cut here instead, with the
  // plane Voro++'s wall_plane would cut it by: the same cells, cut in another order, so
  // equal to round-off rather than bit for bit.
  const bool voro_walls = cuts.size() <= static_cast<size_t>(voro::max_wall_size);
  // The container holds pointers to the walls: reserve so they do not move.
  std::vector<voro::wall_plane> walls;
  walls.reserve(cuts.size());
  if (voro_walls)
    for (const Cut& c : cuts) walls.emplace_back(c.outward.x(), c.outward.y(), c.outward.z(), c.a);
  for (voro::wall_plane& w : walls) cells.add_wall(w);
  // Cuts a computed cell of a particle at q (scaled) by every plane; false when none is left.
  auto cut_here = [&](voro::voronoicell& cell, const Vector3d& q) {
    for (const Cut& c : cuts)
      if (!cell.plane(c.outward.x(), c.outward.y(), c.outward.z(), 2 * (c.a - c.outward.dot(q)))) return false;
    return true;
  };

  // Particles go in by snapshot index, which Voro++ hands back as the cell id.
  for (int i = 0; i < n; ++i) {
    if (!inside[i]) continue;
    const Vector3d q = scaled(particles[i].position_m);
    cells.put(i, q.x(), q.y(), q.z());
  }
  voro::c_loop_all loop(cells);
  voro::voronoicell cell;
  const double unit3 = unit_m * unit_m * unit_m;
  if (loop.start()) do {
      if (!cells.compute_cell(cell, loop)) continue;
      const int i = loop.pid();
      if (!voro_walls && !cut_here(cell, scaled(particles[i].position_m))) continue;
      const double cell_m3 = cell.volume() * unit3;
      if (cell_m3 > 0) fraction[i] = volume_m3(particles[i]) / cell_m3;
    } while (loop.inc());
  return fraction;
}

}  // namespace packsim
