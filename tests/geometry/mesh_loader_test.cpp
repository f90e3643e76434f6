#include "geometry/mesh_loader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include <cmath>
#include <random>

#include "geometry/container.h"
#include "geometry/geometry_error.h"
#include "geometry/mesh_queries.h"
#include "geometry/table1.h"
#include "support/test_support.h"

namespace packsim {
namespace {

using Eigen::Vector3d;

const std::string kHsp = std::string(PACKSIM_SOURCE_DIR) + "/assets/hsp.stl";

// Runs `load` and returns the GeometryError it throws (fails the test when none).
template <class F>
GeometryError error_of(F load) {
  try {
    load();
  } catch (const GeometryError& e) {
    return e;
  }
  ADD_FAILURE() << "no GeometryError";
  return GeometryError("", "");
}

const char* kTetraFacets[] = {
    "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 "
    "0\nendloop\nendfacet\n",
    "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 "
    "1\nendloop\nendfacet\n",
    "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 "
    "0\nendloop\nendfacet\n",
    "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n",
};

std::string tetra_stl(int skip) {
  std::string s = "solid t\n";
  for (int i = 0; i < 4; ++i)
    if (i != skip) s += kTetraFacets[i];
  return s + "endsolid t\n";
}

TEST(MeshLoader, HspAssetIsClosedWithFourTriangles) {
  const TriangleMesh m = load_closed_mesh(kHsp, 1.0);
  EXPECT_EQ(m.triangles.size(), 4u);
  EXPECT_EQ(m.vertices_m.size(), 4u);  // STL's 12 corner copies merged
  // Volume of the whole HSP: V(h) = h^3/3 at h = a/sqrt 2; floats: 1e-6 relative.
  const double h = 0.15 / std::sqrt(2.0);
  EXPECT_NEAR(signed_volume_m3(m), h * h * h / 3, 1e-6 * h * h * h);

  const Container c = Container::from_mesh("mesh", m);
  EXPECT_EQ(c.wall_mesh().triangles.size(), 3u);
  EXPECT_NEAR(c.rim_height_m(), h, 1e-7);
}

TEST(MeshLoader, HspAssetAgreesWithTheConvexTetra1) {
  const Container mesh = Container::from_mesh("mesh", load_closed_mesh(kHsp, 1.0));
  const Tetrahedron t = table1_tetrahedron(1, 0.15);
  const Container convex = Container::convex("tetra1", {t.M, t.A, t.B, t.C});
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-0.08, 0.08), uz(-0.01, 0.115);
  int compared = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vector3d p(u(rng), u(rng), uz(rng));
    for (double clearance : {0.0, 0.0025}) {
      // The file holds floats: skip points within 1e-6 m of a clearance surface or the rim.
      if (std::abs(convex.wall_distance_m(p) - clearance) < 1e-6) continue;
      if (std::abs(p.z() - convex.rim_height_m()) < 1e-6) continue;
      EXPECT_EQ(mesh.contains(p, clearance), convex.contains(p, clearance)) << p.transpose();
      ++compared;
    }
  }
  EXPECT_GT(compared, 7900);
}

TEST(MeshLoader, ScaleMultipliesCoordinates) {
  const TriangleMesh m = load_closed_mesh(kHsp, 1000.0);  // as if the file were in mm
  double zmax = 0;
  for (const Vector3d& v : m.vertices_m) zmax = std::max(zmax, v.z());
  EXPECT_NEAR(zmax, 150.0 / std::sqrt(2.0), 1e-4);
}

TEST(MeshLoader, ObjWithSharedVerticesAndInwardFacesIsReoriented) {
  test::TempDir dir;
  // Unit tetrahedron with every face wound inward.
  test::write_text(dir.file("t.obj"),
                   "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                   "f 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n");
  const TriangleMesh m = load_closed_mesh(dir.file("t.obj"), 1.0);
  EXPECT_EQ(m.triangles.size(), 4u);
  EXPECT_NEAR(signed_volume_m3(m), 1.0 / 6, 1e-7);
}

TEST(MeshLoader, ClosedTetrahedronLoads) {
  test::TempDir dir;
  test::write_text(dir.file("t.stl"), tetra_stl(-1));
  EXPECT_EQ(load_closed_mesh(dir.file("t.stl"), 1.0).triangles.size(), 4u);
}

// Found by fuzz_mesh: a PLY whose face list is cut short made assimp's triangulation abort the
// program (an ai_assert on the primitive types its PLY reader had promised). The fuzzer's input,
// its first byte (the fuzz target's choice of extension) dropped.
TEST(MeshLoader, ACutPlyFaceListIsAnErrorNotAnAbort) {
  std::ifstream in(std::string(PACKSIM_SOURCE_DIR) + "/tests/fuzz/corpus/mesh/regress-ply-triangulate-abort.ply.bin",
                   std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1u);
  test::TempDir dir;
  const std::string path = dir.file("cut.ply");
  test::write_text(path, bytes.substr(1));
  const GeometryError e = error_of([&] { load_closed_mesh(path, 1.0); });
  EXPECT_EQ(e.key, "container.file");
}

struct BadMesh {
  const char* name;
  std::string file_name;  // in a temporary folder, unless absolute
  std::string text;  // empty: do not create the file
  std::string key;
  std::string message;  // a part the error must contain
};

class MeshLoaderErrors : public ::testing::TestWithParam<BadMesh> {};

TEST_P(MeshLoaderErrors, ThrowGeometryErrorNamingTheFile) {
  const BadMesh& bad = GetParam();
  test::TempDir dir;
  const std::string path = bad.file_name[0] == '/' ? bad.file_name : dir.file(bad.file_name);  // absolute: as it is
  if (!bad.text.empty()) test::write_text(path, bad.text);
  const GeometryError e = error_of([&] { load_closed_mesh(path, 1.0); });
  EXPECT_EQ(e.key, bad.key);
  EXPECT_NE(std::string(e.what()).find(bad.message), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
}

INSTANTIATE_TEST_SUITE_P(
    Files, MeshLoaderErrors,
    ::testing::Values(
        BadMesh{"Missing", "absent.stl", "", "container.file", "does not exist"},
        BadMesh{"MissingFace", "open.stl", tetra_stl(3), "container.file",
                "is not closed: 3 edges belong to only one triangle"},
        BadMesh{"ThirdTriangleOnAnEdge", "fin.stl",
                tetra_stl(-1) +
                    "solid f\nfacet normal 0 1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                    "vertex 0.5 0 -1\nendloop\nendfacet\nendsolid f\n",
                "container.file",
                "is not closed: 2 edges belong to only one triangle, "
                "1 edge belongs to more than two triangles"},
        BadMesh{"FlippedFace", "flipped.stl",
                std::string("solid t\n") + kTetraFacets[0] + kTetraFacets[1] + kTetraFacets[2] +
                    "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 0 1\nvertex 0 1 0\n"
                    "endloop\nendfacet\nendsolid t\n",
                "container.file", "is not consistently oriented: 3 edges are run"},
        BadMesh{"Garbage", "garbage.stl", "this is not a mesh \x01\x02\x03 at all\n",
                "container.file", "cannot read mesh file"},
        BadMesh{"GarbageObj", "garbage.obj", "\x7f\x45\x4c\x46 nonsense ### 1 2 3\n",
                "container.file", ""},
        BadMesh{"NoTriangles", "lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n",
                "container.file", ""},
        // Found by fuzz_mesh: assimp's PLY reader never returned on a header without its end.
        BadMesh{"PlyHeaderWithoutEnd", "endless.ply",
                std::string("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x") + std::string(34, '\0') +
                    "\nend!_header\n1\x0b\n2\n",
                "container.file", "its PLY header has no 'end_header' line"},
        // Found by fuzz_mesh: assimp passed the index 53 on, and the loader read past its points.
        BadMesh{"PlyFaceNamingAVertexThatIsNot", "past.ply",
                "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                "element face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                "3 0 2 1\n3 0 1 3\n3 0 3 53\n3 1 2 3\n",
                "container.file", "face 3 names vertex 53 of a mesh with 4 (numbered from 0)"},
        BadMesh{"Device", "/dev/zero", "", "container.file", "is not a regular file"},
        BadMesh{"PlyByItsFirstLine", "endless.mesh", "ply\nformat ascii 1.0\nelement vertex 3\n",
                "container.file", "its PLY header has no 'end_header' line"}),
    [](const ::testing::TestParamInfo<BadMesh>& info) { return info.param.name; });

}  // namespace
}  // namespace packsim
