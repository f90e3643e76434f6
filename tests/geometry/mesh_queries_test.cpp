#include "geometry/mesh_queries.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/convex_hull.h"

namespace packsim {
namespace {

using Eigen::Vector3d;

TriangleMesh unit_cube_mesh() {
  std::vector<Vector3d> v;
  for (double z : {0.0, 1.0})
    for (double y : {0.0, 1.0})
      for (double x : {0.0, 1.0}) v.emplace_back(x, y, z);
  return convex_hull_mesh(v);
}

TEST(ClosestPointOnTriangle, EachVoronoiRegion) {
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  auto q = [&](double x, double y, double z) {
    return closest_point_on_triangle({x, y, z}, a, b, c);
  };
  // Round-off of unit-sized barycentric combinations: 1e-15.
  auto near = [](const Vector3d& u, const Vector3d& v) { return (u - v).norm() < 1e-15; };
  EXPECT_TRUE(near(q(0.2, 0.3, 5.0), {0.2, 0.3, 0}));  // face
  EXPECT_TRUE(near(q(-1, -1, 1), a));                  // vertices
  EXPECT_TRUE(near(q(2, -0.5, 0), b));
  EXPECT_TRUE(near(q(-0.5, 3, 0), c));
  EXPECT_TRUE(near(q(0.5, -2, 1), {0.5, 0, 0}));  // edges
  EXPECT_TRUE(near(q(-2, 0.25, 0), {0, 0.25, 0}));
  EXPECT_TRUE(near(q(1, 1, 0), {0.5, 0.5, 0}));
  // Degenerate (collinear) triangle: nearest point of its segment.
  const Vector3d d = closest_point_on_triangle({0.5, 1, 0}, a, b, Vector3d(2, 0, 0));
  EXPECT_NEAR((d - Vector3d(0.5, 0, 0)).norm(), 0.0, 1e-15);
}

TEST(WindingNumber, OneInsideZeroOutsideEvenInLineWithEdgesAndVertices) {
  const TriangleMesh cube = unit_cube_mesh();
  // Points level with edges and vertices, where a ray-parity test has to break ties.
  for (const Vector3d& p : {Vector3d(0.5, 0.5, 0.5), Vector3d(0.5, 0.5, 0.999),
                            Vector3d(0.001, 0.001, 0.5), Vector3d(0.5, 0.001, 0.001)})
    EXPECT_NEAR(winding_number(cube, p), 1.0, 1e-12) << p.transpose();
  for (const Vector3d& p : {Vector3d(2, 0.5, 0.5), Vector3d(2, 0, 0), Vector3d(2, 1, 1),
                            Vector3d(-1, -1, -1), Vector3d(0.5, 0.5, 1.001)})
    EXPECT_NEAR(winding_number(cube, p), 0.0, 1e-12) << p.transpose();
  EXPECT_TRUE(is_inside(cube, {0.3, 0.6, 0.2}));
  EXPECT_FALSE(is_inside(cube, {1.3, 0.6, 0.2}));
}

TEST(MeshVolume, CubeTotalAndBelowHeight) {
  const TriangleMesh cube = unit_cube_mesh();
  EXPECT_NEAR(signed_volume_m3(cube), 1.0, 1e-15);
  for (double z : {-0.5, 0.0, 0.25, 0.5, 1.0, 3.0})
    EXPECT_NEAR(volume_below_m3(cube, z), std::clamp(z, 0.0, 1.0), 1e-15) << z;
}

TEST(MeshVolume, CornerTetrahedronBelowHeightHasClosedForm) {
  // Corner tetrahedron x, y, z >= 0, x + y + z <= 1: volume below z is 1/6 - (1 - z)^3/6.
  const TriangleMesh t = convex_hull_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  for (double z : {0.1, 0.5, 0.9})
    EXPECT_NEAR(volume_below_m3(t, z), (1 - std::pow(1 - z, 3)) / 6, 1e-15);
}

TEST(MeshOrientation, InwardMeshIsFlippedOnce) {
  TriangleMesh cube = unit_cube_mesh();
  EXPECT_FALSE(orient_outward(cube));
  for (auto& tri : cube.triangles) std::swap(tri[1], tri[2]);
  EXPECT_NEAR(signed_volume_m3(cube), -1.0, 1e-15);
  EXPECT_TRUE(orient_outward(cube));
  EXPECT_NEAR(signed_volume_m3(cube), 1.0, 1e-15);
}

TEST(DistanceToMesh, MatchesBoxDistanceInsideAndOutside) {
  const TriangleMesh cube = unit_cube_mesh();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  for (int i = 0; i < 500; ++i) {
    const Vector3d p(u(rng), u(rng), u(rng));
    const Vector3d clamped = p.cwiseMax(Vector3d::Zero()).cwiseMin(Vector3d::Ones());
    const double expected = (p - clamped).norm() > 0
                                ? (p - clamped).norm()
                                : std::min({p.x(), p.y(), p.z(), 1 - p.x(), 1 - p.y(), 1 - p.z()});
    EXPECT_NEAR(distance_to_mesh_m(cube, p), expected, 1e-15);
  }
  EXPECT_TRUE(std::isinf(distance_to_mesh_m(TriangleMesh{}, Vector3d::Zero())));
}

}  // namespace
}  // namespace packsim
