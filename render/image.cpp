#include "render/image.h"

#include <png.h>

#include <csetjmp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace packsim::render {

Image downsample(const Image& image, int factor) {
  if (factor == 1) return image;
  const int w = image.width_px / factor, h = image.height_px / factor;
  Image out(w, h);
  const int n = factor * factor;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < factor; ++dy) {
        const std::uint8_t* p = image.at(x * factor, y * factor + dy);
        for (int dx = 0; dx < factor; ++dx, p += 3) {
          sum[0] += p[0];
          sum[1] += p[1];
          sum[2] += p[2];
        }
      }
      std::uint8_t* q = out.at(x, y);
      // Integer rounding keeps the result independent of floating-point settings.
      for (int c = 0; c < 3; ++c) q[c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  }
  return out;
}

namespace {

// libpng reports errors by longjmp; the message is kept here for the exception thrown after.
struct PngError {
  std::string message;
};

void on_png_error(png_structp png, png_const_charp message) {
  static_cast<PngError*>(png_get_error_ptr(png))->message = message;
  std::longjmp(png_jmpbuf(png), 1);
}
void on_png_warning(png_structp, png_const_charp) {}

void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}
void no_flush(png_structp) {}

// Only C frames lie between setjmp and the longjmp (libpng's), so no destructor is skipped.
bool write_png_rows(png_structp png, png_infop info, const Image& image) {
  if (setjmp(png_jmpbuf(png))) return false;
  // Level 6 and the default filters: a fair size/speed trade-off, and fixed, so bytes repeat.
  png_set_compression_level(png, 6);
  png_set_IHDR(png, info, image.width_px, image.height_px, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height_px; ++y) png_write_row(png, const_cast<png_bytep>(image.at(0, y)));
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

std::string encode_png(const Image& image) {
  std::string bytes;
  PngError error;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  if (!png) throw std::runtime_error("libpng: cannot create a write struct");
  png_infop info = png_create_info_struct(png);
  png_set_write_fn(png, &bytes, append_bytes, no_flush);
  const bool ok = info && write_png_rows(png, info, image);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw std::runtime_error("libpng: " + error.message);
  return bytes;
}

namespace {

struct PngHeader {
  int width_px = 0, height_px = 0, bit_depth = 0, color_type = 0;
};

// Reads the header and, when `image` is given, the pixels (8-bit RGB/RGBA only).
bool read_png_file(png_structp png, png_infop info, std::FILE* file, PngHeader& header, Image* image) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  header.width_px = static_cast<int>(png_get_image_width(png, info));
  header.height_px = static_cast<int>(png_get_image_height(png, info));
  header.bit_depth = png_get_bit_depth(png, info);
  header.color_type = png_get_color_type(png, info);
  if (!image) return true;
  if (header.bit_depth != 8 || (header.color_type != PNG_COLOR_TYPE_RGB && header.color_type != PNG_COLOR_TYPE_RGB_ALPHA)) {
    return true;  // the caller reports the unsupported format
  }
  if (header.color_type == PNG_COLOR_TYPE_RGB_ALPHA) png_set_strip_alpha(png);
  png_read_update_info(png, info);
  *image = Image(header.width_px, header.height_px);
  for (int y = 0; y < header.height_px; ++y) png_read_row(png, image->at(0, y), nullptr);
  return true;
}

PngHeader read_png_into(const std::string& path, Image* image) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, 8, file) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    std::fclose(file);
    throw std::runtime_error(path + ": not a PNG file");
  }
  PngError error;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  PngHeader header;
  const bool ok = info && read_png_file(png, info, file, header, image);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(file);
  if (!ok) throw std::runtime_error(path + ": libpng: " + error.message);
  return header;
}

}  // namespace

void png_size(const std::string& path, int& width_px, int& height_px) {
  const PngHeader h = read_png_into(path, nullptr);
  width_px = h.width_px;
  height_px = h.height_px;
}

Image read_png(const std::string& path) {
  Image image;
  const PngHeader h = read_png_into(path, &image);
  if (image.rgb.empty()) {
    throw std::runtime_error(path + ": expected an 8-bit RGB or RGBA PNG (bit depth " + std::to_string(h.bit_depth) +
                             ", colour type " + std::to_string(h.color_type) + ")");
  }
  return image;
}

}  // namespace packsim::render
