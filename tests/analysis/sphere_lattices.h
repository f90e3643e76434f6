// Synthetic sphere packings for the analysis tests, generated in the test (no fixtures):
// perfect FCC, HCP and BCC blocks, the 13-sphere icosahedron, Gaussian noise, and random
// sequential addition of hard spheres.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

namespace packsim::test {

using Eigen::Vector3d;

// FCC with nearest-neighbour distance d: cells x cells x cells cubic cells of edge sqrt(2) d,
// 4 sites per cell, plus the sites on the far faces so the block is a closed cube of
// (2 cells + 1)^3 / 2 (rounded up) sites. Origin at `origin`.
inline std::vector<Vector3d> fcc_block(double d, int cells,
                                       const Vector3d& origin = Vector3d::Zero()) {
  const double half = std::sqrt(2.0) * d / 2;  // half the cubic lattice constant
  std::vector<Vector3d> out;
  for (int i = 0; i <= 2 * cells; ++i)
    for (int j = 0; j <= 2 * cells; ++j)
      for (int k = 0; k <= 2 * cells; ++k)
        if ((i + j + k) % 2 == 0) out.push_back(origin + half * Vector3d(i, j, k));
  return out;
}

// HCP with nearest-neighbour distance d: `layers` triangular layers of n x n sites (a rhombus),
// stacked ABAB... with layer spacing sqrt(2/3) d (ideal c/a).
inline std::vector<Vector3d> hcp_block(double d, int n, int layers) {
  const Vector3d a1(d, 0, 0), a2(d / 2, std::sqrt(3.0) / 2 * d, 0);
  const Vector3d b_shift = (a1 + a2) / 3;  // B sites over the centres of A triangles
  const double dz = std::sqrt(2.0 / 3.0) * d;
  std::vector<Vector3d> out;
  for (int l = 0; l < layers; ++l)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        out.push_back(i * a1 + j * a2 + (l % 2 ? b_shift : Vector3d::Zero()) +
                      Vector3d(0, 0, l * dz));
  return out;
}

// BCC with lattice constant a: cells^3 cubic cells, corners (cells+1)^3 plus centres cells^3.
inline std::vector<Vector3d> bcc_block(double a, int cells) {
  std::vector<Vector3d> out;
  for (int i = 0; i <= cells; ++i)
    for (int j = 0; j <= cells; ++j)
      for (int k = 0; k <= cells; ++k) {
        out.push_back(a * Vector3d(i, j, k));
        if (i < cells && j < cells && k < cells)
          out.push_back(a * Vector3d(i + 0.5, j + 0.5, k + 0.5));
      }
  return out;
}

// A centre at the origin and the 12 vertices of an icosahedron at distance r from it:
// cyclic permutations of (0, +-1, +-phi), scaled.
inline std::vector<Vector3d> icosahedral_cluster(double r) {
  const double phi = (1 + std::sqrt(5.0)) / 2;
  const double s = r / std::sqrt(1 + phi * phi);
  std::vector<Vector3d> out{Vector3d::Zero()};
  for (double u : {-1.0, 1.0})
    for (double v : {-phi, phi}) {
      out.push_back(s * Vector3d(0, u, v));
      out.push_back(s * Vector3d(u, v, 0));
      out.push_back(s * Vector3d(v, 0, u));
    }
  return out;
}

// Each coordinate displaced by N(0, sigma^2), from a seeded generator.
inline std::vector<Vector3d> with_noise(std::vector<Vector3d> points, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, sigma);
  for (Vector3d& p : points) p += Vector3d(normal(rng), normal(rng), normal(rng));
  return points;
}

// Random sequential addition of hard spheres of diameter d into the box [0, side]^3 (centres
// anywhere in the box), until `target_fraction` of the box volume is filled with sphere
// volume or max_attempts tries have been made. Overlap tests over a cell grid of edge d.
inline std::vector<Vector3d> random_sequential_addition(double d, double side,
                                                        double target_fraction, long max_attempts,
                                                        unsigned seed) {
  const int cells = std::max(1, static_cast<int>(side / d));
  const double cell = side / cells;
  auto key = [cells](int i, int j, int k) {
    return (static_cast<long>(i) * cells + j) * cells + k;
  };
  std::unordered_map<long, std::vector<int>> grid;
  std::vector<Vector3d> out;
  const double sphere_volume = M_PI * d * d * d / 6;
  const double target_count = target_fraction * side * side * side / sphere_volume;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, side);
  for (long attempt = 0; attempt < max_attempts && out.size() < target_count; ++attempt) {
    const Vector3d p(uniform(rng), uniform(rng), uniform(rng));
    const int ci = std::min(cells - 1, static_cast<int>(p.x() / cell));
    const int cj = std::min(cells - 1, static_cast<int>(p.y() / cell));
    const int ck = std::min(cells - 1, static_cast<int>(p.z() / cell));
    bool free = true;
    for (int i = std::max(0, ci - 1); free && i <= std::min(cells - 1, ci + 1); ++i)
      for (int j = std::max(0, cj - 1); free && j <= std::min(cells - 1, cj + 1); ++j)
        for (int k = std::max(0, ck - 1); free && k <= std::min(cells - 1, ck + 1); ++k) {
          auto it = grid.find(key(i, j, k));
          if (it == grid.end()) continue;
          for (int q : it->second)
            if ((out[q] - p).squaredNorm() < d * d) {
              free = false;
              break;
            }
        }
    if (!free) continue;
    grid[key(ci, cj, ck)].push_back(static_cast<int>(out.size()));
    out.push_back(p);
  }
  return out;
}

// Number of other points within `radius` of point i (brute force; test sizes only).
inline int neighbours_within(const std::vector<Vector3d>& points, size_t i, double radius) {
  int count = 0;
  for (size_t j = 0; j < points.size(); ++j)
    if (j != i && (points[j] - points[i]).norm() <= radius) ++count;
  return count;
}

}  // namespace packsim::test
