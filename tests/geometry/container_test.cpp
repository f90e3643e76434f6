// Container (convex and mesh): open top, contains, wall distance, feed area, volume, checked
// against closed forms for the HSP (paper Appendix 3: section z^2, V(h) = h^3/3) and a box.
#include "geometry/container.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/convex_hull.h"
#include "geometry/geometry_error.h"
#include "geometry/table1.h"

namespace packsim {
namespace {

using Eigen::Vector3d;

Container hsp_container(double a_m) {
  const Tetrahedron t = table1_tetrahedron(1, a_m);
  return Container::convex("tetra1", {t.M, t.A, t.B, t.C});
}

std::vector<Vector3d> box_vertices(double sx, double sy, double h) {
  std::vector<Vector3d> v;
  for (double z : {0.0, h})
    for (double y : {-sy / 2, sy / 2})
      for (double x : {-sx / 2, sx / 2}) v.emplace_back(x, y, z);
  return v;
}

TEST(Container, ConvexHspHasThreeWallsAndTheRimAtTheTop) {
  const double a = 0.15;
  const Container c = hsp_container(a);
  EXPECT_TRUE(c.is_convex());
  EXPECT_EQ(c.kind(), "tetra1");
  EXPECT_EQ(c.wall_planes().size(), 3u);
  EXPECT_EQ(c.vertices_m().size(), 4u);
  EXPECT_DOUBLE_EQ(c.rim_height_m(), a / std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(c.bounds_m().lo.z(), 0.0);
  EXPECT_DOUBLE_EQ(c.bounds_m().lo.x(), -a / 2);
  EXPECT_DOUBLE_EQ(c.bounds_m().hi.y(), a / 2);
  for (const Plane& w : c.wall_planes()) {
    EXPECT_NEAR(w.normal.norm(), 1.0, 1e-15);
    EXPECT_NEAR(w.distance_m(Vector3d::Zero()), 0.0, 1e-15);  // every wall passes through M
    EXPECT_GT(w.distance_m(Vector3d(a / 6, -a / 6, a / std::sqrt(2.0))), 0.0);  // inward
  }
}

TEST(Container, HspSectionAreaIsZSquared) {
  // Paper Appendix 3. 1e-12 relative, plus the wall planes' own round-off: fitted to 0.1 m
  // vertices, each offset is off by ~1e-17 m, which moves each side of the z-sized triangle
  // by that (matters only for z well below 1 mm).
  const Container c = hsp_container(0.15);
  for (double z : {1e-5, 1e-3, 0.02, 0.05, 0.1, 0.106})
    EXPECT_NEAR(c.feed_area_m2(z, 0.0), z * z, 1e-12 * z * z + 4 * z * 1e-17) << z;
  EXPECT_EQ(c.feed_area_m2(-0.01, 0.0), 0.0);
  EXPECT_EQ(c.feed_area_m2(c.rim_height_m(), 0.0), 0.0);  // nothing at or above the rim
}

TEST(Container, HspVolumeBelowIsHCubedOverThree) {
  // V(h) = h^3/3 (Appendix 3); exact quadrature, so 1e-12 relative.
  const Container c = hsp_container(0.15);
  for (double h : {1e-4, 0.01, 0.05, 0.1, c.rim_height_m()})
    EXPECT_NEAR(c.volume_below_m3(h), h * h * h / 3, 1e-12 * h * h * h / 3) << h;
  const double rim = c.rim_height_m();
  EXPECT_NEAR(c.volume_below_m3(1.0), rim * rim * rim / 3, 1e-12 * rim * rim * rim);
  EXPECT_EQ(c.volume_below_m3(0.0), 0.0);
  EXPECT_EQ(c.volume_below_m3(-1.0), 0.0);
}

TEST(Container, TheWholeVolumeIsTheQuadratureAtTheRim) {
  // volume_m3 (a pyramid per hull face) against the exact quadrature: round-off only.
  const Container hsp = hsp_container(0.15);
  const double rim = hsp.rim_height_m();
  EXPECT_NEAR(hsp.volume_m3(), rim * rim * rim / 3, 1e-12 * rim * rim * rim);
  const Container box = Container::convex("box", box_vertices(0.1, 0.2, 0.3));
  EXPECT_NEAR(box.volume_m3(), 0.1 * 0.2 * 0.3, 1e-15);
  std::vector<Vector3d> prism;  // a 64-sided prism, as a cylinder is built
  for (int k = 0; k < 64; ++k) {
    for (double z : {0.0, 0.1}) prism.emplace_back(0.05 * std::cos(k * 2 * M_PI / 64), 0.05 * std::sin(k * 2 * M_PI / 64), z);
  }
  const Container cylinder = Container::convex("cylinder", prism);
  EXPECT_NEAR(cylinder.volume_m3(), cylinder.volume_below_m3(1.0), 1e-12 * cylinder.volume_m3());
}

TEST(Container, BoxVolumeFeedAreaAndWallDistance) {
  const double sx = 0.1, sy = 0.06, h = 0.08;
  const Container c = Container::convex("box", box_vertices(sx, sy, h));
  EXPECT_EQ(c.wall_planes().size(), 5u);  // four sides and the floor
  EXPECT_DOUBLE_EQ(c.rim_height_m(), h);
  // Round-off of 0.1 m values: 1e-16 m, 1e-17 m^2, 1e-18 m^3.
  for (double z : {0.01, 0.05, 0.08, 0.2})
    EXPECT_NEAR(c.volume_below_m3(z), sx * sy * std::min(z, h), 1e-18);
  EXPECT_NEAR(c.feed_area_m2(0.05, 0.0), sx * sy, 1e-17);
  EXPECT_NEAR(c.feed_area_m2(0.05, 0.005), (sx - 0.01) * (sy - 0.01), 1e-17);
  EXPECT_EQ(c.feed_area_m2(0.004, 0.005), 0.0);  // too close to the floor

  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(-0.06, 0.06), uy(-0.04, 0.04), uz(-0.01, 0.07);
  for (int i = 0; i < 2000; ++i) {
    const Vector3d p(ux(rng), uy(rng), uz(rng));
    const double expected =
        std::min({p.x() + sx / 2, sx / 2 - p.x(), p.y() + sy / 2, sy / 2 - p.y(), p.z()});
    EXPECT_NEAR(c.wall_distance_m(p), expected, 1e-16);
    for (double clearance : {0.0, 0.004}) {
      const bool inside = expected >= clearance && p.z() < h;
      if (std::abs(expected - clearance) < 1e-12) continue;  // on the boundary
      EXPECT_EQ(c.contains(p, clearance), inside);
    }
  }
  EXPECT_FALSE(c.contains(Vector3d(0, 0, h + 0.01), 0.0));                  // above the rim
  EXPECT_NEAR(c.wall_distance_m(Vector3d(0, 0, h + 0.01)), sy / 2, 1e-16);  // top ignored
}

TEST(Container, HspContainsAndWallDistanceAtTheFirstLatticeNode) {
  // The apex sphere of diameter d touches all three walls (Eq. 3): centre at distance d/2.
  const double d = 0.005;
  const Container c = hsp_container(0.15);
  const Vector3d p(d / (2 * std::sqrt(2.0)), -d / (2 * std::sqrt(2.0)),
                   (1 + std::sqrt(3.0)) / 2 * d);
  for (const Plane& w : c.wall_planes()) EXPECT_NEAR(w.distance_m(p), d / 2, 1e-15);
  EXPECT_NEAR(c.wall_distance_m(p), d / 2, 1e-15);
  EXPECT_TRUE(c.contains(p, d / 2 - 1e-12));
  EXPECT_FALSE(c.contains(p - Vector3d(0, 0, 1e-6), d / 2 - 1e-12));  // lower: too close
  EXPECT_TRUE(c.contains(p + Vector3d(0, 0, 1e-6), d / 2 - 1e-12));   // AMC is vertical
  EXPECT_LT(c.wall_distance_m(Vector3d(0, 0, -0.01)), 0.0);           // under the apex: outside
  EXPECT_LT(c.wall_distance_m(Vector3d(0.1, 0, 0.05)), 0.0);
}

TEST(Container, HspFeedAreaWithClearanceIsTheShrunkTriangle) {
  // Legs L = z sqrt 2 - c (sqrt 6 + sqrt 2) (convex_section_test.cpp), area L^2/2.
  const Container c = hsp_container(0.15);
  const double z = 0.08, clearance = 0.0025;
  const double leg = z * std::sqrt(2.0) - clearance * (std::sqrt(6.0) + std::sqrt(2.0));
  EXPECT_NEAR(c.feed_area_m2(z, clearance), leg * leg / 2, 1e-12 * leg * leg);
}

TEST(Container, HullWithoutHorizontalTopThrows) {
  // A regular tetrahedron standing on a vertex with a tilted top face.
  const std::vector<Vector3d> tilted{{0, 0, 0}, {1, 0, 1}, {0, 1, 1.2}, {-1, -1, 1.1}};
  try {
    Container::convex("hull", tilted);
    FAIL() << "no exception";
  } catch (const GeometryError& e) {
    EXPECT_EQ(e.key, "container.vertices");
    EXPECT_NE(std::string(e.what()).find("horizontal top"), std::string::npos);
  }
  // A box standing on its side edge has no +z face either.
  std::vector<Vector3d> diamond{{0, 0, 0}, {1, 0, 1}, {-1, 0, 1}, {0, 0, 2},
                                {0, 1, 0}, {1, 1, 1}, {-1, 1, 1}, {0, 1, 2}};
  EXPECT_THROW(Container::convex("hull", diamond), GeometryError);
}

TEST(Container, HullKeepsOnlyCornersAsVertices) {
  auto v = box_vertices(1, 1, 1);
  v.emplace_back(0, 0, 1);    // centre of the top
  v.emplace_back(0, 0, 0.5);  // interior
  const Container c = Container::convex("hull", v);
  EXPECT_EQ(c.vertices_m().size(), 8u);
  EXPECT_EQ(c.wall_planes().size(), 5u);
  EXPECT_NEAR(c.volume_below_m3(1.0), 1.0, 1e-15);
}

TEST(Container, MeshContainerMatchesTheConvexOne) {
  // The closed HSP as a mesh: same section, volume and inside test (within raster error).
  const double a = 0.15;
  const Tetrahedron t = table1_tetrahedron(1, a);
  const Container mesh = Container::from_mesh("mesh", convex_hull_mesh({t.M, t.A, t.B, t.C}));
  const Container convex = hsp_container(a);
  EXPECT_FALSE(mesh.is_convex());
  EXPECT_EQ(mesh.wall_mesh().triangles.size(), 3u);
  EXPECT_DOUBLE_EQ(mesh.rim_height_m(), convex.rim_height_m());
  // Exact clipping volume: 1e-12 relative.
  for (double h : {0.01, 0.05, 0.1})
    EXPECT_NEAR(mesh.volume_below_m3(h), h * h * h / 3, 1e-12 * h * h * h);
  // 256^2 raster of cell centres over the 0.15 x 0.15 box: error <~ perimeter * cell
  // = (2 + sqrt 2) z * 0.15/256, i.e. 2% of z^2 at z = 0.1; allow 3%.
  const double z = 0.1;
  EXPECT_NEAR(mesh.feed_area_m2(z, 0.0), z * z, 0.03 * z * z);
  EXPECT_NEAR(mesh.feed_area_m2(z, 0.0025), convex.feed_area_m2(z, 0.0025), 0.03 * z * z);

  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.08, 0.08), uz(-0.01, 0.12);
  int compared = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vector3d p(u(rng), u(rng), uz(rng));
    const double dc = convex.wall_distance_m(p);
    if (p.z() < convex.rim_height_m()) {
      // Inside, the nearest wall triangle is as near as the nearest wall plane.
      if (dc > 0) {
        EXPECT_NEAR(mesh.wall_distance_m(p), dc, 1e-15);
      } else {
        EXPECT_LT(mesh.wall_distance_m(p), 0.0);
      }
    }
    for (double clearance : {0.0, 0.0025}) {
      if (std::abs(dc - clearance) < 1e-12) continue;  // on the boundary
      EXPECT_EQ(mesh.contains(p, clearance), convex.contains(p, clearance)) << p.transpose();
      ++compared;
    }
  }
  EXPECT_GT(compared, 5000);
}

TEST(Container, MeshWithoutFlatTopThrows) {
  // The HSP turned upside down: its highest point is a vertex, not a face.
  const Tetrahedron t = table1_tetrahedron(1, 1.0);
  std::vector<Vector3d> v{t.M, t.A, t.B, t.C};
  for (Vector3d& p : v) p.z() = -p.z();
  try {
    Container::from_mesh("mesh", convex_hull_mesh(v));
    FAIL() << "no exception";
  } catch (const GeometryError& e) {
    EXPECT_EQ(e.key, "container.file");
  }
}

TEST(Container, InwardFacingMeshIsReoriented) {
  const Tetrahedron t = table1_tetrahedron(1, 1.0);
  TriangleMesh m = convex_hull_mesh({t.M, t.A, t.B, t.C});
  for (auto& tri : m.triangles) std::swap(tri[1], tri[2]);
  const Container c = Container::from_mesh("mesh", m);
  EXPECT_TRUE(c.contains(Vector3d(0.1, -0.1, 0.5), 0.0));
  EXPECT_NEAR(c.volume_below_m3(0.5), 0.5 * 0.5 * 0.5 / 3, 1e-15);
}

}  // namespace
}  // namespace packsim
