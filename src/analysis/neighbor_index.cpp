#include "analysis/neighbor_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <nanoflann.hpp>

namespace packsim {

namespace {

using Eigen::Vector3d;

// nanoflann reads the points through this adaptor.
struct PointCloud {
  const std::vector<Vector3d>* points = nullptr;
  size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(size_t i, size_t dim) const { return (*points)[i][static_cast<int>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<double, PointCloud, double, uint32_t>, PointCloud, 3, uint32_t>;

// Leaf size: nanoflann's default is 10; a little more suits the 10-30-neighbour queries of
// packings. Not tuned beyond that (a-CNA uses NeighborGrid).
constexpr size_t kLeafSize = 12;

// The k smallest (squared distance, index) pairs, optionally skipping one index; caller-owned
// arrays, so a query allocates nothing. nanoflann only offers a point when its distance is
// strictly below worstDist(), so worstDist() is nudged one ulp up once full: a point tied
// with the current worst still reaches addPoint, which orders ties by index.
class KNearest {
 public:
  KNearest(int k, uint32_t skip, int* indices, double* dist2)
      : k_(k), skip_(skip), indices_(indices), dist2_(dist2) {}

  size_t size() const { return static_cast<size_t>(count_); }
  bool full() const { return count_ == k_; }
  double worstDist() const {
    return full() ? std::nextafter(dist2_[k_ - 1], std::numeric_limits<double>::infinity())
                  : std::numeric_limits<double>::infinity();
  }
  bool addPoint(double dist2, uint32_t index) {
    if (index == skip_) return true;
    const int i = static_cast<int>(index);
    if (full() && !less(dist2, i, dist2_[k_ - 1], indices_[k_ - 1])) return true;
    // Insertion sort: k is small (<= ~30).
    int pos = full() ? k_ - 1 : count_++;
    while (pos > 0 && less(dist2, i, dist2_[pos - 1], indices_[pos - 1])) {
      dist2_[pos] = dist2_[pos - 1];
      indices_[pos] = indices_[pos - 1];
      --pos;
    }
    dist2_[pos] = dist2;
    indices_[pos] = i;
    return true;
  }

 private:
  static bool less(double da, int ia, double db, int ib) {
    return da < db || (da == db && ia < ib);
  }
  int k_;
  uint32_t skip_;
  int* indices_;
  double* dist2_;
  int count_ = 0;
};

// Collects every index within a squared radius (inclusive), unsorted.
class WithinRadius {
 public:
  WithinRadius(double radius2, std::vector<int>& out) : radius2_(radius2), out_(out) {}
  size_t size() const { return out_.size(); }
  bool full() const { return true; }
  // One ulp up, as for KNearest: nanoflann offers points strictly below worstDist().
  double worstDist() const {
    return std::nextafter(radius2_, std::numeric_limits<double>::infinity());
  }
  bool addPoint(double dist2, uint32_t index) {
    if (dist2 <= radius2_) out_.push_back(static_cast<int>(index));
    return true;
  }

 private:
  double radius2_;
  std::vector<int>& out_;
};

}  // namespace

struct NeighborIndex::Tree {
  explicit Tree(std::vector<Vector3d> p)
      : points(std::move(p)),
        cloud{&points},
        kd(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize)) {}
  std::vector<Vector3d> points;
  PointCloud cloud;
  KdTree kd;
};

NeighborIndex::NeighborIndex(std::vector<Vector3d> points_m)
    : tree_(std::make_unique<Tree>(std::move(points_m))) {
  // vAcc is nanoflann's public permutation of the points into leaf order.
  spatial_order_.assign(tree_->kd.vAcc.begin(), tree_->kd.vAcc.end());
}

NeighborIndex::~NeighborIndex() = default;
NeighborIndex::NeighborIndex(NeighborIndex&&) noexcept = default;
NeighborIndex& NeighborIndex::operator=(NeighborIndex&&) noexcept = default;

int NeighborIndex::size() const { return static_cast<int>(tree_->points.size()); }

const std::vector<Vector3d>& NeighborIndex::points_m() const { return tree_->points; }

int NeighborIndex::nearest_of(int i, int k, int* indices, double* dist2_m2) const {
  if (k <= 0 || tree_->points.empty()) return 0;
  KNearest result(k, static_cast<uint32_t>(i), indices, dist2_m2);
  tree_->kd.findNeighbors(result, tree_->points[i].data(), nanoflann::SearchParams());
  return static_cast<int>(result.size());
}

int NeighborIndex::nearest(const Vector3d& q, int k, int* indices, double* dist2_m2) const {
  if (k <= 0 || tree_->points.empty()) return 0;
  KNearest result(k, std::numeric_limits<uint32_t>::max(), indices, dist2_m2);
  tree_->kd.findNeighbors(result, q.data(), nanoflann::SearchParams());
  return static_cast<int>(result.size());
}

void NeighborIndex::within(const Vector3d& q, double radius_m, std::vector<int>& out) const {
  out.clear();
  if (tree_->points.empty() || !(radius_m >= 0)) return;
  WithinRadius result(radius_m * radius_m, out);
  tree_->kd.findNeighbors(result, q.data(), nanoflann::SearchParams());
  std::sort(out.begin(), out.end());
}

}  // namespace packsim
