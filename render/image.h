// Image: 8-bit RGB pixels, top row first, and its PNG encoding (libpng). Encoding is
// deterministic: no time stamp or other varying chunk, fixed compression settings, so the
// same pixels give the same bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace packsim::render {

struct Rgb {
  float r = 0, g = 0, b = 0;  // 0..1, sRGB-encoded as written to the file
};

struct Image {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3, row-major, top row first

  Image() = default;
  Image(int width, int height) : width_px(width), height_px(height), rgb(std::size_t(width) * height * 3, 0) {}
  const std::uint8_t* at(int x, int y) const { return &rgb[(std::size_t(y) * width_px + x) * 3]; }
  std::uint8_t* at(int x, int y) { return &rgb[(std::size_t(y) * width_px + x) * 3]; }
};

// Averages factor x factor blocks (supersampling anti-aliasing); dimensions must divide.
Image downsample(const Image& image, int factor);

// PNG bytes of the image (8-bit RGB). Throws std::runtime_error when libpng fails.
std::string encode_png(const Image& image);
// Decodes an 8-bit RGB or RGBA PNG (alpha dropped). Throws std::runtime_error naming the
// file when it cannot be read or is not such a PNG.
Image read_png(const std::string& path);
// Reads only the header: width and height in pixels (for any PNG). Throws like read_png.
void png_size(const std::string& path, int& width_px, int& height_px);

}  // namespace packsim::render
