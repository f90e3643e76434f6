// The potential-energy landscape of one more sphere (paper Fig. 3b): dropped at (x, y) onto
// the bed and the walls, it comes to rest at the lowest centre height where it touches
// something without overlapping anything: the largest of the contact heights,
//   sphere i (centre c_i, radius r_i) at horizontal distance rho < r_i + r:
//       z_i + sqrt((r_i + r)^2 - rho^2)
//   a wall with inward normal n (n_z > 0) and offset o, keeping n.p >= o + r:
//       (o + r - n_x x - n_y y) / n_z
// A wall with n_z <= 0 (vertical, overhanging) bounds no height: it rules (x, y) out where
// the sphere would cross it. So does a resting centre above the rim. Its energy is m g z, so
// the height is the energy in units of m g. Convex containers only: their walls are planes.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "geometry/container.h"
#include "io/snapshot.h"

namespace packsim::render {

class RestingHeight {
 public:
  // `radius_m`: the new sphere's. Spheres of the snapshot only (cubes are left out).
  RestingHeight(const Snapshot& bed, const Container& container, double radius_m);
  // Centre height of the resting sphere, or nothing where it cannot be (x, y) (outside a
  // vertical wall, or at rest above the rim).
  std::optional<double> at(double x_m, double y_m) const;
  // The highest contact with a particle alone (walls ignored); -infinity where none is near.
  double on_particles_m(double x_m, double y_m) const;
  double radius_m() const { return radius_m_; }

 private:
  struct Ball {
    double x, y, z, r;
  };
  std::vector<Ball> balls_;
  // Balls binned by (x, y) in square cells of cell_m, so a query looks at 3 x 3 cells.
  double cell_m_ = 1, x0_ = 0, y0_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> cells_;
  std::vector<Plane> walls_;
  double rim_m_ = 0;
  double radius_m_ = 0;
};

struct LandscapeGrid {
  double x0_m = 0, y0_m = 0, step_m = 1;  // node (i, j) at (x0 + i step, y0 + j step)
  int nx = 0, ny = 0;
  std::vector<double> z_m;  // nx * ny, i fastest; NaN where the sphere cannot be
  double at(int i, int j) const { return z_m[std::size_t(j) * nx + i]; }
};

// Samples the heights on a grid over [lo, hi] (x, y) with `step_m` spacing.
LandscapeGrid sample_landscape(const RestingHeight& h, const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m,
                               double step_m);

// Local minima: grid nodes lower than their 8 neighbours (a place the sphere cannot be counts
// as higher, so minima against a vertical wall are found), each refined by pattern search
// on the exact heights to 1e-4 of the grid step, then merged within `merge_m`. Nodes on the
// grid's border are not candidates (their minimum may lie outside). (x, y, z) each.
std::vector<Eigen::Vector3d> landscape_minima(const RestingHeight& h, const LandscapeGrid& grid, double merge_m);

}  // namespace packsim::render
