// POV-Ray 3.7's heights from an image's samples (its image_height_at), in its single precision.
#include "trace/height_image.h"

#include <cstdint>

namespace povc::trace {
namespace {

uint16_t from_grey(float grey) { return static_cast<uint16_t>(grey * 65535.0f); }
uint16_t from_index(unsigned index) { return static_cast<uint16_t>(index * 256); }
// An 8-bit grey PNG: POV-Ray reads it as a grey palette put into an 8-bit grey image, so each
// level goes through its colour-to-grey sum (0.297, 0.589, 0.114 in single precision) and back
// to 8 bits by truncation; 85 of the 256 levels come out one lower. Measured against POV-Ray
// 3.7.0.10 for every level (white stays 255).
uint16_t from_grey_png8(unsigned v) {
  if (v >= 255) return 65535;
  const float g = static_cast<float>(v) / 255.0f;
  const float grey = g * 0.297f + g * 0.589f + g * 0.114f;
  const auto stored = static_cast<unsigned>(grey * 255.0f);
  return from_grey(static_cast<float>(stored) / 255.0f);
}
uint16_t from_rgb8(unsigned r, unsigned g) {
  // Red the high byte, green the low one: (r * 256 + g) * 255 with r and g in [0, 1]
  // (POV-Ray 3.7.0.10 gives 2760 for red 10, green 200).
  const float rf = static_cast<float>(r) / 255.0f, gf = static_cast<float>(g) / 255.0f;
  return static_cast<uint16_t>((rf * 256.0 + gf) * 255.0);
}
uint16_t from_rgb16(unsigned r, unsigned g, unsigned b) {
  const float rf = static_cast<float>(r) / 65535.0f, gf = static_cast<float>(g) / 65535.0f,
              bf = static_cast<float>(b) / 65535.0f;
  return from_grey(rf * 0.297f + gf * 0.589f + bf * 0.114f);
}

}  // namespace

bool height_grid_of(const DecodedImage& image, HeightGrid& grid, std::string& problem) {
  if (image.width < 2 || image.height < 2) {
    problem = "a height field needs an image of at least 2 x 2 pixels";
    return false;
  }
  grid.width = image.width;
  grid.depth = image.height;
  grid.heights.assign(static_cast<size_t>(image.width) * image.height, 0);
  const unsigned m = image.max_value;
  using L = DecodedImage::Layout;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const uint16_t* s = image.pixel(x, y);
      uint16_t& out = grid.heights[static_cast<size_t>(y) * image.width + x];
      if (image.layout == L::Palette)
        out = from_index(s[0]);
      else if (image.layout == L::Grey)
        out = image.grey_png8 && !image.alpha ? from_grey_png8(s[0])
                                              : from_grey(static_cast<float>(s[0]) / static_cast<float>(m));
      else if (m > 255)
        out = from_rgb16(s[0] * 65535u / m, s[1] * 65535u / m, s[2] * 65535u / m);
      else
        out = from_rgb8(s[0] * 255u / m, s[1] * 255u / m);
    }
  return true;
}

bool read_height_image(const std::string& path, ImageFileKind kind, HeightGrid& grid, std::string& problem) {
  DecodedImage image;
  return read_image_file(path, kind, image, problem) && height_grid_of(image, grid, problem);
}

}  // namespace povc::trace
