// trace/pattern: pattern values and patterned pigments at chosen points, the scene read by
// lower/ from its text. Every expected value is a hand computation from POV-Ray 3.7's definition
// of the pattern (its manual and pattern.cpp), written next to the check.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "lower_test_util.h"
#include "trace/pattern.h"

using namespace povc;
using namespace povc::lower::test;

namespace {

// The colour the first object's pigment gives `p`, from `sphere { 0, 1 SURFACE }`.
ir::Pigment at(const std::string& surface, const ir::Vec3& p, const std::string& before = "") {
  auto r = run(before + "sphere { 0, 1 " + surface + " }\n");
  REQUIRE(r->scene);
  REQUIRE(r->errors() == 0);
  const ir::Scene& s = *r->scene;
  REQUIRE(!s.objects.empty());
  return trace::evaluate_pigment(s, s.objects[0].pigment, p);
}

void check_colour(const ir::Pigment& c, double red, double green, double blue) {
  CHECK(c.color.x == doctest::Approx(red));
  CHECK(c.color.y == doctest::Approx(green));
  CHECK(c.color.z == doctest::Approx(blue));
}

const std::string kRedBlue = "color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] }";

}  // namespace

TEST_CASE("pattern: checker picks its first colour where floor(x)+floor(y)+floor(z) is even") {
  const std::string p = "pigment { checker rgb <1, 0, 0>, rgb <0, 1, 0> }";
  check_colour(at(p, {0.5, 0.5, 0.5}), 1, 0, 0);   // 0 + 0 + 0: even
  check_colour(at(p, {1.5, 0.5, 0.5}), 0, 1, 0);   // 1 + 0 + 0: odd
  check_colour(at(p, {-0.5, 0.5, 0.5}), 0, 1, 0);  // -1: odd
  check_colour(at(p, {1.5, 1.5, 0.5}), 1, 0, 0);   // 2: even
  // No colours: POV-Ray's default blue and green.
  check_colour(at("pigment { checker }", {0.5, 0.5, 0.5}), 0, 0, 1);
  check_colour(at("pigment { checker }", {1.5, 0.5, 0.5}), 0, 1, 0);
  // A list item may be a whole pigment: a checker of a quarter the size inside.
  const std::string nested =
      "pigment { checker pigment { rgb 1 } pigment { checker rgb <1, 1, 0> rgb <0, 0, 1> scale 0.25 } }";
  check_colour(at(nested, {1.1, 0.1, 0.1}), 1, 1, 0);  // inner: floor(4.4) = 4, even
  check_colour(at(nested, {1.3, 0.1, 0.1}), 0, 0, 1);  // inner: floor(5.2) = 5, odd
}

TEST_CASE("pattern: gradient x with a two-entry colour_map blends linearly") {
  // value 0.25: 0.75 of the first entry and 0.25 of the second.
  check_colour(at("pigment { gradient x " + kRedBlue + " }", {0.25, 0, 0}), 0.75, 0, 0.25);
  // The fractional part repeats: x = 2.25 is 0.25 again; x = -0.25 is 0.75.
  check_colour(at("pigment { gradient x " + kRedBlue + " }", {2.25, 0, 0}), 0.75, 0, 0.25);
  check_colour(at("pigment { gradient x " + kRedBlue + " }", {-0.25, 0, 0}), 0.25, 0, 0.75);
  // The direction is normalised: gradient 2*x is gradient x.
  check_colour(at("pigment { gradient 2*x " + kRedBlue + " }", {0.25, 0, 0}), 0.75, 0, 0.25);
  // No map: black to white.
  check_colour(at("pigment { gradient y }", {0, 0.4, 0}), 0.4, 0.4, 0.4);
}

TEST_CASE("pattern: colour_map entries: below the first, between, on and past the last") {
  const std::string map =
      "pigment { gradient x color_map { [0.2 rgb <1, 0, 0>] [0.6 rgb <0, 1, 0>] [0.6 rgb <0, 0, 1>] [0.8 rgb "
      "1] } }";
  check_colour(at(map, {0.1, 0, 0}), 1, 0, 0);        // below 0.2: the first
  check_colour(at(map, {0.3, 0, 0}), 0.75, 0.25, 0);  // (0.6 - 0.3) / 0.4 of the first
  check_colour(at(map, {0.6, 0, 0}), 0, 1, 0);        // on a value: the first entry with it
  check_colour(at(map, {0.7, 0, 0}), 0.5, 0.5, 1);    // half blue, half white
  check_colour(at(map, {0.9, 0, 0}), 1, 1, 1);        // past the last: the last
  // The [v1 v2 C1 C2] form is two entries.
  check_colour(at("pigment { gradient x color_map { [0 1 rgb <1, 0, 0> rgb <0, 0, 1>] } }", {0.25, 0, 0}),
               0.75, 0, 0.25);
}

TEST_CASE("pattern: frequency, phase and the wave types") {
  // fmod(0.3 * 2 + 0.1, 1.00001) = 0.7.
  check_colour(at("pigment { gradient x frequency 2 phase 0.1 }", {0.3, 0, 0}), 0.7, 0.7, 0.7);
  // triangle: 2 (1 - 0.75) = 0.5.
  check_colour(at("pigment { gradient x triangle_wave }", {0.75, 0, 0}), 0.5, 0.5, 0.5);
  // sine: (1 + sin(2 pi 0.25)) / 2 = 1; at 0.75: 0.
  check_colour(at("pigment { gradient x sine_wave }", {0.25, 0, 0}), 1, 1, 1);
  check_colour(at("pigment { gradient x sine_wave }", {0.75, 0, 0}), 0, 0, 0);
  // scallop: |sin(2 pi 0.5 / 2)| = 1 at 0.5; |sin(pi / 6)| = 0.5 at 1/6.
  check_colour(at("pigment { gradient x scallop_wave }", {0.5, 0, 0}), 1, 1, 1);
  check_colour(at("pigment { gradient x scallop_wave }", {1.0 / 6, 0, 0}), 0.5, 0.5, 0.5);
  // cubic: v^2 (3 - 2 v) = 0.104 at 0.2.
  check_colour(at("pigment { gradient x cubic_wave }", {0.2, 0, 0}), 0.104, 0.104, 0.104);
  // poly 2: 0.5^2 = 0.25; poly without an exponent is 1.
  check_colour(at("pigment { gradient x poly_wave 2 }", {0.5, 0, 0}), 0.25, 0.25, 0.25);
  check_colour(at("pigment { gradient x poly_wave }", {0.5, 0, 0}), 0.5, 0.5, 0.5);
}

TEST_CASE("pattern: transforms in the pigment and the object's transform move the pattern") {
  // scale 2: x = 0.5 is pattern x 0.25.
  check_colour(at("pigment { gradient x " + kRedBlue + " scale 2 }", {0.5, 0, 0}), 0.75, 0, 0.25);
  // translate then scale: pattern x = 1.5 / 2 - 0.5 = 0.25.
  check_colour(at("pigment { gradient x " + kRedBlue + " translate 0.5*x scale 2 }", {1.5, 0, 0}), 0.75, 0,
               0.25);
  // The object's translate after its pigment moves it: (1.5, 0.5, 0.5) is pattern (0.5, 0.5, 0.5).
  check_colour(at("pigment { checker rgb <1, 0, 0>, rgb <0, 1, 0> } translate x", {1.5, 0.5, 0.5}), 1, 0, 0);
  // One written before the pigment does not.
  check_colour(at("translate x pigment { checker rgb <1, 0, 0>, rgb <0, 1, 0> }", {1.5, 0.5, 0.5}), 0, 1, 0);
  // A texture's own transform.
  check_colour(at("texture { pigment { gradient x " + kRedBlue + " } scale 2 }", {0.5, 0, 0}), 0.75, 0, 0.25);
}

TEST_CASE("pattern: brick, hexagon and the distance patterns at chosen points") {
  // Default brick_size <8, 3, 4.5>, mortar 0.5 (each coordinate moved by the mortar first):
  // (4, 1.5, 2) -> z 2.5: 2.5 / 4.5 + 0.5 has fraction 0.056 <= 0.5 / 4.5 in an even course: mortar.
  const std::string brick = "pigment { brick rgb <1, 1, 1>, rgb <1, 0, 0> }";
  check_colour(at(brick, {4, 1.5, 2}), 1, 1, 1);
  check_colour(at(brick, {4, 1.5, 1}), 1, 0, 0);   // 1.5 / 4.5 + 0.5 = 0.83: brick
  check_colour(at(brick, {4, -0.4, 1}), 1, 1, 1);  // y 0.1: 0.1 / 3 <= 0.5 / 3, a horizontal joint
  // Hexagon: grid blocks 0.5 wide and sqrt(3)/2 high; column 0, rows 0, 1 and 3.
  const std::string hex = "pigment { hexagon rgb <1, 0, 0>, rgb <0, 1, 0>, rgb <0, 0, 1> }";
  check_colour(at(hex, {0.1, 0, 0.1}), 1, 0, 0);
  check_colour(at(hex, {0.1, 0, 0.866025404 * 1.5}), 0, 1, 0);
  check_colour(at(hex, {0.1, 0, 0.866025404 * 3.5}), 0, 0, 1);
  // radial: 0.25 + (atan2(x, z) + pi) / (2 pi): 0.75 along +z, 0.5 along -x.
  // Default map [0.666 magenta] [1 cyan]: (1 - 0.75) / (1 - 0.666) of magenta.
  const double w = 0.25 / 0.334;
  check_colour(at("pigment { radial }", {0, 0, 1}), w, 1 - w, 1);
}

TEST_CASE("pattern: the raw values of the geometric patterns") {
  ir::Pattern p;
  using K = ir::PatternKind;
  auto raw = [&](K k, ir::Vec3 q) {
    p.kind = k;
    return trace::pattern_raw(p, q);
  };
  CHECK(raw(K::Spherical, {0, 0.25, 0}) == doctest::Approx(0.75));    // 1 - r
  CHECK(raw(K::Spherical, {0, 2, 0}) == doctest::Approx(0));          // beyond 1
  CHECK(raw(K::Onion, {0, 1.25, 0}) == doctest::Approx(0.25));        // fmod(r, 1)
  CHECK(raw(K::Planar, {3, -0.4, 7}) == doctest::Approx(0.6));        // 1 - |y|
  CHECK(raw(K::Cylindrical, {0.3, 5, 0.4}) == doctest::Approx(0.5));  // 1 - sqrt(x^2 + z^2)
  CHECK(raw(K::Boxed, {0.2, -0.7, 0.1}) == doctest::Approx(0.3));     // 1 - max |c|
  CHECK(raw(K::Radial, {1, 0, 0}) == doctest::Approx(1.0));           // 0.25 + 1.5 pi / 2 pi
  CHECK(raw(K::Radial, {0, 5, 0}) == doctest::Approx(0.25));          // on the axis
  const double h = std::numbers::pi / 2;
  CHECK(raw(K::Leopard, {h, h, h}) == doctest::Approx(1.0));  // ((1 + 1 + 1) / 3)^2
  CHECK(raw(K::Leopard, {h, -h, 0}) == doctest::Approx(0.0));
  CHECK(raw(K::Marble, {0.3, 9, 9}) == doctest::Approx(0.3));  // x, no turbulence
  CHECK(raw(K::Wood, {0.3, 0.4, 9}) == doctest::Approx(0.5));  // sqrt(x^2 + y^2)
  p.gradient = {0, 0, 1};
  CHECK(raw(K::Gradient, {5, 5, 2.5}) == doctest::Approx(0.5));  // fmod(z, 1) above 1
  CHECK(trace::triangle_wave(-0.25) == doctest::Approx(0.5));
  CHECK(trace::cycloidal(1.25) == doctest::Approx(1.0));
}

TEST_CASE("pattern: pigment_map blends whole pigments, declared ones too") {
  const std::string before = "#declare A = pigment { checker rgb 1, rgb 0 };\n";
  const std::string p = "pigment { gradient x pigment_map { [0 A] [1 rgb <0, 0, 1>] } }";
  // x 0.25 (checker cell 0: white): 0.75 white + 0.25 blue.
  check_colour(at(p, {0.25, 0.5, 0.5}, before), 0.75, 0.75, 1);
  // x 0.25 with y 1.5 (checker cell 1: black): 0.25 blue.
  check_colour(at(p, {0.25, 1.5, 0.5}, before), 0, 0, 0.25);
}

TEST_CASE("pattern: a declared texture keeps its pattern; object { NAME pigment { } } replaces it") {
  const std::string before =
      "#declare T = texture { pigment { checker rgb <1, 0, 0>, rgb <0, 1, 0> } };\n"
      "#declare B = sphere { 0, 1 texture { T } };\n";
  auto r = run(before + "object { B translate x }\nobject { B pigment { rgb <0, 0, 1> } }\n");
  REQUIRE(r->scene);
  const ir::Scene& s = *r->scene;
  REQUIRE(s.objects.size() == 2);
  check_colour(trace::evaluate_pigment(s, s.objects[0].pigment, {1.5, 0.5, 0.5}), 1, 0, 0);  // moved with it
  CHECK(s.objects[1].pigment.pattern == ir::kNoPattern);
  check_colour(trace::evaluate_pigment(s, s.objects[1].pigment, {1.5, 0.5, 0.5}), 0, 0, 1);
}

TEST_CASE("pattern: may_transmit looks at every colour of the pattern") {
  auto r =
      run("sphere { 0, 1 pigment { checker rgb 1, rgbt <1, 1, 1, 0.5> } }\n"
          "sphere { 0, 1 pigment { checker rgb 1, rgb 0 } }\n");
  REQUIRE(r->scene);
  CHECK(trace::may_transmit(*r->scene, r->scene->objects[0].pigment));
  CHECK(!trace::may_transmit(*r->scene, r->scene->objects[1].pigment));
}

TEST_CASE("pattern: sky_sphere colours a ray by its direction") {
  auto r = run("sky_sphere { pigment { gradient y color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } }\n");
  REQUIRE(r->scene);
  REQUIRE(r->scene->sky.pigments.size() == 1);
  const ir::Vec3 up = trace::sky_colour(*r->scene, {0, 1, 0});
  CHECK(up.z == doctest::Approx(1.0));
  const ir::Vec3 side = trace::sky_colour(*r->scene, {1, 0, 0});  // y 0: the first entry
  CHECK(side.x == doctest::Approx(1.0));
  const ir::Vec3 mid = trace::sky_colour(*r->scene, {0, std::sqrt(0.5), std::sqrt(0.5)});  // y = 0.707
  CHECK(mid.x == doctest::Approx(1 - std::sqrt(0.5)));
}

TEST_CASE("pattern: bad pattern input is an error, an unsupported pattern says so") {
  auto r = run("sphere { 0, 1 pigment { gradient <0, 0, 0> } }\n");
  CHECK(r->errors() == 1);
  r = run("sphere { 0, 1 pigment { brick brick_size <1, 0, 1> } }\n");
  CHECK(r->errors() == 1);
  r = run("sphere { 0, 1 pigment { bozo color_map { [0 rgb 1] } noise_generator 7 } }\n");
  CHECK(r->errors() == 1);
  r = run("sphere { 0, 1 pigment { gradient x color_map { } } }\n");
  CHECK(r->errors() == 1);
  r = run("sphere { 0, 1 pigment { pavement } }\n");
  CHECK(r->listing().find("pavement") != std::string::npos);
  CHECK(r->listing().find("pattern 'pavement' is not supported by povc yet") != std::string::npos);
}

TEST_CASE("fog: constant and ground fog attenuate as POV-Ray's do_fog") {
  ir::Fog f;
  f.distance = 2;
  f.color = {0.5, 0.6, 0.7};
  // At depth 2: att = e^-1; colour = (1 - att) fog + att colour.
  const double a = std::exp(-1.0);
  ir::Vec3 c = trace::apply_fogs({f}, {0, 0, 0}, {0, 0, 1}, 2, {1, 0, 0});
  CHECK(c.x == doctest::Approx((1 - a) * 0.5 + a));
  CHECK(c.y == doctest::Approx((1 - a) * 0.6));
  // Transmit is the least let through: e^-5 is raised to 0.4.
  f.transmit = 0.4;
  c = trace::apply_fogs({f}, {0, 0, 0}, {0, 0, 1}, 10, {1, 0, 0});
  CHECK(c.x == doctest::Approx(0.6 * 0.5 + 0.4));
  // Filter tints what comes through: att ((1 - f) + f C).
  f.transmit = 0;
  f.filter = 1;
  c = trace::apply_fogs({f}, {0, 0, 0}, {0, 0, 1}, 2, {1, 1, 1});
  CHECK(c.z == doctest::Approx((1 - a) * 0.7 + a * 0.7));
  // Ground fog along a level ray below the offset: density 1, as constant fog.
  ir::Fog g;
  g.type = 2;
  g.distance = 2;
  g.alt = 1;
  g.offset = 5;
  c = trace::apply_fogs({g}, {0, 0, 0}, {1, 0, 0}, 2, {1, 1, 1});
  CHECK(c.x == doctest::Approx(a));
  // A level ray at height 1 above the offset: density 1 / (1 + 1) (the limit of the integral).
  g.offset = 0;
  c = trace::apply_fogs({g}, {0, 1, 0}, {1, 0, 0}, 2, {1, 1, 1});
  CHECK(c.x == doctest::Approx(std::exp(-0.5)));
}

TEST_CASE("pattern: a patterned transparent texture over another makes two layers; an opaque one hides it") {
  auto r = run(
      "sphere { 0, 1 texture { pigment { rgb 1 } } texture { pigment { gradient x color_map { [0 rgb 1] [1 "
      "rgbt <1, 1, 1, 1>] } } } }\n");
  CHECK(r->errors() == 0);
  REQUIRE(r->scene);
  REQUIRE(r->scene->objects[0].texture < r->scene->textures.size());
  CHECK(r->scene->textures[r->scene->objects[0].texture].layers.size() == 2);
  r = run("sphere { 0, 1 texture { pigment { rgb 1 } } texture { pigment { checker rgb 1, rgb 0 } } }\n");
  CHECK(r->errors() == 0);
  REQUIRE(r->scene);
  CHECK(r->scene->objects[0].texture == ir::kNoTexture);
}
