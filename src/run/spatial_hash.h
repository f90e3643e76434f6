// SpatialHash: integer ids at points on a uniform grid, for "which ids lie within r of p"
// queries that read the cells the ball touches (27 when r is at most the cell edge). Used by the freezer for the
// frozen set (thousands of ids) and for the unsettled set (a few dozen), so each query costs
// what lies near p, not what the pile holds.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

namespace packsim {

class SpatialHash {
 public:
  explicit SpatialHash(double cell_m) : cell_m_(cell_m) {}

  void insert(int id, const Eigen::Vector3d& p) { cells_[key(cell_of(p))].push_back(id); }

  void erase(int id, const Eigen::Vector3d& p) {
    auto it = cells_.find(key(cell_of(p)));
    if (it == cells_.end()) return;
    auto& ids = it->second;
    ids.erase(std::remove(ids.begin(), ids.end(), id), ids.end());
    if (ids.empty()) cells_.erase(it);
  }

  void clear() { cells_.clear(); }
  bool empty() const { return cells_.empty(); }

  // Calls visit(id) for every id in the cells that the ball of radius r around p touches: a
  // superset of the ids within r of p, in an order that callers must not depend on.
  template <class Visit>
  void for_each_near(const Eigen::Vector3d& p, double r_m, Visit visit) const {
    if (cells_.empty()) return;
    const Eigen::Vector3d span(r_m, r_m, r_m);
    const Eigen::Array3i lo = cell_of(p - span), hi = cell_of(p + span);
    for (int i = lo.x(); i <= hi.x(); ++i)
      for (int j = lo.y(); j <= hi.y(); ++j)
        for (int k = lo.z(); k <= hi.z(); ++k) {
          auto it = cells_.find(key(Eigen::Array3i(i, j, k)));
          if (it == cells_.end()) continue;
          for (int id : it->second) visit(id);
        }
  }

 private:
  // 2^20 cells per axis, far beyond any container measured in particle sizes.
  static constexpr std::int64_t kAxisCells = 1 << 20;

  Eigen::Array3i cell_of(const Eigen::Vector3d& p) const {
    return Eigen::Array3i(axis_cell(p.x()), axis_cell(p.y()), axis_cell(p.z()));
  }
  // The cell index along one axis, held to the grid: a body that has blown up (a huge or
  // non-finite coordinate, which the run loop then reports) must not overflow the index.
  int axis_cell(double x_m) const {
    const double c = std::floor(x_m / cell_m_);
    constexpr double lo = -double(kAxisCells / 2), hi = double(kAxisCells / 2 - 1);
    return c >= lo ? (c <= hi ? int(c) : int(hi)) : int(lo);  // NaN goes to lo
  }
  static std::int64_t key(const Eigen::Array3i& c) {
    return ((c.x() + kAxisCells / 2) * kAxisCells + (c.y() + kAxisCells / 2)) * kAxisCells + (c.z() + kAxisCells / 2);
  }

  double cell_m_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

}  // namespace packsim
