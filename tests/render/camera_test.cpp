// Camera conventions of docs/rendering.md, and the --view grammar.
#include "render/camera.h"

#include <gtest/gtest.h>

namespace packsim::render {
namespace {

TEST(Camera, NamedViewsFollowTheDocumentedAxes) {
  const Aabb box{{-1, -2, 0}, {1, 2, 3}};
  const Camera top = frame_camera(parse_view("top"), box, 100, 100);
  EXPECT_TRUE(top.right.isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_TRUE(top.up.isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(top.forward.isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  const Camera side = frame_camera(parse_view("side"), box, 100, 100);
  EXPECT_TRUE(side.right.isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_TRUE(side.up.isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(side.forward.isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  // iso looks from azimuth 135 deg, 30 deg up: towards (1, -1, -tan 30) / norm.
  const Camera iso = frame_camera(parse_view("iso"), box, 100, 100);
  EXPECT_TRUE(iso.forward.isApprox(Eigen::Vector3d(0.5 * std::sqrt(1.5), -0.5 * std::sqrt(1.5), -0.5), 1e-12));
  EXPECT_NEAR(iso.up.z(), std::cos(30 * 3.14159265358979 / 180), 1e-12);
}

TEST(Camera, TopViewPixelFormula) {
  // column = W/2 + (x - x_mid) s, row = H/2 - (y - y_mid) s,
  // s = min(W / (dx (1 + 2 m)), H / (dy (1 + 2 m))).
  const Aabb box{{-0.02, 0.01, 0}, {0.06, 0.05, 0.03}};
  const int W = 640, H = 480;
  const Camera c = frame_camera(parse_view("top"), box, W, H);
  const double m = kFrameMargin, s = std::min(W / (0.08 * (1 + 2 * m)), H / (0.04 * (1 + 2 * m)));
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.0, 0.02, 0.01), Eigen::Vector3d(0.05, 0.045, 0.0)}) {
    const Eigen::Vector2d px = c.pixel_of(p);
    EXPECT_NEAR(px.x(), W / 2.0 + (p.x() - 0.02) * s, 1e-9);
    EXPECT_NEAR(px.y(), H / 2.0 - (p.y() - 0.03) * s, 1e-9);
  }
}

TEST(Camera, PerspectiveKeepsTheSceneInTheFrame) {
  const Aabb box{{-1, -1, 0}, {1, 1, 2}};
  const Camera c = frame_camera(parse_view("az=30,el=20,fov=40"), box, 400, 300);
  EXPECT_FALSE(c.orthographic);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 2 : 0);
    const Eigen::Vector2d px = c.pixel_of(corner);
    EXPECT_GE(px.x(), 0);
    EXPECT_LE(px.x(), 400);
    EXPECT_GE(px.y(), 0);
    EXPECT_LE(px.y(), 300);
  }
}

TEST(Camera, ZoomMagnifiesAboutTheFrameCentre) {
  const Aabb box{{-1, -1, 0}, {1, 1, 1}};
  const Camera one = frame_camera(parse_view("az=-90,el=90"), box, 200, 200);
  const Camera two = frame_camera(parse_view("az=-90,el=90,zoom=2"), box, 200, 200);
  EXPECT_NEAR(two.half_height_m, one.half_height_m / 2, 1e-12);
}

struct BadView {
  const char* text;
  const char* says;
};

class BadViews : public testing::TestWithParam<BadView> {};

TEST_P(BadViews, SayWhatWasExpectedAndFound) {
  try {
    parse_view(GetParam().text);
    FAIL() << GetParam().text;
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("expected top, side, iso or az=DEG,el=DEG"), std::string::npos) << what;
    EXPECT_NE(what.find(std::string("got '") + GetParam().text + "'"), std::string::npos) << what;
    EXPECT_NE(what.find(GetParam().says), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(Table, BadViews,
                         testing::Values(BadView{"front", "'front' is not KEY=VALUE"},
                                         BadView{"az=10", "az and el are both needed"},
                                         BadView{"az=x,el=3", "az is not a number"},
                                         BadView{"az=1,el=91", "el must be within"},
                                         BadView{"az=1,el=2,fov=0", "fov must be > 0"},
                                         BadView{"az=1,el=2,zoom=-1", "zoom must be > 0"},
                                         BadView{"az=1,az=2,el=0", "az given twice"},
                                         BadView{"az=1,el=2,roll=3", "unknown key 'roll'"}));

}  // namespace
}  // namespace packsim::render
