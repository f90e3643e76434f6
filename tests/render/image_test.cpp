#include "render/image.h"

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace packsim::render {
namespace {

TEST(Image, PngRoundTripsPixelsAndSize) {
  Image image(5, 3);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = static_cast<std::uint8_t>(i * 7);
  test::TempDir dir;
  test::write_text(dir.file("a.png"), encode_png(image));
  const Image back = read_png(dir.file("a.png"));
  EXPECT_EQ(back.width_px, 5);
  EXPECT_EQ(back.height_px, 3);
  EXPECT_EQ(back.rgb, image.rgb);
  int w = 0, h = 0;
  png_size(dir.file("a.png"), w, h);
  EXPECT_EQ(w, 5);
  EXPECT_EQ(h, 3);
}

TEST(Image, EncodingIsDeterministic) {
  Image image(64, 64);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = static_cast<std::uint8_t>((i * 31) ^ (i >> 3));
  EXPECT_EQ(encode_png(image), encode_png(image));
}

TEST(Image, DownsampleAveragesBlocksWithRounding) {
  Image image(2, 2);
  const std::uint8_t values[4] = {0, 1, 1, 1};  // mean 0.75 rounds to 1
  for (int i = 0; i < 4; ++i) image.rgb[i * 3] = values[i];
  const Image small = downsample(image, 2);
  ASSERT_EQ(small.width_px, 1);
  EXPECT_EQ(small.rgb[0], 1);
}

TEST(Image, ReadingANonPngSaysSo) {
  test::TempDir dir;
  test::write_text(dir.file("x.png"), "not a png");
  try {
    read_png(dir.file("x.png"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not a PNG"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace packsim::render
