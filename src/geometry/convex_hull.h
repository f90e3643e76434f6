// Convex hull of a point set as its face planes (outward normals here, unlike Plane's inward
// convention, because a hull has no inside yet). qhull finds the facets in O(n log n)
// expected; a face is then every point within 1e-9 of the extent of a plane through three of
// them that has no point beyond it, coplanar facets merged to that tolerance. 10 000 points
// take well under a second (docs/performance.md, "Building containers").
#pragma once

#include <vector>

#include <Eigen/Core>

#include "geometry/triangle_mesh.h"

namespace packsim {

// Distances below this fraction of the point set's extent (its largest side along x, y or z)
// count as zero: far above the round-off of the plane fits (~1e-16 relative), far below any
// wall a user means.
constexpr double kHullRelativeTolerance = 1e-9;

// The faces come in a fixed order, the same for the same points every time: by the first
// triple (i < j < k, in index order) of their points that spans them.
struct HullFace {
  Eigen::Vector3d outward_normal;  // unit
  double offset_m;                 // outward_normal.dot(p) == offset_m on the face
  std::vector<int> vertices;       // indices of the input points on this face, ascending
};

// Throws GeometryError(key "container.vertices") when the points do not span a volume
// (fewer than 4 points, all collinear or coplanar, or a relative thickness below 1e-9), and
// std::runtime_error if qhull fails on points that do (an internal failure).
std::vector<HullFace> convex_hull_faces(const std::vector<Eigen::Vector3d>& points);

// Indices of the hull's corners: points on three or more faces (so not the points inside a
// face or an edge), keeping only the first of coincident copies.
std::vector<int> hull_corner_indices(const std::vector<Eigen::Vector3d>& points,
                                     const std::vector<HullFace>& faces);

// The hull as a closed mesh of outward-facing triangles (each face fanned over its corners,
// counter-clockwise seen from outside). Vertices are the input points, unused ones included,
// so indices match `points`. Throws like convex_hull_faces.
TriangleMesh convex_hull_mesh(const std::vector<Eigen::Vector3d>& points);

}  // namespace packsim
