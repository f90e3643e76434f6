// A tree of oriented bounding boxes over a fixed point set, for the convex hull's queries:
// which points lie within a distance of a plane (a face's members), whether any lies beyond
// a plane (does a plane support the set?), and which lie within a distance of a point
// (coincident copies). A query opens only the boxes its slab, half-space or ball reaches, so
// the thin slabs and small balls the hull asks about cost O(log n + answers) instead of a
// scan of every point. Each box is aligned with its points' principal axes: points on a
// curved wall (a cylinder's rim, a sphere) fill a box that hugs the wall, thick only by the
// wall's curvature, where an axis-aligned box of a run of rim points sticks out of the rim by
// its own length and makes a plane tangent to the rim open ~sqrt(n) boxes. Each point that
// a box lets through is tested with the very expression a scan would use, so the answers
// are exactly a scan's: the boxes only prune, with a margin far above round-off.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace packsim {

class PointTree {
 public:
  // Keeps a reference: `points` must outlive the tree and stay unchanged.
  explicit PointTree(const std::vector<Eigen::Vector3d>& points);

  // Indices of the points p with |normal.dot(p) - offset| <= tolerance, ascending.
  std::vector<int> near_plane(const Eigen::Vector3d& normal, double offset, double tolerance) const;
  // Whether some point p has normal.dot(p) - offset > limit.
  bool any_above(const Eigen::Vector3d& normal, double offset, double limit) const;
  // Indices of the points p with (p - centre).norm() <= radius, ascending.
  std::vector<int> within(const Eigen::Vector3d& centre, double radius) const;

 private:
  struct Node {
    Eigen::Matrix3d axes;          // rows: the box's orthonormal axes
    Eigen::Vector3d centre, half;  // the box's centre and half-widths along those axes
    int begin, end;                // its points: order_[begin, end)
    int left = -1, right = -1;     // children, or -1 for a leaf
  };
  // normal.dot(p) - offset, with the margin by which a box's bound of it is widened.
  struct Height {
    Eigen::Vector3d normal;
    double offset, margin;
  };
  int build(int begin, int end);
  Height height(const Eigen::Vector3d& normal, double offset) const;
  // The range of the height over a node's box, widened by the margin.
  static double upper(const Node& node, const Height& h);
  static double lower(const Node& node, const Height& h);

  const std::vector<Eigen::Vector3d>& points_;
  std::vector<int> order_;  // point indices, grouped by node
  std::vector<Node> nodes_;
  double scale_m_ = 0.0;    // the largest |p|_1, which bounds the round-off of every dot product
};

}  // namespace packsim
