// write_ascii_stl(), and the generator of assets/hsp.stl (see assets/README.md): the file in
// the repository must be exactly what hsp_asset_text() writes. To rebuild it after a
// deliberate change:
//   PACKSIM_WRITE_ASSETS=1 ./build-geometry/tests/test_geometry --gtest_filter='HspAsset.*'
#include "geometry/stl_writer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "geometry/convex_hull.h"
#include "geometry/mesh_loader.h"
#include "geometry/mesh_queries.h"
#include "geometry/table1.h"
#include "support/test_support.h"

namespace packsim {
namespace {

using Eigen::Vector3d;

// assets/hsp.stl: the closed HSP (Table 1 No. 1) with a = 0.15 m, in metres, outward facing.
std::string hsp_asset_text() {
  const Tetrahedron t = table1_tetrahedron(1, 0.15);
  std::ostringstream out;
  write_ascii_stl(out, convex_hull_mesh({t.M, t.A, t.B, t.C}), "hsp_a0.15m");
  return out.str();
}

const std::string kAssetPath = std::string(PACKSIM_SOURCE_DIR) + "/assets/hsp.stl";

TEST(StlWriter, FormatAndNormals) {
  TriangleMesh m;
  m.vertices_m = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}};
  m.triangles = {{0, 1, 2}};
  std::ostringstream out;
  write_ascii_stl(out, m, "one");
  EXPECT_EQ(out.str(),
            "solid one\n"
            "  facet normal 0 0 1\n"
            "    outer loop\n"
            "      vertex 0 0 0\n"
            "      vertex 1 0 0\n"
            "      vertex 0 2 0\n"
            "    endloop\n"
            "  endfacet\n"
            "endsolid one\n");
}

TEST(StlWriter, RoundTripsThroughTheLoader) {
  const TriangleMesh cube = convex_hull_mesh(
      {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}});
  test::TempDir dir;
  std::ostringstream out;
  write_ascii_stl(out, cube, "cube");
  test::write_text(dir.file("cube.stl"), out.str());
  const TriangleMesh back = load_closed_mesh(dir.file("cube.stl"), 2.0);
  EXPECT_EQ(back.vertices_m.size(), 8u);
  EXPECT_EQ(back.triangles.size(), 12u);
  EXPECT_NEAR(signed_volume_m3(back), 8.0, 1e-12);  // scale 2: a 2 m cube
}

TEST(HspAsset, FileIsTheGeneratorOutput) {
  const std::string text = hsp_asset_text();
  if (std::getenv("PACKSIM_WRITE_ASSETS")) test::write_text(kAssetPath, text);
  ASSERT_TRUE(test::file_exists(kAssetPath)) << kAssetPath;
  EXPECT_EQ(test::read_text(kAssetPath), text)
      << "assets/hsp.stl differs from its generator (tests/geometry/stl_writer_test.cpp)";
}

}  // namespace
}  // namespace packsim
