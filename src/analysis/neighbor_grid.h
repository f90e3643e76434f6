// Exact k-nearest-neighbour queries on a uniform cell grid, for dense, fairly uniform point
// sets such as packings. For the 14-nearest queries of a-CNA on 10^6 FCC sites it takes
// ~0.5 us per query against ~2.5 us for the k-d tree of analysis/neighbor_index.h (same
// machine); use the k-d tree for radius searches or very uneven sets.
//
// The answer is the same as NeighborIndex::nearest_of: the k smallest (squared distance,
// index) pairs, i excluded. A query first scans the 5 x 5 x 5 cells around the point for
// points within a radius guessed from the density (the block reaches that far); when fewer
// than k are there, it scans the cells meeting a sphere grown until k points are inside. A
// sparse region or an outlier costs time, never correctness.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace packsim {

class NeighborGrid {
 public:
  // The first search radius and the cell edge come from the density of the occupied cells,
  // so that the first search usually finds a point's `typical_k` nearest neighbours.
  explicit NeighborGrid(const std::vector<Eigen::Vector3d>& points_m, int typical_k = 14);

  int size() const { return static_cast<int>(id_.size()); }
  double cell_m() const { return cell_m_; }

  // The k nearest points to point i (i excluded), nearest first: indices, squared distances
  // and, when `deltas_m` is not null, the vectors from point i to them. Returns k, or fewer
  // when the set holds at most k points. Allocates nothing for k <= 64.
  int nearest_of(int i, int k, int* indices, double* dist2_m2,
                 Eigen::Vector3d* deltas_m = nullptr) const;

  // The points in cell order (a permutation of 0..size()-1): walking it keeps each query's
  // cells in cache.
  const std::vector<int>& spatial_order() const { return id_; }

 private:
  Eigen::Vector3d lo_m_{0, 0, 0};
  double cell_m_ = 1.0;
  double inv_cell_ = 1.0;
  int n_[3] = {1, 1, 1};
  double guess_dist2_m2_ = 0;            // first search radius, squared
  double whole_dist2_m2_ = 0;            // a squared radius that reaches every point
  std::vector<int> start_;               // first slot of each cell, plus the end
  std::vector<double> x_m_, y_m_, z_m_;  // the points in cell order, by coordinate
  std::vector<int> id_;                  // original index of each slot
  std::vector<int> slot_;                // slot of each original index

  int cell_coord(double x, int axis) const;
  double dist2(int slot, const Eigen::Vector3d& p) const {
    const double dx = x_m_[slot] - p.x(), dy = y_m_[slot] - p.y(), dz = z_m_[slot] - p.z();
    return dx * dx + dy * dy + dz * dz;
  }
};

}  // namespace packsim
