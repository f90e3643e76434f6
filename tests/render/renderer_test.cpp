// Pixels of known scenes: the colours, positions and outlines a reader relies on.
#include "render/renderer.h"

#include <cmath>

#include <gtest/gtest.h>

#include "render/colors.h"
#include "render_fixtures.h"

namespace packsim::render {
namespace {

using test::container_of;
using test::hsp_crystal;
using test::keep_for_review;

// One context for the whole binary, as a program rendering many frames would hold it.
Renderer& renderer() {
  static Renderer r;
  return r;
}

// Green in hue, whatever the shading: the green channel well above the other two.
bool is_green(const std::uint8_t* p) { return p[1] >= 1.25 * std::max(p[0], p[2]) + 8; }
int luminance(const std::uint8_t* p) { return (299 * p[0] + 587 * p[1] + 114 * p[2]) / 1000; }

Scene crystal_scene(int structure, int layers = 8) {
  const DumpFrame f = hsp_crystal(0.005, layers, structure);
  static const Container hsp = container_of(ContainerKind::Tetra1, 0.06);
  return build_scene(f.snapshot, particle_colors(f, ColorChoice{ColorBy::Structure, ""}).rgb, &hsp);
}

// Pixels whose centre falls inside a sphere's projected disc (orthographic views), shrunk by
// one pixel so anti-aliased rims and neighbours' edges do not count.
template <class F>
void for_each_particle_pixel(const Scene& scene, const Camera& camera, F&& f) {
  std::vector<char> inside(std::size_t(camera.width_px) * camera.height_px, 0);
  const double px_per_m = camera.height_px / (2 * camera.half_height_m);
  for (const SphereInstance& s : scene.spheres) {
    const Eigen::Vector2d c = camera.pixel_of(s.centre_m);
    const double r = s.radius_m * px_per_m - 1;
    for (int y = int(c.y() - r); y <= int(c.y() + r) + 1; ++y)
      for (int x = int(c.x() - r); x <= int(c.x() + r) + 1; ++x) {
        if (x < 0 || y < 0 || x >= camera.width_px || y >= camera.height_px) continue;
        if (std::hypot(x + 0.5 - c.x(), y + 0.5 - c.y()) < r) inside[std::size_t(y) * camera.width_px + x] = 1;
      }
  }
  for (int y = 0; y < camera.height_px; ++y)
    for (int x = 0; x < camera.width_px; ++x)
      if (inside[std::size_t(y) * camera.width_px + x]) f(x, y);
}

TEST(Renderer, IdealHspCrystalColouredByStructureIsMostlyGreen) {
  for (const char* view : {"top", "iso", "side"}) {
    const Scene scene = crystal_scene(1);
    const Camera camera = frame_camera(parse_view(view), scene.extent, 480, 360);
    const Image image = renderer().render(scene, camera);
    keep_for_review(image, std::string("hsp_fcc_") + view);
    int green = 0, total = 0;
    for_each_particle_pixel(scene, camera, [&](int x, int y) {
      ++total;
      green += is_green(image.at(x, y));
    });
    ASSERT_GT(total, 1000) << view;
    // Shadowed and occluded pixels stay green in hue; the walls' tint and the edges over the
    // particles take a few percent.
    EXPECT_GT(double(green) / total, 0.9) << view << ": " << green << " of " << total;
  }
}

TEST(Renderer, TheSameCrystalLabelledOtherHasNoGreen) {
  const Scene scene = crystal_scene(0);
  const Camera camera = frame_camera(parse_view("top"), scene.extent, 480, 360);
  const Image image = renderer().render(scene, camera);
  int green = 0, total = 0;
  for_each_particle_pixel(scene, camera, [&](int x, int y) {
    ++total;
    green += is_green(image.at(x, y));
  });
  EXPECT_GT(total, 1000);
  EXPECT_EQ(green, 0);
}

TEST(Renderer, EmptyContainerDrawsItsEdges) {
  // HSP seen from the top: the edges MA, MB, MC run from the apex (image centre of the
  // square) to the rim corners A, B, C; the rim AB, BC, CA closes the triangle.
  const Container hsp = container_of(ContainerKind::Tetra1, 0.1);
  const Scene scene = build_scene(Snapshot{}, {}, &hsp);
  const Camera camera = frame_camera(parse_view("top"), scene.extent, 400, 400);
  const Image image = renderer().render(scene, camera);
  keep_for_review(image, "empty_hsp_top");
  const double a = 0.1, h = a / std::sqrt(2.0);
  const Eigen::Vector3d M(0, 0, 0), A(-a / 2, -a / 2, h), B(a / 2, -a / 2, h), C(a / 2, a / 2, h);
  for (const auto& [p, q] : {std::pair{M, A}, {M, B}, {M, C}, {A, B}, {B, C}, {C, A}}) {
    for (double t : {0.25, 0.5, 0.75}) {
      const Eigen::Vector2d px = camera.pixel_of(p + t * (q - p));
      EXPECT_LT(luminance(image.at(int(px.x()), int(px.y()))), 110) << "edge pixel at " << px.transpose();
    }
  }
  // Outside the container: background; inside the triangle: the wall's tint, bluish.
  const std::uint8_t* corner = image.at(camera.pixel_of(Eigen::Vector3d(-a / 2, a / 2, 0)).cast<int>().x() + 2,
                                        camera.pixel_of(Eigen::Vector3d(-a / 2, a / 2, 0)).cast<int>().y() + 2);
  EXPECT_EQ(luminance(corner), 255);
  const Eigen::Vector2d inside = camera.pixel_of(Eigen::Vector3d(0.25 * a, -0.1 * a, 0));
  const std::uint8_t* tint = image.at(int(inside.x()), int(inside.y()));
  EXPECT_GT(tint[2], tint[0] + 8);
  EXPECT_GT(luminance(tint), 150);
}

TEST(Renderer, TopViewPutsASphereWhereTheDocumentedCameraSays) {
  // docs/rendering.md, top view: s = min(W / (dx (1 + 2 m)), H / (dy (1 + 2 m))) pixels per
  // metre, column = W/2 + (x - x_mid) s, row = H/2 - (y - y_mid) s, with m = 0.04 and the
  // scene box's middle (x_mid, y_mid) and extent (dx, dy).
  const Container box = test::box_container(0.1, 0.08, 0.05);
  Snapshot one;
  ParticleRecord p;
  p.position_m = {0.013, -0.021, 0.004};
  p.radius_m = 0.004;
  one.particles.push_back(p);
  const Scene with = build_scene(one, {Rgb{0.9f, 0.2f, 0.2f}}, &box);
  const Scene without = build_scene(Snapshot{}, {}, &box);
  const int W = 400, H = 300;
  const Camera camera = frame_camera(parse_view("top"), with.extent, W, H);
  RenderSettings flat;
  flat.shadows = false;
  const Image a = renderer().render(with, camera, flat);
  const Image b = renderer().render(without, camera, flat);
  keep_for_review(a, "one_sphere_top");
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::uint8_t *pa = a.at(x, y), *pb = b.at(x, y);
      const int diff = std::abs(pa[0] - pb[0]) + std::abs(pa[1] - pb[1]) + std::abs(pa[2] - pb[2]);
      if (diff > 30) {
        sx += x + 0.5;
        sy += y + 0.5;
        ++n;
      }
    }
  ASSERT_GT(n, 0);
  const double m = 0.04, s = std::min(W / (0.1 * (1 + 2 * m)), H / (0.08 * (1 + 2 * m)));
  const double column = W / 2.0 + (0.013 - 0) * s, row = H / 2.0 - (-0.021 - 0) * s;
  // The centroid of the sphere's pixels: within half a pixel (its rim is anti-aliased).
  EXPECT_NEAR(sx / n, column, 0.5);
  EXPECT_NEAR(sy / n, row, 0.5);
  // Its area: pi (r s)^2, within 10 % (rim pixels that differ by less than the threshold).
  EXPECT_NEAR(n, 3.14159265 * std::pow(0.004 * s, 2), 0.1 * 3.14159265 * std::pow(0.004 * s, 2));
}

TEST(Renderer, RendersAreByteIdentical) {
  const Scene scene = crystal_scene(1, 6);
  const Camera camera = frame_camera(parse_view("iso"), scene.extent, 320, 240);
  const Image first = renderer().render(scene, camera);
  Renderer another;  // a fresh context too
  const Image second = another.render(scene, camera);
  EXPECT_EQ(first.rgb, second.rgb);
  EXPECT_EQ(encode_png(first), encode_png(second));
}

// Dark pixels over the top face of one die of edge e at the origin, seen from the top.
double pip_fraction(const Eigen::Quaterniond& orientation) {
  Snapshot one;
  ParticleRecord p;
  p.position_m = {0, 0, 0.005};
  p.half_extents_m = {0.005, 0.005, 0.005};
  p.orientation = orientation;
  one.particles.push_back(p);
  const Container box = test::box_container(0.04, 0.04, 0.02);
  const Scene scene = build_scene(one, {Rgb{0.95f, 0.93f, 0.88f}}, &box);
  const Camera camera = frame_camera(parse_view("top"), scene.extent, 400, 400);
  const Image image = renderer().render(scene, camera);
  keep_for_review(image, "die_top_" + std::to_string(int(std::round(orientation.w() * 100))));
  // The flat part of the face (the rounding is 0.1 edge on each side).
  const Eigen::Vector2d lo = camera.pixel_of({-0.004, 0.004, 0.01}), hi = camera.pixel_of({0.004, -0.004, 0.01});
  int dark = 0, total = 0;
  for (int y = int(lo.y()); y < int(hi.y()); ++y)
    for (int x = int(lo.x()); x < int(hi.x()); ++x) {
      ++total;
      dark += luminance(image.at(x, y)) < 80;
    }
  return double(dark) / total;
}

TEST(Renderer, DiceShowTheirPipsOnTheFaceUp) {
  // Face 3 is +z; a quarter turn about +y brings face 6 (-x) up. Pip area over the flat
  // face (0.8 edge square): n pi 0.085^2 / 0.64 = 0.106 for 3, 0.213 for 6.
  const double three = pip_fraction(Eigen::Quaterniond::Identity());
  const double six = pip_fraction(Eigen::Quaterniond(Eigen::AngleAxisd(3.14159265358979 / 2, Eigen::Vector3d::UnitY())));
  EXPECT_NEAR(three, 0.106, 0.03);
  EXPECT_NEAR(six, 0.213, 0.05);
}

}  // namespace
}  // namespace packsim::render
