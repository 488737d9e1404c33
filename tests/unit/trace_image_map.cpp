// trace/image_map.cpp: where a point falls on an image and the colour it gets there, against
// positions and weights computed by hand from POV-Ray 3.7.0.10's rules (its imageutil.cpp).
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "trace/image_map.h"
#include "trace/image_read.h"

using namespace povc;
using namespace povc::trace;

namespace {

// A 4 x 2 image whose pixel (x, y) has red x / 4 and green y / 2 (row 0 the top).
ir::ImageMap ramp(bool once = false, int interpolate = 0) {
  auto data = std::make_shared<ir::ImageData>();
  data->width = 4;
  data->height = 2;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) data->pixels.push_back({x / 4.0f, y / 2.0f, 0.5f, 0, 0});
  ir::ImageMap m;
  m.data = data;
  m.width = 4;
  m.height = 2;
  m.once = once;
  m.interpolate = interpolate;
  return m;
}

}  // namespace

TEST_CASE("image_map planar: the unit square in x and y, the top row at y = 1") {
  const ir::ImageMap m = ramp();
  double x = 0, y = 0;
  REQUIRE(image_position(m, Vec3(0.1, 0.9, 7.0), x, y));  // z plays no part
  CHECK(x == doctest::Approx(0.4));
  CHECK(y == doctest::Approx(0.2));  // 2 - 0.9 * 2
  const ir::Pigment near_top = image_map_pigment(m, Vec3(0.1, 0.9, 0));
  CHECK(near_top.color.x == doctest::Approx(0.0));
  CHECK(near_top.color.y == doctest::Approx(0.0));  // row 0
  const ir::Pigment bottom_right = image_map_pigment(m, Vec3(0.9, 0.1, 0));
  CHECK(bottom_right.color.x == doctest::Approx(0.75));
  CHECK(bottom_right.color.y == doctest::Approx(0.5));  // row 1
  // Repeated: x = -0.1 is x = 0.9.
  CHECK(image_map_pigment(m, Vec3(-0.1, 0.1, 0)).color.x == doctest::Approx(0.75));
}

TEST_CASE("image_map repeat and offset: the square holds 2 x 1 images, moved a quarter image") {
  ir::ImageMap m = ramp();
  m.width = 8;            // repeat <2, 1>
  m.offset_x = -0.25 * 4;  // offset <0.25, 0>
  double x = 0, y = 0;
  // u = 0.3 * 8 = 2.4, less the offset's pixel: 1.4.
  REQUIRE(image_position(m, Vec3(0.3, 0.5, 0), x, y));
  CHECK(x == doctest::Approx(1.4));
}

TEST_CASE("image_map once: clear white off the square") {
  const ir::ImageMap m = ramp(true);
  const ir::Pigment off = image_map_pigment(m, Vec3(1.2, 0.5, 0));
  CHECK(off.color == Vec3(1.0));
  CHECK(off.transmit == 1.0);
  CHECK(image_map_pigment(m, Vec3(0.5, 0.5, 0)).transmit == 0.0);
}

TEST_CASE("image_map interpolate 2: bilinear between the four pixels around the point") {
  const ir::ImageMap m = ramp(false, 2);
  // x = 0.3 * 4 = 1.2 -> 1.7 after the half-pixel shift: 0.7 of pixel 1, 0.3 of pixel 0.
  // y = 2 - 0.5 * 2 = 1 -> 1.5: half of row 1 (green 0.5), half of row 0 (green 0).
  const ir::Pigment c = image_map_pigment(m, Vec3(0.3, 0.5, 0));
  CHECK(c.color.x == doctest::Approx(0.7 * 0.25 + 0.3 * 0.0).epsilon(1e-6));
  CHECK(c.color.y == doctest::Approx(0.25).epsilon(1e-6));
}

TEST_CASE("image_map spherical: longitude from +x towards +z, latitude up") {
  ir::ImageMap m = ramp();
  m.map_type = ir::ImageMapType::Spherical;
  double x = 0, y = 0;
  // +z is a quarter turn: x = 0.25 * 4; the equator: y = 2 - 0.5 * 2.
  REQUIRE(image_position(m, Vec3(0, 0, 1), x, y));
  CHECK(x == doctest::Approx(1.0));
  CHECK(y == doctest::Approx(1.0));
  CHECK_FALSE(image_position(m, Vec3(0, 0, 0), x, y));  // no direction: off the image
}

TEST_CASE("image_pattern: the grey of the colour, 0 off a `once` image") {
  ir::ImageMap m = ramp(true);
  const double grey = 0.75f * 0.297f + 0.5f * 0.589f + 0.5f * 0.114f;
  CHECK(image_pattern_value(m, Vec3(0.9, 0.1, 0)) == doctest::Approx(grey).epsilon(1e-6));
  CHECK(image_pattern_value(m, Vec3(2, 0.1, 0)) == 0.0);
}

TEST_CASE("bump_map: a flat image leaves the normal as it is") {
  auto data = std::make_shared<ir::ImageData>();
  data->width = data->height = 3;
  data->pixels.assign(9, {0.5f, 0.5f, 0.5f, 0, 0});
  ir::ImageMap m;
  m.data = data;
  m.width = m.height = 3;
  const Vec3 n = bump_map_normal(m, 2.0, Vec3(0.5, 0.5, 0), Vec3(0, 0, -1));
  CHECK(n.x == doctest::Approx(0.0));
  CHECK(n.y == doctest::Approx(0.0));
  CHECK(n.z == doctest::Approx(-1.0));
}

TEST_CASE("GIF: the LZW codes give the palette indices; a file cut short is an error") {
  // 2 x 2, a palette of black and white, 9-bit codes clear, 0, 1, 1, 0, end (by hand).
  const unsigned char gif[] = {'G', 'I', 'F', '8', '9', 'a', 2, 0, 2, 0, 0x80, 0, 0, 0, 0, 0, 255, 255, 255,
                               0x2c, 0, 0, 0, 0, 2, 0, 2, 0, 0, 8, 7, 0x00, 0x01, 0x04, 0x08, 0x00, 0x20,
                               0x20, 0, 0x3b};
  const std::string path = std::filesystem::temp_directory_path().string() + "/povc_unit_image.gif";
  auto write = [&](size_t n) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(gif), static_cast<std::streamsize>(n));
  };
  write(sizeof gif);
  DecodedImage img;
  std::string problem;
  REQUIRE(read_image_file(path, ImageFileKind::Gif, img, problem));
  CHECK(img.layout == DecodedImage::Layout::Palette);
  REQUIRE(img.samples.size() == 4);
  CHECK(img.samples[0] == 0);
  CHECK(img.samples[1] == 1);
  CHECK(img.samples[2] == 1);
  CHECK(img.samples[3] == 0);
  CHECK(img.palette.at(1)[0] == 255);
  write(sizeof gif - 7);  // the codes after the first pixel cut off
  CHECK_FALSE(read_image_file(path, ImageFileKind::Gif, img, problem));
  CHECK(problem == "a bad GIF file: it ends before its last pixel");
  std::filesystem::remove(path);
}
