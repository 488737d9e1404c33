// The text object: glyph outlines (inside test, crossings, normals, boxes) on outlines made by
// hand, where the answers can be worked out on paper, and the layout of POV-Ray's own fonts
// against the extents POV-Ray 3.7.0.10 prints for the same texts.
#include <doctest/doctest.h>

#include "lower/files.h"
#include "lower_test_util.h"
#include "trace/shape/text.h"

namespace povc {
namespace {

using trace::GlyphOutline;
using trace::PlacedGlyph;
using Vec3 = ir::Vec3;

// The unit square (0,0)-(1,1) as a TrueType contour (clockwise, all points on the curve).
std::shared_ptr<GlyphOutline> square() {
  auto g = std::make_shared<GlyphOutline>();
  trace::add_contour({0, 0, 1, 1}, {0, 1, 1, 0}, {true, true, true, true}, g->segments);
  g->x_max = g->y_max = 1;
  return g;
}

// A square with a square hole: two contours, the inner one inside out.
std::shared_ptr<GlyphOutline> frame() {
  auto g = square();
  trace::add_contour({0.25, 0.75, 0.75, 0.25}, {0.25, 0.25, 0.75, 0.75}, {true, true, true, true},
                     g->segments);
  return g;
}

TEST_CASE("text: a contour's segments, closing back to its first point") {
  const auto g = square();
  REQUIRE(g->segments.size() == 4);
  CHECK(g->segments[3].x1 == 0);
  CHECK(g->segments[3].y1 == 0);
  // Off-curve points: the control of a quadratic; two in a row meet at their midpoint.
  std::vector<trace::GlyphSegment> s;
  trace::add_contour({0, 1, 2, 3}, {0, 1, 1, 0}, {true, false, false, true}, s);
  REQUIRE(s.size() == 3);
  CHECK(s[0].curve);
  CHECK(s[0].x2 == 1.5);  // midpoint of (1,1) and (2,1)
  CHECK(s[1].curve);
  CHECK(s[1].x0 == 1.5);
  CHECK(s[1].x2 == 3);
  CHECK_FALSE(s[2].curve);  // (3,0) back to (0,0)
}

TEST_CASE("text: inside an outline by the even-odd rule") {
  const auto g = frame();
  CHECK(trace::inside_outline(*g, 0.1, 0.5));
  CHECK_FALSE(trace::inside_outline(*g, 0.5, 0.5));  // in the hole
  CHECK_FALSE(trace::inside_outline(*g, 1.5, 0.5));
  CHECK_FALSE(trace::inside_outline(*g, -0.5, 0.5));
  // A parabola's region: y from 0 up to the curve through (0,0), control (1,2), (2,0):
  // y(x) = x (2 - x), so (1, 0.9) is under it and (1, 1.1) above it.
  GlyphOutline bump;
  trace::add_contour({0, 1, 2}, {0, 2, 0}, {true, false, true}, bump.segments);
  CHECK(trace::inside_outline(bump, 1, 0.9));
  CHECK_FALSE(trace::inside_outline(bump, 1, 1.1));
  CHECK(trace::inside_outline(bump, 0.5, 0.7));  // y(0.5) = 0.75
  CHECK_FALSE(trace::inside_outline(bump, 0.5, 0.8));
}

TEST_CASE("text: a ray on the front face, worked out by hand") {
  // The square moved to x = 2, y = 1, 0.5 thick. A ray from (2.5, 1.5, -5) along +z meets the
  // face z = 0 at t = 5, normal -z; from behind it meets z = 0.5.
  const ir::ModelRef t = trace::make_text({PlacedGlyph{square(), 2, 1}}, 0.5, "", "");
  trace::ShapeHit hit;
  REQUIRE(t->intersect(Vec3(2.5, 1.5, -5), Vec3(0, 0, 1), 1e-6, 1e30, hit));
  CHECK(hit.t == doctest::Approx(5));
  CHECK(t->normal(Vec3(2.5, 1.5, 0), hit) == Vec3(0, 0, -1));
  REQUIRE(t->intersect(Vec3(2.5, 1.5, 5), Vec3(0, 0, -1), 1e-6, 1e30, hit));
  CHECK(hit.t == doctest::Approx(4.5));
  CHECK(t->normal(Vec3(2.5, 1.5, 0.5), hit) == Vec3(0, 0, 1));
  // Through the hole of the frame: nothing.
  const ir::ModelRef f = trace::make_text({PlacedGlyph{frame(), 0, 0}}, 1, "", "");
  CHECK_FALSE(f->intersect(Vec3(0.5, 0.5, -5), Vec3(0, 0, 1), 1e-6, 1e30, hit));
  // A wall: from (-3, 0.5, 0.25) along +x the left side x = 0 at t = 3, its normal along x
  // (POV-Ray's (dy, -dx) of the segment from (0,0) to (0,1): -x... turned towards the ray later).
  REQUIRE(f->intersect(Vec3(-3, 0.5, 0.25), Vec3(1, 0, 0), 1e-6, 1e30, hit));
  CHECK(hit.t == doctest::Approx(3));
  const Vec3 n = f->normal(Vec3(0, 0.5, 0.25), hit);
  CHECK(n.y == 0);
  CHECK(n.z == 0);
  CHECK(std::abs(n.x) > 0);
  // Beside the wall in z (z = 1.5 > thickness 1): missed.
  CHECK_FALSE(f->intersect(Vec3(-3, 0.5, 1.5), Vec3(1, 0, 0), 1e-6, 1e30, hit));
  // The next crossing after the wall: the hole's near side x = 0.25 at t = 3.25.
  REQUIRE(f->intersect(Vec3(-3, 0.5, 0.25), Vec3(1, 0, 0), 3 + 1e-9, 1e30, hit));
  CHECK(hit.t == doctest::Approx(3.25));
}

TEST_CASE("text: a curved wall's crossing and normal") {
  // The bump y = x (2 - x), 1 thick; a ray down from (0.5, 5, 0.5) meets it at y = 0.75, t = 4.25,
  // where the tangent is (1, 1): the normal (POV-Ray's tangent turned) is along +-(1, -1).
  GlyphOutline bump;
  trace::add_contour({0, 1, 2}, {0, 2, 0}, {true, false, true}, bump.segments);
  bump.x_max = 2;
  bump.y_max = 1;
  const ir::ModelRef t =
      trace::make_text({PlacedGlyph{std::make_shared<GlyphOutline>(bump), 0, 0}}, 1, "", "");
  trace::ShapeHit hit;
  REQUIRE(t->intersect(Vec3(0.5, 5, 0.5), Vec3(0, -1, 0), 1e-6, 1e30, hit));
  CHECK(hit.t == doctest::Approx(4.25));
  const Vec3 n = glm::normalize(t->normal(Vec3(0.5, 0.75, 0.5), hit));
  CHECK(std::abs(n.x + n.y) == doctest::Approx(0).epsilon(1e-9));
  CHECK(std::abs(n.x) == doctest::Approx(std::sqrt(0.5)));
}

TEST_CASE("text: inside and the glyph boxes") {
  const ir::ModelRef t =
      trace::make_text({PlacedGlyph{square(), 0, 0}, PlacedGlyph{frame(), 1.5, 0}}, 2, "", "");
  CHECK(t->inside(Vec3(0.5, 0.5, 1)));
  CHECK_FALSE(t->inside(Vec3(0.5, 0.5, 2.5)));  // behind the back face
  CHECK_FALSE(t->inside(Vec3(0.5, 0.5, -0.1)));
  CHECK(t->inside(Vec3(1.6, 0.5, 1)));
  CHECK_FALSE(t->inside(Vec3(2, 0.5, 1)));     // the second glyph's hole
  CHECK_FALSE(t->inside(Vec3(1.25, 0.5, 1)));  // between the glyphs
  // The string's box: both glyphs' outline boxes, 1e-6 deeper than the faces (POV-Ray's).
  const ir::Aabb b = t->bounds();
  CHECK(b.lo == Vec3(0, 0, -1e-6));
  CHECK(b.hi == Vec3(2.5, 1, 2 + 1e-6));
  // Empty: POV-Ray's box of an empty union.
  CHECK(trace::make_text({}, 1, "", "")->bounds().hi.x == 1e10);
}

TEST_CASE("text: a long string is found through its glyph tree") {
  std::vector<PlacedGlyph> glyphs;
  for (int k = 0; k < 100; ++k) glyphs.push_back(PlacedGlyph{square(), 1.5 * k, 0});
  const ir::ModelRef t = trace::make_text(glyphs, 1, "", "");
  trace::ShapeHit hit;
  for (int k : {0, 1, 37, 98, 99}) {
    REQUIRE(t->intersect(Vec3(1.5 * k + 0.5, 0.5, -1), Vec3(0, 0, 1), 1e-6, 1e30, hit));
    CHECK(hit.t == doctest::Approx(1));
    CHECK(t->inside(Vec3(1.5 * k + 0.5, 0.5, 0.5)));
  }
  CHECK_FALSE(t->intersect(Vec3(1.5 * 37 + 1.25, 0.5, -1), Vec3(0, 0, 1), 1e-6, 1e30, hit));
  // Along the row: the first glyph's left wall.
  REQUIRE(t->intersect(Vec3(-1, 0.5, 0.5), Vec3(1, 0, 0), 1e-6, 1e30, hit));
  CHECK(hit.t == doctest::Approx(1));
}

// POV-Ray's fonts, laid out and tilted as POV-Ray does: the extents it prints (3.7.0.10, its
// boxes held in single precision) for the same texts.
TEST_CASE("text: POV-Ray's fonts, extents as POV-Ray prints them") {
  const auto folder = lower::standard_include_folder();
  if (!folder) {
    MESSAGE("POV-Ray's include folder is not installed: skipped");
    return;
  }
  lower::CompileOptions options;
  options.library_paths.push_back(*folder);
  auto r = lower::test::run(
      "#declare T = text { ttf \"cyrvetic\" \"AV\" 1, 0 }\n"
      "#declare L = min_extent(T); #declare H = max_extent(T);\n"
      "#debug concat(vstr(3, L, \",\", 0, 9), \" \", vstr(3, H, \",\", 0, 9), \"\\n\")\n"
      "#declare U = text { internal 1 \"AV\" 1, 0 }\n"
      "#debug concat(vstr(3, max_extent(U), \",\", 0, 9), \"\\n\")\n"
      "#declare I = inside(T, <0.2, 0.1, 0.5>) + 2 * inside(T, <0.33, 0.45, 0.5>) + 4 * inside(T, <0.05, "
      "0.05, "
      "0.5>) + 8 * inside(T, <0.33, 0.6, 0.5>) + 16 * inside(T, <0.33, 0.6, 1.5>);\n"
      "#debug concat(str(I, 0, 0), \"\\n\")\n",
      options);
  REQUIRE(r->errors() == 0);
  double v[9];
  int in = -1;
  REQUIRE(std::sscanf(r->debug.c_str(), "%lf,%lf,%lf %lf,%lf,%lf\n%lf,%lf,%lf\n%d", &v[0], &v[1], &v[2],
                      &v[3], &v[4], &v[5], &v[6], &v[7], &v[8], &in) == 10);
  CHECK(in == 4);  // POV-Ray: of the five points only <0.05, 0.05, 0.5> (in the A's left foot) is inside
  // POV-Ray: min -0.000012706,-0.000017453,-0.000021735 max 1.188017488,0.728020728,1.000013828
  // (cyrvetic "AV"); internal font 1 (timrom) "AV": max 1.278017759,0.696022272,1.000013113.
  const double expected[9] = {-0.000012706, -0.000017453, -0.000021735, 1.188017488, 0.728020728,
                              1.000013828,  1.278017759,  0.696022272,  1.000013113};
  for (int k = 0; k < 9; ++k) CHECK(v[k] == doctest::Approx(expected[k]).epsilon(1e-6).scale(1));
}

}  // namespace
}  // namespace povc

namespace povc {
namespace {

// charset utf8: "AéV" (é as two UTF-8 bytes, one character) and crystal's Unicode map first;
// POV-Ray 3.7.0.10 prints these extents.
TEST_CASE("text: charset utf8, extents as POV-Ray prints them") {
  const auto folder = lower::standard_include_folder();
  if (!folder) {
    MESSAGE("POV-Ray's include folder is not installed: skipped");
    return;
  }
  lower::CompileOptions options;
  options.library_paths.push_back(*folder);
  auto r = lower::test::run(
      "global_settings { charset utf8 }\n"
      "#declare T = text { ttf \"timrom.ttf\" \"A\xc3\xa9V\" 1, 0 }\n"
      "#debug concat(vstr(3, min_extent(T), \",\", 0, 9), \" \", vstr(3, max_extent(T), \",\", 0, 9), "
      "\"\\n\")\n"
      "#declare C = text { ttf \"crystal.ttf\" \"Av\" 1, 0 }\n"
      "#debug concat(vstr(3, min_extent(C), \",\", 0, 9), \" \", vstr(3, max_extent(C), \",\", 0, 9), "
      "\"\\n\")\n",
      options);
  REQUIRE(r->errors() == 0);
  CHECK(r->warnings() == 1);  // timrom has no é (U+00E9): its glyph 0 stands in, as in POV-Ray
  double v[12];
  REQUIRE(std::sscanf(r->debug.c_str(), "%lf,%lf,%lf %lf,%lf,%lf\n%lf,%lf,%lf %lf,%lf,%lf", &v[0], &v[1],
                      &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8], &v[9], &v[10], &v[11]) == 12);
  const double expected[12] = {-0.000012147, -0.016017454, -0.000036378, 2.011017561,
                               0.696035087,  1.000013232,  -0.000011726, -0.002947140,
                               -0.000017490, 0.941911995,  0.671891451,  1.000012755};
  for (int k = 0; k < 12; ++k) CHECK(v[k] == doctest::Approx(expected[k]).epsilon(1e-6).scale(1));
}

}  // namespace
}  // namespace povc
