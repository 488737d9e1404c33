// lower/function.cpp and trace/function.cpp: user-defined functions compiled and run while the
// scene is read. Expected values are hand computations unless a comment says POV-Ray 3.7.0.10
// printed them (its #debug output for the same scene, `povray +Iscene.pov -D`).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "lower_test_util.h"

using namespace povc;
using namespace povc::lower::test;

namespace {

// `sphere { <EXPR, 0, 0>, 1 }` after `before`: the centre's x is EXPR.
double value(const std::string& expr, const std::string& before) {
  const auto r = run(before + "\nsphere { <" + expr + ", 0, 0>, 1 }\n");
  REQUIRE_MESSAGE(r->scene, r->listing());
  REQUIRE_MESSAGE(r->errors() == 0, r->listing());
  return std::get<ir::Sphere>(r->object(0).shape).center.x;
}

}  // namespace

TEST_CASE("functions: precedence, parameters, calls and the float functions") {
  const std::string f = "#declare F = function { x * x + y * 2 - z };";
  CHECK(value("F(1, 2, 3)", f) == 2.0);           // 1 + 4 - 3; POV-Ray printed 2.000000
  CHECK(value("F(-2, 0.5, 0)", f) == 5.0);        // 4 + 1
  const std::string g = f + "#declare G = function(a, b) { F(a, b, 1) * 2 + select(a, 1, 2) };";
  CHECK(value("G(-1, 3)", g) == 13.0);            // (1 + 6 - 1) * 2 + 1; POV-Ray printed 13.000000
  CHECK(value("G(2, 0)", g) == 8.0);              // (4 - 1) * 2 + 2
  // One comparison binds looser than a sum; & looser than it, | loosest.
  CHECK(value("H(1, 2)", "#declare H = function(a, b) { a + 1 = b | a > b & b > 0 };") == 1.0);
  CHECK(value("H(1, 3)", "#declare H = function(a, b) { a + 1 = b | a > b & b > 0 };") == 0.0);
  CHECK(value("H(4, 3)", "#declare H = function(a, b) { a + 1 = b | a > b & b > 0 };") == 1.0);
  // u and v are x and y.
  CHECK(value("U(3, 4)", "#declare U = function(u, v) { sqrt(x * x + v * v) };") == 5.0);
  CHECK(value("M(3, 1, 2)", "#declare M = function { min(x, y, z) + max(x, y) * 10 + mod(7, 4) };") == 34.0);
  CHECK(value("S(0)", "#declare S = function(a) { select(a, 1, 2, 3) };") == 2.0);
  CHECK(value("S(5)", "#declare S = function(a) { select(a, 1, 2, 3) };") == 3.0);
  CHECK(value("T(-2.5)", "#declare T = function(a) { int(a) * 10 + floor(a) };") == -23.0);
  CHECK(value("L(100)", "#declare L = function(a) { log(a) + ln(exp(2)) + degrees(pi) / 180 };") ==
        doctest::Approx(5.0));
}

TEST_CASE("functions: a declared float is its value when the function is made") {
  CHECK(value("F(1)", "#declare K = 3; #declare F = function(a) { a * K }; #declare K = 10;") == 3.0);
  CHECK(value("F(2)", "#declare V = <1, 2, 3>; #declare F = function(a) { a * V.z };") == 6.0);
}

TEST_CASE("functions: pattern and pigment functions") {
  // gradient x at 0.5 between rgb 0 and <1, 0.5, 0.25>: green 0.25; POV-Ray printed 0.250000.
  CHECK(value("P(0.5, 0, 0).green",
              "#declare P = function { pigment { gradient x color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.25>] } } };") ==
        doctest::Approx(0.25));
  // checker: 1 in the cell (0, 0, 1) by floor sum parity; POV-Ray printed 1.000000.
  CHECK(value("Q(0.5, 0.5, 1.5)", "#declare Q = function { pattern { checker } };") == 1.0);
  CHECK(value("R(0.25, 0, 0)", "#declare P = function { pigment { gradient x } }; "
                               "#declare R = function { P(x, y, z).gray * 4 };") == doctest::Approx(1.0));
}

TEST_CASE("functions: errors") {
  auto r = run("#declare F = function(a, b) { a + b };\nsphere { <F(1), 0, 0>, 1 }\n");
  CHECK(r->listing().find("'F' takes 2 arguments, not 1") != std::string::npos);
  r = run("#declare F = function(a) { a + x };\n");
  CHECK(r->listing().find("'x' is not a parameter of this function") != std::string::npos);
  r = run("#declare F = function(a, a) { a };\n");
  CHECK(r->listing().find("the parameter 'a' is named twice") != std::string::npos);
  r = run("#declare P = function { pigment { rgb 1 } };\n#declare F = function { P(x, y, z) };\n");
  CHECK(r->listing().find("'P' is a pigment function") != std::string::npos);
  r = run("#declare S = \"s\";\n#declare F = function { S };\n");
  CHECK(r->listing().find("'S' is a string") != std::string::npos);
  r = run("#declare F = function { strlen(\"a\") };\n");
  CHECK(r->listing().find("'strlen' cannot be used in a function") != std::string::npos);
}

TEST_CASE("functions: what povc does not compute yet is named where it is used") {
  auto r = run("#declare F = function { internal(64) };\nsphere { <F(1, 2, 3), 0, 0>, 1 }\n");
  CHECK(r->listing().find("functions.inc's internal function 64") != std::string::npos);
  r = run("#declare F = function { spline { linear_spline 0, <0,0,0> 1, <1,1,1> } };\n"
          "sphere { <F(0.5).x, 0, 0>, 1 }\n");
  CHECK(r->listing().find("a 'spline' function") != std::string::npos);
}

TEST_CASE("functions: functions.inc's internal functions, by hand from their definitions") {
  const std::string inc =
      "#declare f_sphere = function { internal(61) }; #declare f_torus = function { internal(70) };"
      "#declare f_rounded_box = function { internal(60) }; #declare f_r = function { internal(57) };"
      "#declare f_th = function { internal(69) }; #declare f_ellipsoid = function { internal(17) };";
  CHECK(value("f_sphere(3, 4, 0, 2)", inc) == 3.0);           // 5 - 2
  CHECK(value("f_torus(3, 0.5, 0, 2, 0.25)", inc) == doctest::Approx(std::sqrt(1.25) - 0.25));
  CHECK(value("f_r(2, 3, 6)", inc) == 7.0);
  CHECK(value("f_th(1, 2, 1)", inc) == doctest::Approx(std::atan2(1.0, 1.0)));
  CHECK(value("f_ellipsoid(1, 1, 1, 2, 1, 2)", inc) == 3.0);  // sqrt(4 + 1 + 4)
  // A rounded box of half size 1 and radius 0.25: a point 0.5 beyond a face is 0.5 off, less 1e-6.
  CHECK(value("f_rounded_box(1.5, 0, 0, 0.25, 1, 1, 1)", inc) == doctest::Approx(0.5 - 1e-6));
  // Inside, the distance to the inner box less the radius: -0.25 less 1e-6.
  CHECK(value("f_rounded_box(0, 0, 0, 0.25, 1, 1, 1)", inc) == doctest::Approx(-0.25 - 1e-6));
  auto r = run(inc + "\nsphere { <f_sphere(1, 2, 3), 0, 0>, 1 }\n");
  CHECK(r->listing().find("'f_sphere' takes 4 arguments, not 3") != std::string::npos);
}
