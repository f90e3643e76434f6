#include "geometry/convex_hull.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "geometry/geometry_error.h"
#include "geometry/mesh_queries.h"

namespace packsim {
namespace {

using Eigen::Vector3d;

std::vector<Vector3d> unit_cube() {
  std::vector<Vector3d> v;
  for (double z : {0.0, 1.0})
    for (double y : {0.0, 1.0})
      for (double x : {0.0, 1.0}) v.emplace_back(x, y, z);
  return v;
}

// Every point is on or behind every face, and each face's listed vertices lie on it.
void expect_valid_hull(const std::vector<Vector3d>& points, const std::vector<HullFace>& faces,
                       double tol) {
  for (const HullFace& f : faces) {
    EXPECT_NEAR(f.outward_normal.norm(), 1.0, 1e-15);
    for (const Vector3d& p : points) EXPECT_LE(f.outward_normal.dot(p) - f.offset_m, tol);
    for (int i : f.vertices) EXPECT_NEAR(f.outward_normal.dot(points[i]), f.offset_m, tol);
  }
}

TEST(ConvexHull, CubeHasSixFacesOfFourVertices) {
  const auto points = unit_cube();
  const auto faces = convex_hull_faces(points);
  ASSERT_EQ(faces.size(), 6u);
  for (const HullFace& f : faces) {
    EXPECT_EQ(f.vertices.size(), 4u);
    // Axis-aligned unit normals, offset 0 or 1 (exact for these coordinates up to 1e-15).
    EXPECT_NEAR(f.outward_normal.cwiseAbs().maxCoeff(), 1.0, 1e-15);
    const double o = f.offset_m;
    EXPECT_TRUE(std::abs(o) < 1e-15 || std::abs(std::abs(o) - 1) < 1e-15) << o;
  }
  expect_valid_hull(points, faces, 1e-12);
  EXPECT_EQ(hull_corner_indices(points, faces).size(), 8u);
}

TEST(ConvexHull, CoplanarAndInteriorExtraPointsAreMerged) {
  auto points = unit_cube();
  points.emplace_back(0.5, 0.5, 1.0);  // centre of the top face
  points.emplace_back(0.5, 0.0, 0.0);  // middle of an edge
  points.emplace_back(0.3, 0.7, 0.0);  // inside the bottom face
  points.emplace_back(0.5, 0.5, 0.5);  // inside the cube
  points.emplace_back(1.0, 1.0, 1.0);  // duplicate corner
  const auto faces = convex_hull_faces(points);
  ASSERT_EQ(faces.size(), 6u);
  int top = -1;
  for (int f = 0; f < 6; ++f)
    if (faces[f].outward_normal.z() > 0.5) top = f;
  ASSERT_GE(top, 0);
  EXPECT_EQ(faces[top].vertices.size(), 6u);  // 4 corners, the face centre, the duplicate
  // The extras are not corners; of the duplicate only the first copy counts.
  auto corners = hull_corner_indices(points, faces);
  std::sort(corners.begin(), corners.end());
  EXPECT_EQ(corners, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  expect_valid_hull(points, faces, 1e-12);
}

TEST(ConvexHull, RandomCloudHullContainsAllPoints) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vector3d> points;
  for (int i = 0; i < 120; ++i) points.emplace_back(g(rng), g(rng), g(rng));
  const auto faces = convex_hull_faces(points);
  expect_valid_hull(points, faces, 1e-9);
  // Points in general position: a triangulated hull, so Euler gives F = 2V - 4.
  const auto corners = hull_corner_indices(points, faces);
  EXPECT_EQ(faces.size(), 2 * corners.size() - 4);
}

// Each bad input keeps the message it had before qhull (the brute-force search's words).
TEST(ConvexHull, DegenerateInputsThrowWithTheVerticesKey) {
  const std::string prefix = "container vertices do not span a volume: ";
  const std::vector<std::pair<std::vector<Vector3d>, std::string>> bad{
      {{}, "need at least 4 points (got 0)"},
      {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, "need at least 4 points (got 3)"},
      {{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, "all points lie on one line"},
      {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 2, 0}}, "all points lie in one plane"},
      {{{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}}, "all points coincide or are not finite"},
      // Thickness 1e-12 of the extent: below the 1e-9 tolerance.
      {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1e-12}}, "all points lie in one plane"},
      // Duplicates change nothing: two points, copied, are still one line.
      {{{0, 0, 0}, {0, 0, 0}, {1, 2, 3}, {1, 2, 3}, {0, 0, 0}}, "all points lie on one line"},
  };
  for (const auto& [points, why] : bad) {
    try {
      convex_hull_faces(points);
      ADD_FAILURE() << "no exception for " << points.size() << " points (" << why << ")";
    } catch (const GeometryError& e) {
      EXPECT_EQ(e.key, "container.vertices");
      EXPECT_EQ(std::string(e.what()), prefix + why);
    }
  }
}

// The reference: every plane through three points with no point beyond it by more than the
// tolerance, each kept once, with every point within the tolerance on it. O(n^4).
struct ReferencePlane {
  Vector3d normal;
  double offset;
  std::vector<int> members;
};

std::vector<ReferencePlane> brute_force_planes(const std::vector<Vector3d>& p, double tol) {
  std::vector<ReferencePlane> planes;
  const int n = static_cast<int>(p.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        Vector3d normal = (p[j] - p[i]).cross(p[k] - p[i]);
        if (normal.norm() < 1e-6) continue;  // these inputs have no triple nearly collinear
        normal.normalize();
        double lo = 0, hi = 0;
        for (const Vector3d& q : p) {
          lo = std::min(lo, normal.dot(q - p[i]));
          hi = std::max(hi, normal.dot(q - p[i]));
        }
        if (hi > tol && lo < -tol) continue;
        if (hi > tol) normal = -normal;
        const double offset = normal.dot(p[i]);
        bool known = false;
        for (const ReferencePlane& r : planes) known |= r.normal.dot(normal) > 1 - 1e-12 && std::abs(r.offset - offset) < tol;
        if (known) continue;
        ReferencePlane r{normal, offset, {}};
        for (int m = 0; m < n; ++m)
          if (std::abs(normal.dot(p[m]) - offset) <= tol) r.members.push_back(m);
        planes.push_back(r);
      }
  return planes;
}

TEST(ConvexHull, FacesAreTheBruteForcePlanesOnSmallInputs) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_int_distribution<int> grid(0, 3);
  std::vector<std::vector<Vector3d>> inputs;
  for (int rep = 0; rep < 20; ++rep) {
    std::vector<Vector3d> cloud, lattice;
    for (int i = 0; i < 8 + rep; ++i) cloud.emplace_back(g(rng), g(rng), g(rng));
    // Integer points: faces with many coplanar points, edges with collinear ones, copies.
    for (int i = 0; i < 20; ++i) lattice.emplace_back(grid(rng), grid(rng), grid(rng));
    inputs.push_back(cloud);
    inputs.push_back(lattice);
  }
  for (const auto& points : inputs) {
    double extent = 0;
    for (const Vector3d& a : points)
      for (const Vector3d& b : points) extent = std::max(extent, (a - b).cwiseAbs().maxCoeff());
    const double tol = 1e-9 * extent;
    const std::vector<ReferencePlane> expected = brute_force_planes(points, tol);
    const std::vector<HullFace> faces = convex_hull_faces(points);
    ASSERT_EQ(faces.size(), expected.size());
    // The same planes (both fitted to the same coplanar points: they differ by round-off,
    // ~1e-15, while distinct faces of these inputs are at least 1e-3 apart), the same members.
    for (const HullFace& f : faces) {
      int match = -1;
      for (size_t r = 0; r < expected.size(); ++r)
        if (f.outward_normal.dot(expected[r].normal) > 1 - 1e-12 && std::abs(f.offset_m - expected[r].offset) < 1e-9)
          match = static_cast<int>(r);
      ASSERT_GE(match, 0) << "a face that is no plane of the reference";
      EXPECT_EQ(f.vertices, expected[match].members);
    }
  }
}

// Bit for bit the same faces on a second call: qhull's joggle is seeded with a fixed value.
TEST(ConvexHull, SamePointsGiveTheSameFacesEveryTime) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  // A rotated cube with points on two faces and inside: coplanar only to round-off, which
  // qhull's plain pass fails on, so its joggled pass runs.
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<Vector3d> points;
  for (const Vector3d& c : unit_cube()) points.push_back(turn * c);
  auto inside = [&] { return 0.5 + 0.4 * std::tanh(g(rng)); };
  for (int i = 0; i < 300; ++i) points.push_back(turn * Vector3d(inside(), inside(), i % 2));
  for (int i = 0; i < 300; ++i) points.push_back(turn * Vector3d(inside(), inside(), inside()));
  const auto first = convex_hull_faces(points);
  const auto second = convex_hull_faces(points);
  ASSERT_EQ(first.size(), second.size());
  for (size_t f = 0; f < first.size(); ++f) {
    EXPECT_EQ(first[f].outward_normal, second[f].outward_normal);
    EXPECT_EQ(first[f].offset_m, second[f].offset_m);
    EXPECT_EQ(first[f].vertices, second[f].vertices);
  }
}

TEST(ConvexHull, RotatedCubeWithFacePointsHasSixFaces) {
  // Coplanar only to round-off: qhull's plain pass fails on these and its joggled one runs.
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<Vector3d> points;
  for (const Vector3d& c : unit_cube()) points.push_back(turn * c);
  for (double u : {0.25, 0.5, 0.75})
    for (double v : {0.25, 0.5, 0.75}) points.push_back(turn * Vector3d(u, v, 1));  // top face
  const auto faces = convex_hull_faces(points);
  ASSERT_EQ(faces.size(), 6u);
  size_t members = 0;
  for (const HullFace& f : faces) members += f.vertices.size();
  EXPECT_EQ(members, 6 * 4 + 9u);
  expect_valid_hull(points, faces, 1e-12);
  EXPECT_EQ(hull_corner_indices(points, faces).size(), 8u);
}

// Every point on or behind every face, and every face on at least three input points that
// lie on it: to the hull's tolerance, 1e-9 of the extent (2 here), plus the round-off of
// points of size 1.
void expect_contains_all(const std::vector<Vector3d>& points, const std::vector<HullFace>& faces) {
  const double tol = 1e-9 * 2 + 1e-15;
  Eigen::MatrixX3d all(points.size(), 3);
  for (size_t i = 0; i < points.size(); ++i) all.row(i) = points[i].transpose();
  int outside = 0, off_face = 0;
  for (const HullFace& f : faces) {
    EXPECT_GE(f.vertices.size(), 3u);
    outside += (all * f.outward_normal).maxCoeff() - f.offset_m > tol;
    for (int i : f.vertices) off_face += std::abs(f.outward_normal.dot(points.at(i)) - f.offset_m) > tol;
  }
  EXPECT_EQ(outside, 0);
  EXPECT_EQ(off_face, 0);
}

TEST(ConvexHull, TenThousandPointsOnASphere) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vector3d> points;
  for (int i = 0; i < 10000; ++i) points.push_back(Vector3d(g(rng), g(rng), g(rng)).normalized());
  const auto faces = convex_hull_faces(points);
  expect_contains_all(points, faces);
  // Every point is a corner, and in general position the faces are triangles: F = 2V - 4.
  EXPECT_EQ(hull_corner_indices(points, faces).size(), points.size());
  EXPECT_EQ(faces.size(), 2 * points.size() - 4);
}

TEST(ConvexHull, TenThousandPointsInACube) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vector3d> points;
  for (int i = 0; i < 10000; ++i) points.emplace_back(u(rng), u(rng), u(rng));
  const auto faces = convex_hull_faces(points);
  expect_contains_all(points, faces);
  const auto corners = hull_corner_indices(points, faces);
  EXPECT_EQ(faces.size(), 2 * corners.size() - 4);
}

TEST(ConvexHull, ThinButValidTetrahedronIsAccepted) {
  // Thickness 1e-6 of the extent: well above the 1e-9 tolerance.
  const std::vector<Vector3d> points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1e-6}};
  EXPECT_EQ(convex_hull_faces(points).size(), 4u);
}

TEST(ConvexHull, MeshIsClosedOutwardAndHasTheHullVolume) {
  auto points = unit_cube();
  points.emplace_back(0.5, 0.5, 1.0);  // extra coplanar point: not used by the triangles
  const TriangleMesh mesh = convex_hull_mesh(points);
  EXPECT_EQ(mesh.vertices_m.size(), points.size());
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_NEAR(signed_volume_m3(mesh), 1.0, 1e-15);  // positive: faces outward
  const Vector3d centre(0.5, 0.5, 0.5);
  for (const auto& t : mesh.triangles) {
    for (int i : t) EXPECT_NE(i, 8);
    const Vector3d& a = mesh.vertices_m[t[0]];
    const Vector3d n = (mesh.vertices_m[t[1]] - a).cross(mesh.vertices_m[t[2]] - a);
    EXPECT_GT(n.dot(a - centre), 0.0);  // counter-clockwise seen from outside
  }
}

}  // namespace
}  // namespace packsim
