// The die model: closed-form pip counts and areas, and assets/die.ply as its generator writes it.
//   PACKSIM_WRITE_ASSETS=1 ./build-render/tests/test_render --gtest_filter='DieAsset.*'
#include "render/die_model.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <tuple>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include "support/test_support.h"

namespace packsim::render {
namespace {

const std::string kAssetPath = std::string(PACKSIM_SOURCE_DIR) + "/assets/die.ply";

TEST(DieModel, OppositeFacesSumToSevenAndPipsCountTwentyOne) {
  int pips = 0;
  for (int v = 1; v <= 6; ++v) pips += static_cast<int>(pip_layout(v).size());
  EXPECT_EQ(pips, 21);
  const DieModel m = make_die_model();
  const std::map<std::tuple<int, int, int>, int> expected{{{1, 0, 0}, 1}, {{-1, 0, 0}, 6}, {{0, 1, 0}, 2},
                                                          {{0, -1, 0}, 5}, {{0, 0, 1}, 3}, {{0, 0, -1}, 4}};
  std::map<std::tuple<int, int, int>, int> pip_vertices;
  for (const DieVertex& v : m.vertices) {
    if (v.pip > 0) ++pip_vertices[{int(std::lround(v.normal.x())), int(std::lround(v.normal.y())), int(std::lround(v.normal.z()))}];
  }
  for (const auto& [normal, value] : expected) {
    EXPECT_EQ(pip_vertices[normal], value * 21) << value;  // hub + 20 rim vertices per pip
    const auto opposite = std::make_tuple(-std::get<0>(normal), -std::get<1>(normal), -std::get<2>(normal));
    EXPECT_EQ(value + expected.at(opposite), 7);
  }
}

TEST(DieModel, BodyLiesOnTheRoundedCube) {
  // Every body vertex is at distance `rounding` from the inner cube of half edge 0.5 - rounding.
  const double rounding = 0.1;
  const DieModel m = make_die_model(rounding);
  for (const DieVertex& v : m.vertices) {
    if (v.pip > 0) continue;
    const Eigen::Vector3f inner = v.position.cwiseMax(-0.4f).cwiseMin(0.4f);
    EXPECT_NEAR((v.position - inner).norm(), rounding, 1e-6);
    EXPECT_NEAR(v.normal.norm(), 1, 1e-6);
  }
  EXPECT_THROW(make_die_model(0.5), std::invalid_argument);
}

TEST(DieAsset, FileIsTheGeneratorOutputAndAssimpReadsIt) {
  const std::string text = die_model_ply(make_die_model());
  if (std::getenv("PACKSIM_WRITE_ASSETS")) packsim::test::write_text(kAssetPath, text);
  ASSERT_TRUE(packsim::test::file_exists(kAssetPath)) << kAssetPath;
  EXPECT_EQ(packsim::test::read_text(kAssetPath), text) << "assets/die.ply differs from make_die_model()";
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(kAssetPath, aiProcess_Triangulate);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumMeshes, 1u);
  EXPECT_EQ(scene->mMeshes[0]->mNumFaces, make_die_model().indices.size() / 3);
  EXPECT_TRUE(scene->mMeshes[0]->HasVertexColors(0));
}

}  // namespace
}  // namespace packsim::render
