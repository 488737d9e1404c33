// height_field (trace/shape/height_field.cpp, trace/height_image.cpp): crossings, normals,
// inside tests and the heights of image pixels, hand-computed or POV-Ray 3.7.0.10's.
#include <cmath>
#include <filesystem>
#include <fstream>

#include "tests/unit/trace_test_util.h"
#include "trace/height_image.h"
#include "trace/shape/height_field.h"

using namespace povc;
using namespace povc::trace;
using namespace povc::trace::test;

namespace {

// A 2 x 2 grid: heights[row][x] with row 0 the image's top (z = 1).
HeightGrid grid2(uint16_t x0z1, uint16_t x1z1, uint16_t x0z0, uint16_t x1z0) {
  return {2, 2, {x0z1, x1z1, x0z0, x1z0}};
}

}  // namespace

TEST_CASE("height_field: a level field, the unit square at its height") {
  const Primitive h = keep_model(make_height_field(grid2(32768, 32768, 32768, 32768), false, 0, "test"));
  CHECK(hit_distance(h, ray({0.3, 2, 0.4}, {0, -1, 0})) == doctest::Approx(1.5));
  check_vec(hit_normal(h, ray({0.3, 2, 0.4}, {0, -1, 0})), {0, 1, 0});
  CHECK(hit_distance(h, ray({1.3, 2, 0.4}, {0, -1, 0})) == -1);  // beside it
  CHECK(inside(h, {0.5, 0.4, 0.5}));
  CHECK_FALSE(inside(h, {0.5, 0.6, 0.5}));
  CHECK_FALSE(inside(h, {1.5, 0.1, 0.5}));
}

TEST_CASE("height_field: the diagonal runs from (1, 0) to (0, 1)") {
  // Only the corner x = 1, z = 1 is raised: the lower triangle stays level at 0, the upper one
  // rises to it (y = h (x + z - 1)); the other diagonal would give y = h z / ... at (0.25, 0.25).
  const double top = 65535.0 / 65536.0;
  const Primitive h = keep_model(make_height_field(grid2(0, 65535, 0, 0), false, 0, "test"));
  CHECK(hit_distance(h, ray({0.25, 2, 0.25}, {0, -1, 0})) == doctest::Approx(2));
  CHECK(hit_distance(h, ray({0.75, 2, 0.75}, {0, -1, 0})) == doctest::Approx(2 - 0.5 * top));
  // The upper triangle's grid normal (0 - 65535, 1, 0 - 65535) in object space: (-1, 1, -1)
  // nearly (the unit height is 65536 grid units).
  check_vec(hit_normal(h, ray({0.75, 2, 0.75}, {0, -1, 0})), glm::normalize(Vec3(-65535, 65536, -65535)));
}

TEST_CASE("height_field: a slope, and water above the whole field hides it") {
  const Primitive h = keep_model(make_height_field(grid2(0, 65535, 0, 65535), false, 0, "test"));
  CHECK(hit_distance(h, ray({0.5, 2, 0.5}, {0, -1, 0})) == doctest::Approx(2 - 0.5 * 65535.0 / 65536.0));
  const Primitive w = keep_model(make_height_field(grid2(32768, 32768, 32768, 32768), false, 0.7, "test"));
  CHECK(hit_distance(w, ray({0.3, 2, 0.4}, {0, -1, 0})) == -1);
  CHECK(inside(w, {0.3, 0.4, 0.4}));        // below the water: inside
  CHECK_FALSE(inside(w, {0.3, 0.6, 0.4}));  // above the highest point: out, water or not (POV-Ray)
}

TEST_CASE("height_field: smooth normals blend the vertex normals") {
  // A level field: every vertex normal is straight up, so is the blend.
  const Primitive h = keep_model(make_height_field(grid2(1000, 1000, 1000, 1000), true, 0, "test"));
  check_vec(hit_normal(h, ray({0.3, 2, 0.7}, {0, -1, 0.1})), {0, 1, 0});
}

TEST_CASE("height images: POV-Ray's heights from grey and colour pixels") {
  // POV-Ray 3.7.0.10 (min_extent of 2 x 2 PNGs): grey 77 gives 19789, red 10 green 200 gives
  // 2760; PGM and PPM pixels convert the same way.
  const std::string dir = std::filesystem::temp_directory_path().string();
  const std::string pgm = dir + "/povc_unit_heights.pgm", ppm = dir + "/povc_unit_heights.ppm";
  std::ofstream(pgm) << "P2\n# grey\n2 2\n255\n77 77 0 255\n";
  std::ofstream(ppm) << "P3 2 2 255\n10 200 0  10 200 0  0 0 0  255 255 255\n";
  HeightGrid g;
  std::string problem;
  REQUIRE(read_height_image(pgm, ImageFileKind::Pgm, g, problem));
  CHECK(g.width == 2);
  CHECK(g.depth == 2);
  CHECK(g.heights[0] == 19789);
  CHECK(g.heights[2] == 0);
  CHECK(g.heights[3] == 65535);
  REQUIRE(read_height_image(ppm, ImageFileKind::Ppm, g, problem));
  CHECK(g.heights[0] == 2760);
  CHECK(g.heights[3] == 65535);  // white: (256 + 1) * 255
  CHECK_FALSE(read_height_image(pgm, ImageFileKind::Png, g, problem));
  CHECK(problem == "it is not a PNG file");
  std::ofstream(pgm) << "P2 1 1 255 7\n";
  CHECK_FALSE(read_height_image(pgm, ImageFileKind::Pgm, g, problem));
  CHECK(problem == "a height field needs an image of at least 2 x 2 pixels");
  std::filesystem::remove(pgm);
  std::filesystem::remove(ppm);
}
