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

TEST(ConvexHull, DegenerateInputsThrowWithTheVerticesKey) {
  const std::vector<std::vector<Vector3d>> bad{
      {},
      {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},                          // 3 points
      {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}},               // collinear
      {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 2, 0}},  // coplanar
      {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}},               // one point
      {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1e-12}},       // thickness 1e-12 < 1e-9
  };
  for (const auto& points : bad) {
    try {
      convex_hull_faces(points);
      ADD_FAILURE() << "no exception for " << points.size() << " points";
    } catch (const GeometryError& e) {
      EXPECT_EQ(e.key, "container.vertices");
      EXPECT_NE(std::string(e.what()).find("do not span a volume"), std::string::npos);
    }
  }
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
