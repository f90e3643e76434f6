// Neighbour queries over a fixed point set: k nearest neighbours and fixed-radius searches on
// a nanoflann k-d tree (Blanco & Rai, https://github.com/jlblancoc/nanoflann), built once in
// the constructor. Queries are const and safe to run from several threads at once.
//
// Ties are broken by index: the k nearest are the k smallest (squared distance, index) pairs,
// so a query's answer depends only on the points, not on how the tree happened to split them.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

namespace packsim {

class NeighborIndex {
 public:
  // Takes the points by value: std::move them in to avoid the copy.
  explicit NeighborIndex(std::vector<Eigen::Vector3d> points_m);
  ~NeighborIndex();
  NeighborIndex(NeighborIndex&&) noexcept;
  NeighborIndex& operator=(NeighborIndex&&) noexcept;
  NeighborIndex(const NeighborIndex&) = delete;
  NeighborIndex& operator=(const NeighborIndex&) = delete;

  int size() const;
  const std::vector<Eigen::Vector3d>& points_m() const;

  // The k nearest points to point i, i itself excluded, nearest first, into indices[0..k) and
  // their squared distances into dist2_m2[0..k). Returns how many were found: k, or fewer
  // when the set holds at most k points. Other points at i's exact position are neighbours.
  int nearest_of(int i, int k, int* indices, double* dist2_m2) const;
  // The same around an arbitrary point q (nothing excluded).
  int nearest(const Eigen::Vector3d& q, int k, int* indices, double* dist2_m2) const;

  // Every point within radius_m of q (distance <= radius_m), in increasing index order.
  // `out` is cleared first; reuse it across calls to avoid allocations.
  void within(const Eigen::Vector3d& q, double radius_m, std::vector<int>& out) const;

  // The points in the tree's leaf order: neighbours in space are close in this list, so
  // walking it keeps the tree and the points in cache. A permutation of 0..size()-1.
  const std::vector<int>& spatial_order() const { return spatial_order_; }

 private:
  // The points live inside Tree, on the heap, so the tree's reference to them survives moves.
  struct Tree;
  std::unique_ptr<Tree> tree_;
  std::vector<int> spatial_order_;
};

}  // namespace packsim
