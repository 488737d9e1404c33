// trace/normal: the normal patterns' pieces and whole normals at chosen points, the scene read by
// lower/ from its text. Expected values are hand computations from POV-Ray 3.7's definitions
// (its normal.cpp and pattern.cpp), written next to the checks.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "lower_test_util.h"
#include "trace/noise.h"
#include "trace/normal.h"

using namespace povc;
using namespace povc::lower::test;
using trace::Vec3;

namespace {

// The first object's normal pattern, from `sphere { 0, 1 SURFACE }`.
ir::Normal normal_of(const std::string& surface, const std::string& before = "") {
  auto r = run(before + "sphere { 0, 1 " + surface + " }\n");
  REQUIRE(r->scene);
  REQUIRE(r->errors() == 0);
  const ir::Scene& s = *r->scene;
  REQUIRE(s.objects.size() == 1);
  REQUIRE(s.objects[0].normal < s.normals.size());
  return s.normals[s.objects[0].normal];
}

// One normal, perturbed on its own.
Vec3 tilted(const ir::Normal& nm, const Vec3& p, const Vec3& n, int waves) {
  return trace::perturb_normal(std::vector<ir::Normal>{nm}, 0, p, n, waves);
}

void check_normal_vec(const Vec3& v, double x, double y, double z) {
  CHECK(v.x == doctest::Approx(x));
  CHECK(v.y == doctest::Approx(y));
  CHECK(v.z == doctest::Approx(z));
}

}  // namespace

TEST_CASE("normal: quilt_cubic runs from 0 to 2/sqrt(3), the controls bending it between") {
  CHECK(trace::quilt_cubic(0.0, 1, 1) == doctest::Approx(0.0));
  CHECK(trace::quilt_cubic(1.0, 0.3, 0.7) == doctest::Approx(1.154700538));  // t^3 only
  // t = 0.5, both controls 1: (0.125 + 3 * 0.5 * 0.25 + 3 * 0.25 * 0.5) * 1.154700538.
  CHECK(trace::quilt_cubic(0.5, 1, 1) == doctest::Approx(0.875 * 1.154700538));
  // control0 0, control1 0: only t^3 is left.
  CHECK(trace::quilt_cubic(0.5, 0, 0) == doctest::Approx(0.125 * 1.154700538));
}

TEST_CASE("normal: a slope_map is Hermite's cubic between its entries, flat outside them") {
  const std::vector<ir::SlopeMapEntry> line = {{0, 0, 1}, {1, 1, 1}};
  CHECK(trace::slope_map_value(line, 0.5) == doctest::Approx(0.5));  // slopes 1: the straight line
  const std::vector<ir::SlopeMapEntry> flat = {{0, 0, 0}, {1, 1, 0}};
  // Slopes 0: 3 t^2 - 2 t^3; at 0.25, 0.1875 - 0.03125.
  CHECK(trace::slope_map_value(flat, 0.25) == doctest::Approx(0.15625));
  CHECK(trace::slope_map_value(flat, 0.5) == doctest::Approx(0.5));
  const std::vector<ir::SlopeMapEntry> mid = {{0.2, 0.3, 0}, {0.8, 0.9, 0}};
  CHECK(trace::slope_map_value(mid, 0.1) == doctest::Approx(0.3));   // before the first: its height
  CHECK(trace::slope_map_value(mid, 0.9) == doctest::Approx(0.9));   // past the last: its height
  CHECK(trace::slope_map_value({}, 0.42) == doctest::Approx(0.42));  // no map: the value itself
}

TEST_CASE("normal: the mirror ray off a tilted normal is kept out of the surface") {
  const Vec3 raw(0, 1, 0);
  // Untilted: the plain mirror direction.
  const Vec3 d = glm::normalize(Vec3(1, -1, 0));
  check_normal_vec(trace::reflect_tilted(d, raw, raw), d.x, -d.y, 0);
  // A grazing ray off a normal tilted forward: the mirror ray points into the tilted surface
  // too, so it is mirrored off the real one (d with its y negated).
  const Vec3 g = glm::normalize(Vec3(1, -0.1, 0));
  const Vec3 forward = glm::normalize(Vec3(1, 1, 0));
  const Vec3 off_raw = trace::reflect_tilted(g, forward, raw);
  check_normal_vec(off_raw, g.x, -g.y, 0);
  // Straight down onto a slightly tilted normal: the mirror ray leaves the tilted surface but
  // enters the real one: its component into the real surface is turned back.
  const Vec3 down(0, -1, 0);
  const Vec3 tilt = glm::normalize(Vec3(1, 0.1, 0));
  const Vec3 r = down - 2.0 * glm::dot(down, tilt) * tilt;  // (0.198, -0.980, 0)
  REQUIRE(glm::dot(r, raw) < 0);
  REQUIRE(glm::dot(r, tilt) > 0);
  const Vec3 back = glm::normalize(Vec3(r.x, -r.y, 0));
  check_normal_vec(trace::reflect_tilted(down, tilt, raw), back.x, back.y, back.z);
}

TEST_CASE("normal: bumps adds bump_size times POV-Ray's vector noise, then normalises") {
  const ir::Normal nm = normal_of("normal { bumps 0.4 }");
  CHECK(nm.kind == ir::NormalKind::Bumps);
  CHECK(nm.amount == doctest::Approx(0.4));
  const Vec3 p(0.3, 1.7, -2.2);
  const Vec3 expected = glm::normalize(Vec3(0, 1, 0) + 0.4 * trace::dnoise(p));
  const Vec3 got = tilted(nm, p, Vec3(0, 1, 0), 10);
  check_normal_vec(got, expected.x, expected.y, expected.z);
  CHECK(glm::length(got) == doctest::Approx(1.0));
}

TEST_CASE("normal: a scaled bumps normal samples the noise at the point scaled down") {
  const ir::Normal nm = normal_of("normal { bumps 0.4 scale 0.5 }");
  const Vec3 p(0.3, 1.7, -2.2);
  // A uniform scale leaves the normal's direction alone; the noise is read at p / 0.5.
  const Vec3 expected = glm::normalize(Vec3(0, 1, 0) + 0.4 * trace::dnoise(p * 2.0));
  check_normal_vec(tilted(nm, p, Vec3(0, 1, 0), 10), expected.x, expected.y, expected.z);
}

TEST_CASE("normal: a gradient's slope tilts the normal against the gradient, whatever the accuracy") {
  // Gradient x at x = 0.5: the four corners read 0.5 + accuracy * corner.x; the corners' x
  // components square-sum to 4/3 and their cross sums vanish, so the tilt is
  // amount * -5 * (0.02 / accuracy) * accuracy * 4/3 * x = amount * -0.1333 x: -0.1 x for 0.75.
  for (const char* accuracy : {"", " accuracy 0.01"}) {
    const ir::Normal nm = normal_of(std::string("normal { gradient x 0.75") + accuracy + " }");
    CHECK(nm.kind == ir::NormalKind::Slope);
    const Vec3 expected = glm::normalize(Vec3(-0.1, 1, 0));
    check_normal_vec(tilted(nm, Vec3(0.5, 0.2, 0.3), Vec3(0, 1, 0), 10), expected.x, expected.y, expected.z);
  }
}

TEST_CASE("normal: amount 0 leaves the normal as it is") {
  const ir::Normal nm = normal_of("normal { wrinkles 0 }");
  check_normal_vec(tilted(nm, Vec3(1.1, 2.2, 3.3), Vec3(0, 0, -1), 10), 0, 0, -1);
}
