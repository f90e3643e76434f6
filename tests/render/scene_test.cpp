// Building scenes: clip planes, container outlines, what the camera frames.
#include "render/scene.h"

#include <gtest/gtest.h>

#include "render_fixtures.h"

namespace packsim::render {
namespace {

TEST(ClipPlane, AxisAndGeneralForms) {
  const ClipPlane x = parse_clip("x<0.01");
  EXPECT_TRUE(x.normal.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_DOUBLE_EQ(x.offset_m, 0.01);
  const ClipPlane y = parse_clip("y>-0.02");  // kept: y > -0.02, i.e. -y < 0.02
  EXPECT_TRUE(y.normal.isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_DOUBLE_EQ(y.offset_m, 0.02);
  const ClipPlane d = parse_clip("1,-1,0<0.002");  // normalised: (x - y)/sqrt 2 < 0.002/sqrt 2
  EXPECT_TRUE(d.normal.isApprox(Eigen::Vector3d(1, -1, 0).normalized()));
  EXPECT_NEAR(d.offset_m, 0.002 / std::sqrt(2.0), 1e-15);
}

TEST(ClipPlane, BadTextIsExplained) {
  for (const char* text : {"x=0.01", "w<1", "x<", "1,2<3", "0,0,0<1", "x<0.1<0.2", "x<abc"}) {
    try {
      parse_clip(text);
      FAIL() << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("expected x<V"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(std::string("got '") + text + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(Scene, ClipLeavesOutParticlesBeyondThePlaneButFramesThemAll) {
  const DumpFrame f = test::hsp_crystal(0.005, 5);
  const std::vector<Rgb> colors(f.snapshot.particles.size(), Rgb{1, 1, 1});
  const Scene all = build_scene(f.snapshot, colors, nullptr);
  const Scene cut = build_scene(f.snapshot, colors, nullptr, parse_clip("z<0.012"));
  int below = 0;
  for (const auto& p : f.snapshot.particles) below += p.position_m.z() < 0.012;
  EXPECT_EQ(all.spheres.size(), 35u);  // N(5), Eq. 2
  EXPECT_EQ(static_cast<int>(cut.spheres.size()), below);
  EXPECT_EQ(cut.extent.points_m.size(), all.extent.points_m.size());
  EXPECT_DOUBLE_EQ(all.particle_size_m, 0.005);
}

TEST(ContainerGeometry, HspHasThreeWallsAndSixEdges) {
  const Container hsp = test::container_of(ContainerKind::Tetra1, 0.1);
  const ContainerGeometry g = container_geometry(hsp);
  EXPECT_EQ(g.walls.triangles.size(), 3u);  // AMB, AMC, BMC; the top ABC is open
  EXPECT_EQ(g.edges_m.size(), 6u);          // MA, MB, MC and the rim AB, BC, CA
}

TEST(ContainerGeometry, BoxHasFiveFacesAndTwelveEdges) {
  const ContainerGeometry g = container_geometry(test::box_container(0.1, 0.1, 0.05));
  EXPECT_EQ(g.walls.triangles.size(), 10u);  // floor and four sides, two triangles each
  EXPECT_EQ(g.edges_m.size(), 12u);
}

TEST(ContainerGeometry, MeshContainerShowsItsFoldsAndRimNotItsDiagonals) {
  // The HSP as a mesh (assets/hsp.stl): the same 6 edges as the convex tetra1.
  ContainerSpec spec;
  spec.kind = ContainerKind::Mesh;
  spec.file = std::string(PACKSIM_SOURCE_DIR) + "/assets/hsp.stl";
  const ContainerGeometry g = container_geometry(build_container(spec, ""));
  EXPECT_EQ(g.walls.triangles.size(), 3u);
  EXPECT_EQ(g.edges_m.size(), 6u);
}

}  // namespace
}  // namespace packsim::render
