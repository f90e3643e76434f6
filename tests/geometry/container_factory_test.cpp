#include "geometry/container_factory.h"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "geometry/geometry_error.h"
#include "geometry/table1.h"
#include "support/test_support.h"

namespace packsim {
namespace {

using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

ContainerSpec spec_of(ContainerKind kind) {
  ContainerSpec s;
  s.kind = kind;
  return s;
}

TEST(ContainerFactory, Table1TetrahedraAndCorner) {
  const ContainerKind kinds[] = {ContainerKind::Tetra1, ContainerKind::Tetra2,
                                 ContainerKind::Tetra3, ContainerKind::Tetra4,
                                 ContainerKind::Tetra5};
  for (int n = 1; n <= 5; ++n) {
    ContainerSpec s = spec_of(kinds[n - 1]);
    s.edge_m = 0.2;
    const Container c = build_container(s, "");
    EXPECT_EQ(c.kind(), "tetra" + std::to_string(n));
    EXPECT_TRUE(c.is_convex());
    EXPECT_EQ(c.wall_planes().size(), 3u);
    const Tetrahedron t = table1_tetrahedron(n, 0.2);
    EXPECT_DOUBLE_EQ(c.rim_height_m(), t.A.z());
    EXPECT_DOUBLE_EQ(c.bounds_m().lo.z(), 0.0);  // apex M at the origin
    // Total volume |det(A, B, C)|/6 against the section quadrature.
    const double v = std::abs(t.A.dot(t.B.cross(t.C))) / 6;
    EXPECT_NEAR(c.volume_below_m3(1.0), v, 1e-12 * v);
  }
  ContainerSpec s = spec_of(ContainerKind::Corner);
  s.edge_m = 0.3;
  const Container corner = build_container(s, "");
  EXPECT_EQ(corner.kind(), "corner");
  EXPECT_NEAR(corner.rim_height_m(), 0.3 / std::sqrt(3.0), 1e-15);
  // Trirectangular: volume a^3/6, and (sqrt 3 / 2) h^3 below h.
  EXPECT_NEAR(corner.volume_below_m3(1.0), 0.3 * 0.3 * 0.3 / 6, 1e-15);
  EXPECT_NEAR(corner.volume_below_m3(0.1), std::sqrt(3.0) / 2 * 1e-3, 1e-15);
}

TEST(ContainerFactory, BoxSpansItsSizeAboveZZero) {
  ContainerSpec s = spec_of(ContainerKind::Box);
  s.size_m = {0.1, 0.06, 0.08};
  const Container c = build_container(s, "");
  EXPECT_EQ(c.kind(), "box");
  EXPECT_EQ(c.vertices_m().size(), 8u);
  EXPECT_DOUBLE_EQ(c.bounds_m().lo.x(), -0.05);
  EXPECT_DOUBLE_EQ(c.bounds_m().hi.y(), 0.03);
  EXPECT_DOUBLE_EQ(c.bounds_m().lo.z(), 0.0);
  EXPECT_DOUBLE_EQ(c.rim_height_m(), 0.08);
  EXPECT_NEAR(c.volume_below_m3(1.0), 0.1 * 0.06 * 0.08, 1e-18);
}

TEST(ContainerFactory, CylinderPrismFacesAreTangentToTheCircle) {
  for (int sides : {3, 8, 64, 2000}) {
    ContainerSpec s = spec_of(ContainerKind::Cylinder);
    s.radius_m = 0.05;
    s.height_m = 0.12;
    s.sides = sides;
    const Container c = build_container(s, "");
    EXPECT_EQ(c.kind(), "cylinder");
    ASSERT_EQ(c.wall_planes().size(), static_cast<size_t>(sides + 1));  // sides + floor
    int side_faces = 0;
    for (const Plane& w : c.wall_planes()) {
      if (std::abs(w.normal.z()) > 0.5) continue;  // the floor
      ++side_faces;
      // Axis point at mid-height is r from every side face (1e-15: round-off of 0.05 m).
      EXPECT_NEAR(w.distance_m(Vector3d(0, 0, 0.06)), 0.05, 1e-15);
    }
    EXPECT_EQ(side_faces, sides);
    EXPECT_NEAR(c.wall_distance_m(Vector3d(0, 0, 0.06)), 0.05, 1e-15);
    // A face's outward normal is +x (factory header), so this point is 0.01 m from it.
    EXPECT_NEAR(c.wall_distance_m(Vector3d(0.04, 0, 0.06)), 0.01, 1e-15);
    // Circumscribed n-gon area n r^2 tan(pi/n), shrunk radius with clearance.
    const double area = sides * 0.05 * 0.05 * std::tan(kPi / sides);
    EXPECT_NEAR(c.feed_area_m2(0.06, 0.0), area, 1e-14);
    const double rc = 0.05 - 0.01;
    EXPECT_NEAR(c.feed_area_m2(0.06, 0.01), sides * rc * rc * std::tan(kPi / sides), 1e-14);
    EXPECT_NEAR(c.volume_below_m3(0.12), area * 0.12, 1e-15);
    EXPECT_DOUBLE_EQ(c.rim_height_m(), 0.12);
  }
}

TEST(ContainerFactory, CylinderSidesStopWhereTheHullCannotTellThemApart) {
  // pi sqrt(2 r / (1e-9 max(2 r, h))): pi sqrt(1e9) for r = 0.05 m, h = 0.1 m; a taller
  // cylinder has a larger extent, so a coarser tolerance and fewer sides.
  EXPECT_EQ(max_cylinder_sides(0.05, 0.1), 99345);
  EXPECT_EQ(max_cylinder_sides(0.05, 0.01), 99345);
  EXPECT_EQ(max_cylinder_sides(0.05, 1.0), static_cast<int>(kPi * std::sqrt(1e8)));
  ContainerSpec s = spec_of(ContainerKind::Cylinder);
  s.radius_m = 0.05;
  s.height_m = 0.1;
  s.sides = 99346;
  try {
    build_container(s, "");
    ADD_FAILURE() << "no exception for 99346 sides";
  } catch (const GeometryError& e) {
    EXPECT_EQ(e.key, "container.sides");
    EXPECT_EQ(std::string(e.what()), "container.sides must be <= 99345 (got 99346)");
  }
}

TEST(ContainerFactory, HullFromVertices) {
  ContainerSpec s = spec_of(ContainerKind::Hull);
  s.vertices_m = {{0, 0, 0}, {1, 0, 1}, {-1, 0, 1}, {0, 1, 1}, {0, -1, 1}};  // square pyramid
  const Container c = build_container(s, "");
  EXPECT_EQ(c.kind(), "hull");
  EXPECT_EQ(c.wall_planes().size(), 4u);
  EXPECT_NEAR(c.volume_below_m3(1.0), 2.0 / 3, 1e-15);  // base 2 (diamond), height 1
}

TEST(ContainerFactory, MeshPathIsRelativeToTheScenarioFolder) {
  const std::string assets = std::string(PACKSIM_SOURCE_DIR) + "/assets";
  ContainerSpec s = spec_of(ContainerKind::Mesh);
  s.file = "hsp.stl";
  const Container c = build_container(s, assets);
  EXPECT_EQ(c.kind(), "mesh");
  EXPECT_FALSE(c.is_convex());
  EXPECT_EQ(c.wall_mesh().triangles.size(), 3u);
  // An absolute path ignores the folder.
  s.file = assets + "/hsp.stl";
  s.scale = 2.0;
  EXPECT_NEAR(build_container(s, "/nonexistent").rim_height_m(), 0.3 / std::sqrt(2.0), 1e-6);
}

struct BadSpec {
  const char* name;
  ContainerSpec spec;
  std::string key;
};

ContainerSpec with(ContainerKind kind, void (*edit)(ContainerSpec&)) {
  ContainerSpec s = spec_of(kind);
  edit(s);
  return s;
}

class ContainerFactoryErrors : public ::testing::TestWithParam<BadSpec> {};

TEST_P(ContainerFactoryErrors, NameTheKeyAtFault) {
  try {
    build_container(GetParam().spec, "/nonexistent-folder");
    FAIL() << "no exception";
  } catch (const GeometryError& e) {
    EXPECT_EQ(e.key, GetParam().key) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Specs, ContainerFactoryErrors,
    ::testing::Values(
        BadSpec{"ZeroEdge", with(ContainerKind::Tetra3, [](ContainerSpec& s) { s.edge_m = 0; }),
                "container.edge"},
        BadSpec{"NegativeCornerEdge",
                with(ContainerKind::Corner, [](ContainerSpec& s) { s.edge_m = -1; }),
                "container.edge"},
        BadSpec{"FlatBox",
                with(ContainerKind::Box,
                     [](ContainerSpec& s) {
                       s.size_m = {0.1, 0.1, 0};
                     }),
                "container.size"},
        BadSpec{"TwoSidedCylinder",
                with(ContainerKind::Cylinder, [](ContainerSpec& s) { s.sides = 2; }),
                "container.sides"},
        BadSpec{"FlatHull",
                with(ContainerKind::Hull,
                     [](ContainerSpec& s) {
                       s.vertices_m = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
                     }),
                "container.vertices"},
        BadSpec{"MissingMesh",
                with(ContainerKind::Mesh, [](ContainerSpec& s) { s.file = "nope.stl"; }),
                "container.file"},
        BadSpec{"NoMeshFile", with(ContainerKind::Mesh, [](ContainerSpec& s) { s.file = ""; }),
                "container.file"}),
    [](const ::testing::TestParamInfo<BadSpec>& info) { return info.param.name; });

}  // namespace
}  // namespace packsim
