#include "geometry/point_tree.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Eigenvalues>

namespace packsim {

namespace {

using Eigen::Vector3d;

// Points per leaf: testing a leaf's points is cheaper than opening boxes (32 built a hull of
// 10 000 points on a sphere 8 % faster than 8).
constexpr int kLeafSize = 32;
// The boxes prune with this margin, relative to the size of the numbers in a dot product:
// ten thousand times the round-off of computing it (~1e-16 relative), so no point that the
// exact test would accept is ever pruned, and still far below any tolerance a query uses.
constexpr double kPruneMargin = 1e-12;

}  // namespace

PointTree::PointTree(const std::vector<Vector3d>& points) : points_(points), order_(points.size()) {
  std::iota(order_.begin(), order_.end(), 0);
  for (const Vector3d& p : points) scale_m_ = std::max(scale_m_, p.lpNorm<1>());
  if (!points.empty()) build(0, static_cast<int>(points.size()));
}

int PointTree::build(int begin, int end) {
  // The box's axes: the principal axes of its points (eigenvectors of their covariance,
  // largest spread first).
  Vector3d mean = Vector3d::Zero();
  for (int k = begin; k < end; ++k) mean += points_[order_[k]];
  mean /= end - begin;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int k = begin; k < end; ++k) {
    const Vector3d d = points_[order_[k]] - mean;
    covariance += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(covariance);
  // The bounds below hold for any orthonormal axes, so make these orthonormal to round-off
  // (the direct solver's eigenvectors may be less so when eigenvalues nearly coincide).
  Vector3d first = eigen.eigenvectors().col(2).normalized();
  if (!first.allFinite()) first = Vector3d::UnitX();
  const Vector3d rest = eigen.eigenvectors().col(1) - first.dot(eigen.eigenvectors().col(1)) * first;
  const Vector3d second = rest.norm() > 0.5 ? Vector3d(rest.normalized()) : first.unitOrthogonal();
  Eigen::Matrix3d axes;
  axes.row(0) = first.transpose();
  axes.row(1) = second.transpose();
  axes.row(2) = first.cross(second).transpose();
  Vector3d lo = axes * points_[order_[begin]], hi = lo;
  for (int k = begin; k < end; ++k) {
    const Vector3d q = axes * points_[order_[k]];
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{axes, 0.5 * (lo + hi), 0.5 * (hi - lo), begin, end});
  if (end - begin <= kLeafSize) return id;
  // Split at the median along the largest spread.
  const Vector3d along = axes.row(0).transpose();
  const int mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](int a, int b) { return along.dot(points_[a]) < along.dot(points_[b]); });
  const int left = build(begin, mid);
  const int right = build(mid, end);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

PointTree::Height PointTree::height(const Vector3d& normal, double offset) const {
  return Height{normal, offset,
                kPruneMargin * (normal.cwiseAbs().maxCoeff() * scale_m_ + std::abs(offset))};
}

double PointTree::upper(const Node& node, const Height& h) {
  const Vector3d local = node.axes * h.normal;
  return local.dot(node.centre) - h.offset + local.cwiseAbs().dot(node.half) + h.margin;
}

double PointTree::lower(const Node& node, const Height& h) {
  const Vector3d local = node.axes * h.normal;
  return local.dot(node.centre) - h.offset - local.cwiseAbs().dot(node.half) - h.margin;
}

std::vector<int> PointTree::near_plane(const Vector3d& normal, double offset, double tolerance) const {
  const Height h = height(normal, offset);
  std::vector<int> found;
  std::vector<int> stack;
  if (!nodes_.empty()) stack.push_back(0);
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (upper(node, h) < -tolerance || lower(node, h) > tolerance) continue;
    if (node.left >= 0) {
      stack.push_back(node.left);
      stack.push_back(node.right);
      continue;
    }
    for (int k = node.begin; k < node.end; ++k) {
      const int i = order_[k];
      if (std::abs(normal.dot(points_[i]) - offset) <= tolerance) found.push_back(i);
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

bool PointTree::any_above(const Vector3d& normal, double offset, double limit) const {
  const Height h = height(normal, offset);
  std::vector<int> stack;
  if (!nodes_.empty()) stack.push_back(0);
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (upper(node, h) <= limit) continue;
    if (node.left >= 0) {
      // Open the child reaching higher first: a point above the limit is likelier there.
      const bool left_first = upper(nodes_[node.left], h) >= upper(nodes_[node.right], h);
      stack.push_back(left_first ? node.right : node.left);
      stack.push_back(left_first ? node.left : node.right);
      continue;
    }
    for (int k = node.begin; k < node.end; ++k)
      if (normal.dot(points_[order_[k]]) - offset > limit) return true;
  }
  return false;
}

std::vector<int> PointTree::within(const Vector3d& centre, double radius) const {
  const double reach = radius + kPruneMargin * (scale_m_ + radius);
  std::vector<int> found;
  std::vector<int> stack;
  if (!nodes_.empty()) stack.push_back(0);
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    const Vector3d gap = ((node.axes * centre - node.centre).cwiseAbs() - node.half).cwiseMax(0.0);
    if (gap.norm() > reach) continue;
    if (node.left >= 0) {
      stack.push_back(node.left);
      stack.push_back(node.right);
      continue;
    }
    for (int k = node.begin; k < node.end; ++k) {
      const int i = order_[k];
      if ((points_[i] - centre).norm() <= radius) found.push_back(i);
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace packsim
