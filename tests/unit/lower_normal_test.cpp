// lower/normal.cpp: how normal { ... } is read into the IR, declared and reused, and the errors of
// a wrong one (each with its position, never a crash).
#include <doctest/doctest.h>

#include <string>

#include "lower_test_util.h"

using namespace povc;
using namespace povc::lower::test;

namespace {

const ir::Normal& only_normal(const Run& r, size_t object = 0) {
  REQUIRE(r.scene);
  REQUIRE(r.errors() == 0);
  const uint32_t k = r.object(object).normal;
  REQUIRE(k < r.scene->normals.size());
  return r.scene->normals[k];
}

bool listing_has(const Run& r, const std::string& text) {
  return r.listing().find(text) != std::string::npos;
}

}  // namespace

TEST_CASE("lower normal: no normal, no normal pattern on the object") {
  auto r = run("sphere { 0, 1 pigment { rgb 1 } }");
  REQUIRE(r->scene);
  CHECK(r->object(0).normal == ir::kNoNormal);
  CHECK(r->scene->normals.empty());
}

TEST_CASE("lower normal: POV-Ray's defaults: amount 0.5, accuracy 0.02; the amount after the pattern") {
  auto r =
      run("sphere { 0, 1 normal { bumps } }\nsphere { 0, 1 normal { dents, 0.7 } }\n"
          "sphere { 0, 1 normal { ripples -0.25 frequency 3 phase 0.5 } }");
  const ir::Normal& a = only_normal(*r, 0);
  CHECK(a.kind == ir::NormalKind::Bumps);
  CHECK(a.amount == doctest::Approx(0.5));
  CHECK(a.accuracy == doctest::Approx(0.02));
  const ir::Normal& b = only_normal(*r, 1);
  CHECK(b.kind == ir::NormalKind::Dents);
  CHECK(b.amount == doctest::Approx(0.7));
  const ir::Normal& c = only_normal(*r, 2);
  CHECK(c.kind == ir::NormalKind::Ripples);
  CHECK(c.amount == doctest::Approx(-0.25));
  CHECK(c.pattern.frequency == doctest::Approx(3));
  CHECK(c.pattern.phase == doctest::Approx(0.5));
}

TEST_CASE("lower normal: a declared normal, reused and modified; in a texture and in a declared texture") {
  auto r =
      run("#declare N = normal { wrinkles 0.2 scale 2 }\n"
          "#declare T = texture { pigment { rgb 1 } normal { N bump_size 0.4 } }\n"
          "sphere { 0, 1 normal { N } }\n"
          "sphere { 0, 1 texture { T } }\n"
          "sphere { 0, 1 texture { normal { quilted 0.3 control0 0.2 control1 0.9 } } }");
  const ir::Normal& a = only_normal(*r, 0);
  CHECK(a.kind == ir::NormalKind::Wrinkles);
  CHECK(a.amount == doctest::Approx(0.2));
  // scale 2: points into pattern space are halved.
  CHECK(a.pattern.to_pattern[0][0] == doctest::Approx(0.5));
  const ir::Normal& b = only_normal(*r, 1);
  CHECK(b.kind == ir::NormalKind::Wrinkles);
  CHECK(b.amount == doctest::Approx(0.4));
  const ir::Normal& c = only_normal(*r, 2);
  CHECK(c.kind == ir::NormalKind::Quilted);
  CHECK(c.control0 == doctest::Approx(0.2));
  CHECK(c.control1 == doctest::Approx(0.9));
}

TEST_CASE("lower normal: the object's transform moves its normal; a shared normal is one IR entry") {
  auto r =
      run("#declare N = normal { bumps }\n"
          "sphere { 0, 1 normal { N } }\nsphere { 0, 1 normal { N } }\n"
          "sphere { 0, 1 normal { N } translate <4, 0, 0> }");
  REQUIRE(r->scene);
  CHECK(r->object(0).normal == r->object(1).normal);
  const ir::Normal& moved = only_normal(*r, 2);
  CHECK(moved.pattern.to_pattern[3][0] == doctest::Approx(-4));  // world x 4 is pattern x 0
  CHECK(r->scene->normals.size() == 2);
}

TEST_CASE("lower normal: pigment patterns as slope patterns, with slope_map, accuracy and waves") {
  auto r =
      run("sphere { 0, 1 normal { marble 0.8 turbulence 0.5 accuracy 0.05 "
          "slope_map { [0 <0, 1>] [1, <1, 0>] } } }\n"
          "sphere { 0, 1 normal { gradient <0, 2, 0> sine_wave } }");
  const ir::Normal& a = only_normal(*r, 0);
  CHECK(a.kind == ir::NormalKind::Slope);
  CHECK(a.pattern.kind == ir::PatternKind::Marble);
  CHECK(a.pattern.wave == ir::Wave::Triangle);  // marble's own wave
  CHECK(a.accuracy == doctest::Approx(0.05));
  REQUIRE(a.slope_map.size() == 2);
  CHECK(a.slope_map[1].value == doctest::Approx(1));
  CHECK(a.slope_map[1].height == doctest::Approx(1));
  CHECK(a.slope_map[1].slope == doctest::Approx(0));
  const ir::Normal& b = only_normal(*r, 1);
  CHECK(b.pattern.gradient.y == doctest::Approx(1));  // normalised
  CHECK(b.pattern.wave == ir::Wave::Sine);
}

TEST_CASE("lower normal: #default's normal gives its amount to later normals") {
  auto r =
      run("#default { normal { bump_size 0.9 } }\nsphere { 0, 1 normal { dents } }\n"
          "sphere { 0, 1 pigment { rgb 1 } }");
  CHECK(only_normal(*r, 0).amount == doctest::Approx(0.9));
  CHECK(r->object(1).normal == ir::kNoNormal);  // no pattern: the surface's own normal
}

TEST_CASE("lower normal: the scene's noise_generator reaches a normal that names none") {
  auto r =
      run("global_settings { noise_generator 1 }\nsphere { 0, 1 normal { dents } }\n"
          "sphere { 0, 1 normal { dents noise_generator 3 } }");
  CHECK(only_normal(*r, 0).pattern.noise_generator == 1);
  CHECK(only_normal(*r, 1).pattern.noise_generator == 3);
}

TEST_CASE("lower normal: a misspelt pattern is an error naming it, with the nearest word") {
  auto r = run("sphere { 0, 1 normal { bumpz 0.5 } }");
  CHECK(r->errors() >= 1);
  CHECK(listing_has(*r, "1:24: error:"));
  CHECK(listing_has(*r, "bumpz"));
}

TEST_CASE("lower normal: a pattern povc lacks is named as not supported yet") {
  auto r = run("sphere { 0, 1 normal { pavement 0.5 } }");
  CHECK(listing_has(*r, "pattern 'pavement' is not supported by povc yet"));
  auto b = run("sphere { 0, 1 normal { bump_map { iff \"x.iff\" } } }");
  CHECK(listing_has(*b, "a 'iff' image in bump_map is not supported by povc yet"));
}

TEST_CASE("lower normal: normal_map entries and a list pattern's normals are normals of their own") {
  auto r =
      run("sphere { 0, 1 normal { gradient x normal_map { [0.3 bumps 0.2] [0.7, dents] } } }\n"
          "sphere { 0, 1 normal { hexagon normal { bumps } normal { dents }, normal { ripples } } }");
  const ir::Normal& m = only_normal(*r, 0);
  REQUIRE(m.normal_map.size() == 2);
  CHECK(m.normal_map[0].value == doctest::Approx(0.3));
  CHECK(r->scene->normals.at(m.normal_map[0].normal).kind == ir::NormalKind::Bumps);
  CHECK(r->scene->normals.at(m.normal_map[0].normal).amount == doctest::Approx(0.2));
  CHECK(r->scene->normals.at(m.normal_map[1].normal).kind == ir::NormalKind::Dents);
  const ir::Normal& h = only_normal(*r, 1);
  CHECK(h.pattern.kind == ir::PatternKind::Hexagon);
  REQUIRE(h.normal_map.size() == 3);
  CHECK(h.normal_map[2].value == doctest::Approx(2));
  CHECK(r->scene->normals.at(h.normal_map[2].normal).kind == ir::NormalKind::Ripples);
}

TEST_CASE("lower normal: a list pattern without its normals, a normal_map after a normal-only pattern") {
  auto a = run("sphere { 0, 1 normal { checker 0.5 } }");
  CHECK(listing_has(*a, "1:24: error: 'checker' in a normal without its 2 normals is not supported by povc yet"));
  auto b = run("sphere { 0, 1 normal { bumps normal_map { [0 bumps] [1 dents] } } }");
  CHECK(listing_has(*b, "error: a normal_map follows a pigment pattern"));
  auto c = run("sphere { 0, 1 normal { bozo normal_map { } } }");
  CHECK(listing_has(*c, "error: a normal_map needs at least one entry"));
  auto d = run("sphere { 0, 1 normal { bozo normal_map { [0 pavement] } } }");
  CHECK(listing_has(*d, "pattern 'pavement' is not supported by povc yet"));
}

TEST_CASE("lower normal: wrong values are errors at their place") {
  auto a = run("sphere { 0, 1 normal { bumps <1, 2, 3> } }");
  CHECK(listing_has(*a, "1:30: error: expected the normal's amount (a float) but this is a vector"));
  auto b = run("sphere { 0, 1 normal { bump_size 0.5 } }");
  CHECK(listing_has(*b, "error: this normal has no pattern"));
  auto c = run("sphere { 0, 1 normal { gradient x accuracy 0 } }");
  CHECK(listing_has(*c, "error: the accuracy must be positive, not 0"));
  auto d = run("sphere { 0, 1 normal { bumps control0 1 } }");
  CHECK(listing_has(*d, "error: 'control0' belongs to the quilted pattern only"));
  auto e = run("sphere { 0, 1 normal { bumps slope_map { } } }");
  CHECK(listing_has(*e, "error: a slope_map needs at least one entry"));
  auto f = run("#declare P = pigment { rgb 1 }\nsphere { 0, 1 normal { P } }");
  CHECK(listing_has(*f, "error: expected a normal but 'P' is a pigment"));
  auto g = run("sphere { 0, 1 normal { bumps 0.5 ");
  CHECK(g->errors() >= 1);
}
