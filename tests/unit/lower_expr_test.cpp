// lower/: expressions read by the interpreter: precedence, promotion of floats, vectors and colours, members,
// functions, and their errors. Expected values are hand computations unless a comment says POV-Ray 3.7.0.10
// printed them (its #debug output for the same expression, run as `povray +Iscene.pov -D`).
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "lower/symbols.h"
#include "lower_test_util.h"

using namespace povc;
using namespace povc::lower::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

// `sphere { EXPR, 1 }`: the centre is EXPR as a vector (a float is <f, f, f>).
std::unique_ptr<Run> at(const std::string& expr, const std::string& before = "") {
  return run(before + "sphere { " + expr + ", 1 }\n");
}
ir::Vec3 centre(const Run& r, size_t k = 0) { return std::get<ir::Sphere>(r.object(k).shape).center; }

// `sphere { 0, 1 pigment { EXPR } }`: the pigment is EXPR as a colour.
std::unique_ptr<Run> painted(const std::string& expr, const std::string& before = "") {
  return run(before + "sphere { 0, 1 pigment { " + expr + " } }\n");
}
void check_colour(const Run& r, double red, double green, double blue, double filter, double transmit) {
  REQUIRE(r.scene);
  const ir::Pigment& p = r.object(0).pigment;
  CHECK(p.color.x == doctest::Approx(red));
  CHECK(p.color.y == doctest::Approx(green));
  CHECK(p.color.z == doctest::Approx(blue));
  CHECK(p.filter == doctest::Approx(filter));
  CHECK(p.transmit == doctest::Approx(transmit));
}

}  // namespace

TEST_CASE("lower expr: float arithmetic, precedence and left associativity") {
  // POV-Ray printed 7, 9, 1.5, 3.14159265, -5, 3, 6 and 1 for these.
  const std::vector<std::pair<std::string, double>> cases = {
      {"1 + 2 * 3", 7},  {"(1 + 2) * 3", 9}, {"-(4 - 10) / 4", 1.5}, {"pi", kPi},
      {"2 - 3 - 4", -5}, {"24 / 4 / 2", 3},  {"-2 * -3", 6},         {"- -1", 1},
  };
  std::string text;
  for (const auto& [expr, value] : cases) text += "sphere { " + expr + ", 1 }\n";
  auto r = run(text);
  REQUIRE(r->scene);
  REQUIRE(r->scene->objects.size() == cases.size());
  for (size_t k = 0; k < cases.size(); ++k) {
    CAPTURE(cases[k].first);
    check_vec(centre(*r, k), cases[k].second, cases[k].second, cases[k].second);
  }
  CHECK(r->listing() == "");
}

TEST_CASE("lower expr: comparisons, logic and ?: inside parentheses give 1 or 0") {
  // POV-Ray printed 3, 6, 5 and 6.
  auto r =
      run("sphere { ((1 < 2) + (2 <= 2) + (3 > 4) + (1 = 1) + (1 != 1) + (2 >= 3)), 1 }\n"
          "sphere { ((1 & 0) + (1 | 0) * 2 + (!0) * 4), 1 }\n"
          "sphere { (1 ? 5 : 6), 1 }\n"
          "sphere { (0 ? 5 : 6), 1 }\n");
  REQUIRE(r->scene);
  CHECK(centre(*r, 0).x == 3);
  CHECK(centre(*r, 1).x == 6);
  CHECK(centre(*r, 2).x == 5);
  CHECK(centre(*r, 3).x == 6);
  CHECK(r->listing() == "");
}

TEST_CASE("lower expr: vectors promote floats and work per component") {
  const std::vector<std::pair<std::string, ir::Vec3>> cases = {
      {"2 * x", {2, 0, 0}},
      {"-y", {0, -1, 0}},
      {"<1,2,3> * 0.5", {0.5, 1, 1.5}},
      {"<1,2,3> + 1", {2, 3, 4}},
      {"<1,2,3> * <2,3,4>", {2, 6, 12}},
      {"<2,6,12> / <2,3,4>", {1, 2, 3}},
      {"3", {3, 3, 3}},                   // a float in a vector place is <f, f, f>
      {"2*x - y/2 + -z", {2, -0.5, -1}},  // POV-Ray printed 2.000,-0.500,-1.000
      {"<1,2> + <1,1,1>", {2, 3, 1}},     // the missing z is 0: POV-Ray printed 2.000,3.000,1.000
  };
  std::string text;
  for (const auto& [expr, value] : cases) text += "sphere { " + expr + ", 1 }\n";
  auto r = run(text);
  REQUIRE(r->scene);
  REQUIRE(r->scene->objects.size() == cases.size());
  for (size_t k = 0; k < cases.size(); ++k) {
    CAPTURE(cases[k].first);
    check_vec(centre(*r, k), cases[k].second.x, cases[k].second.y, cases[k].second.z);
  }
  CHECK(r->listing() == "");
}

TEST_CASE("lower expr: a 2-component vector in a 3-vector place gets z = 0 and a warning") {
  // POV-Ray takes <1,2> as <1,2,0> silently; the warning is povc's own.
  auto r = at("<1,2>");
  REQUIRE(r->scene);
  check_vec(centre(*r), 1, 2, 0);
  CHECK(r->listing() ==
        "1:10: warning: a 2-component vector where a 3-component vector is expected; its z is 0\n");
}

TEST_CASE("lower expr: wrong sizes and kinds are errors") {
  // POV-Ray rejects <1,2,3,4> as a sphere's centre too ("Vector expected but color expression found").
  auto r =
      run("sphere { <1,2,3,4>, 1 }\n"
          "sphere { 0, <1,2,3> }\n"
          "sphere { 0, 1 translate rgb 1 }\n"
          "#declare Offset = <1,2,3>;\n"
          "sphere { 0, Offset }\n");
  CHECK_FALSE(r->scene);
  CHECK(r->listing() ==
        "1:10: error: expected a 3-component vector but this one has 4 components\n"
        "2:13: error: expected the radius of the sphere (a float) but this is a vector\n"
        "3:25: error: expected a vector but this is a colour\n"
        "5:13: error: expected the radius of the sphere (a float) but this is a vector\n");
}

TEST_CASE("lower expr: colour literals fill their channels") {
  // rgbt's fourth component is transmit; a float fills r g b and t (POV-Ray printed
  // 0.5,0.5,0.5,0,0.5 for rgbt 0.5 and 1,0.5,0.25,0,0.9 for rgbt <1,0.5,0.25,0.9>).
  check_colour(*painted("rgb 1"), 1, 1, 1, 0, 0);
  check_colour(*painted("rgb <1, 0.5, 0.25>"), 1, 0.5, 0.25, 0, 0);
  check_colour(*painted("rgbf <1, 0.5, 0.25, 0.9>"), 1, 0.5, 0.25, 0.9, 0);
  check_colour(*painted("rgbt <1, 0.5, 0.25, 0.9>"), 1, 0.5, 0.25, 0, 0.9);
  check_colour(*painted("rgbt 0.5"), 0.5, 0.5, 0.5, 0, 0.5);
  check_colour(*painted("rgbft <0.1, 0.2, 0.3, 0.4, 0.5>"), 0.1, 0.2, 0.3, 0.4, 0.5);
  check_colour(*painted("rgbft 0.5"), 0.5, 0.5, 0.5, 0.5, 0.5);  // POV-Ray printed all five 0.5
  auto r = painted("color rgb <0, 1, 0>");
  check_colour(*r, 0, 1, 0, 0, 0);
  CHECK(r->listing() == "");
}

TEST_CASE("lower expr: rgbf with three components gets filter 0 and a warning") {
  auto r = painted("rgbf <1, 0.5, 0.25>");
  check_colour(*r, 1, 0.5, 0.25, 0, 0);
  CHECK(r->listing() == "1:30: warning: 'rgbf' expects 4 components but this vector has 3; filter is 0\n");
}

TEST_CASE("lower expr: rgb of a longer expression keeps every component, with a warning (as POV-Ray)") {
  // POV-Ray printed 2,3,4,1,0 for rgb <1,2,3> + <1,1,1,1>, with "Suspicious expression after rgb".
  auto r = painted("rgb <1,2,3> + <1,1,1,1>");
  check_colour(*r, 2, 3, 4, 1, 0);
  CHECK(r->errors() == 0);
  CHECK(r->warnings() == 1);
  CHECK(r->diags.all().at(0).message.starts_with("suspicious expression after 'rgb'"));
}

TEST_CASE("lower expr: colour arithmetic promotes floats to all five channels") {
  // POV-Ray printed each of these (vstr(5, C, ...)).
  const std::string names = "#declare Gray20 = rgb 0.2;\n#declare White = rgb 1;\n";
  check_colour(*painted("Gray20 + 1", names), 1.2, 1.2, 1.2, 1, 1);
  check_colour(*painted("White * 0.5", names), 0.5, 0.5, 0.5, 0, 0);
  check_colour(*painted("White - Gray20", names), 0.8, 0.8, 0.8, 0, 0);
  // A colour with a vector: the vector's missing f and t are 0.
  auto r = painted("White * <1, 0.5, 0.25>", names);
  check_colour(*r, 1, 0.5, 0.25, 0, 0);
  CHECK(r->listing() == "");
}

TEST_CASE("lower expr: a colour place takes floats, vectors and colours") {
  // POV-Ray: `color 0.5` is rgbft <.5,.5,.5,.5,.5>; `color <1,2,3,4>` has filter 4 (it printed both).
  auto grey = painted("color 0.5");
  check_colour(*grey, 0.5, 0.5, 0.5, 0.5, 0.5);
  REQUIRE(grey->warnings() == 1);
  REQUIRE(grey->diags.all().at(0).help.size() == 1);
  CHECK(grey->diags.all().at(0).help[0] == "write 'rgb 0.5' for a grey");
  check_colour(*painted("color <1, 0.5, 0.25>"), 1, 0.5, 0.25, 0, 0);
  check_colour(*painted("color <1, 2, 3, 4>"), 1, 2, 3, 4, 0);
  check_colour(*painted("color <1, 2, 3, 4, 5>"), 1, 2, 3, 4, 5);
  // ambient and reflection: a float is a grey, with no warning.
  auto f = run("sphere { 0, 1 finish { ambient 0.3 reflection 0.25 } }\n");
  REQUIRE(f->scene);
  check_vec(material_of(*f->scene, 0).ambient, 0.3, 0.3, 0.3);
  check_vec(material_of(*f->scene, 0).reflection, 0.25, 0.25, 0.25);
  CHECK(f->listing() == "");
}

TEST_CASE("lower expr: colour channels start from black or from the base colour") {
  // POV-Ray printed 0.5,0,0,0,0.25 and 1,0,0.75,0.5,0.
  check_colour(*painted("color red 0.5 transmit 0.25"), 0.5, 0, 0, 0, 0.25);
  auto r = painted("color Red filter 0.5 blue 0.75", "#declare Red = rgb <1, 0, 0>;\n");
  check_colour(*r, 1, 0, 0.75, 0.5, 0);
  CHECK(r->listing() == "");
}

TEST_CASE("lower expr: members") {
  // POV-Ray: .t is the fourth component, .transmit the fifth; it printed 4, 4, 5, 1, 1, 2, 0.3, 0.4.
  auto r =
      run("#declare V5 = <1,2,3,4,5>;\n"
          "#declare C = rgbft <0.1,0.2,0.3,0.4,0.5>;\n"
          "sphere { <<1,2,3>.x, <1,2,3>.y, <1,2,3>.z>, 1 }\n"
          "sphere { <V5.t, V5.filter, V5.transmit>, 1 }\n"
          "sphere { <(x+y).red, <1,2,3>.u, <1,2,3>.v>, 1 }\n"
          "sphere { <C.blue, C.t, C.green>, 1 }\n");
  REQUIRE(r->scene);
  check_vec(centre(*r, 0), 1, 2, 3);
  check_vec(centre(*r, 1), 4, 4, 5);
  check_vec(centre(*r, 2), 1, 1, 2);
  check_vec(centre(*r, 3), 0.3, 0.4, 0.2);
  CHECK(r->listing() == "");
}

TEST_CASE("lower expr: members out of range, of a float, or unknown") {
  // POV-Ray rejects <1,2>.z and (2).y too ("Bad operands for period operator"), and .q.
  auto r =
      run("sphere { <1,2>.z, 1 }\n"
          "sphere { (2).y, 1 }\n"
          "sphere { <1,2,3>.q, 1 }\n");
  CHECK_FALSE(r->scene);
  CHECK(r->listing() ==
        "1:10: error: '.z' is out of range: this vector has 2 components\n"
        "2:10: error: '.y' needs a vector or a colour but this is a float\n"
        "3:10: error: unknown component '.q'\n");
}

TEST_CASE("lower expr: functions") {
  // Hand computations, except: POV-Ray's log is base 10 and mod is C's fmod (POV-Ray printed 2
  // and -1), and atan2(1, 0) is pi/2 (it printed 1.570796).
  const std::vector<std::pair<std::string, double>> cases = {
      {"abs(-3)", 3},
      {"sqrt(16)", 4},
      {"pow(2, 10)", 1024},
      {"sin(pi / 2)", 1},
      {"cos(pi)", -1},
      {"tan(pi / 4)", 1},
      {"asin(1)", kPi / 2},
      {"acos(-1)", kPi},
      {"atan2(1, 1)", kPi / 4},
      {"atan2(1, 0)", kPi / 2},
      {"min(3, 1, 2)", 1},
      {"max(1, 5, 3)", 5},
      {"min(3)", 3},
      {"radians(180)", kPi},
      {"degrees(pi)", 180},
      {"floor(-1.5)", -2},
      {"ceil(1.2)", 2},
      {"mod(7, 3)", 1},
      {"mod(-7, 3)", -1},
      {"exp(0)", 1},
      {"exp(1)", 2.718281828459045},
      {"log(100)", 2},
      {"ln(" + std::to_string(std::exp(2.0)) + ")", 2},
      {"pow(-2, 3)", -8},
  };
  std::string text;
  for (const auto& [expr, value] : cases) text += "sphere { " + expr + ", 1 }\n";
  auto r = run(text);
  REQUIRE(r->scene);
  REQUIRE(r->scene->objects.size() == cases.size());
  for (size_t k = 0; k < cases.size(); ++k) {
    CAPTURE(cases[k].first);
    CHECK(centre(*r, k).x == doctest::Approx(cases[k].second));
  }
  CHECK(r->listing() == "");
}

TEST_CASE("lower expr: domain errors point at the call; asin and acos clamp with a warning") {
  // POV-Ray stops at sqrt(-1), log(0), ln(0), atan2(0, 0) and pow(0, 0) with an error, and
  // warns "Domain error in asin" and gives 1.571 for asin(2).
  auto r =
      run("sphere { sqrt(-1), 1 }\n"
          "sphere { log(0), 1 }\n"
          "sphere { ln(0), 1 }\n"
          "sphere { atan2(0, 0), 1 }\n"
          "sphere { pow(0, 0), 1 }\n"
          "sphere { asin(2), 1 }\n");
  CHECK_FALSE(r->scene);
  CHECK(r->listing() ==
        "1:10: error: sqrt(-1) is undefined: the argument is negative\n"
        "2:10: error: log(0) is undefined: the argument must be positive\n"
        "3:10: error: ln(0) is undefined: the argument must be positive\n"
        "4:10: error: atan2(0, 0) is undefined: both arguments are 0 (within 1e-10)\n"
        "5:10: error: pow(0, 0) is undefined\n"
        "6:10: warning: asin(2) is outside [-1, 1]: clamped to it\n");
  const Diagnostic* d = r->find("sqrt(-1) is undefined: the argument is negative");
  REQUIRE(d);
  CHECK(d->range.end - d->range.begin == 8);  // the whole call, sqrt(-1)
  auto a = at("asin(2)");
  REQUIRE(a->scene);
  CHECK(centre(*a).x == doctest::Approx(kPi / 2));
}

TEST_CASE("lower expr: results that are not finite are an error where a finite number is needed") {
  // POV-Ray gives inf for exp(1000) and 1e300 * 1e300 and -nan for mod(1, 0) without a word;
  // a sphere's centre must be finite in povc.
  auto r =
      run("sphere { exp(1000), 1 }\n"
          "sphere { 1e300 * 1e300, 1 }\n"
          "sphere { mod(1, 0), 1 }\n"
          "sphere { 0, 1 translate <pow(-8, 1/3), 0, 0> }\n");
  CHECK_FALSE(r->scene);
  REQUIRE(r->errors() == 4);
  const auto& all = r->diags.all();
  for (unsigned k = 0; k < 3; ++k) {
    CHECK(all[k].message == "the center of the sphere (a vector such as <0, 1, 0>) is not finite");
    CHECK(r->line_of(all[k].range) == k + 1);
  }
  CHECK(all[3].message == "this translation is not finite");
  CHECK(r->line_of(all[3].range) == 4);
}

TEST_CASE("lower expr: a number too large for a double is an error") {
  auto r = at("1e400");
  CHECK_FALSE(r->scene);
  CHECK(r->listing() == "1:10: error: number '1e400' does not fit in a double\n");
}

TEST_CASE("lower expr: arity, unknown functions and vector arguments") {
  auto r =
      run("sphere { pow(2), 1 }\n"
          "sphere { sqrt(1, 2), 1 }\n"
          "sphere { max(), 1 }\n"
          "sphere { sqrtt(4), 1 }\n"
          "sphere { abs(x), 1 }\n");
  CHECK_FALSE(r->scene);
  CHECK(r->listing() ==
        "1:10: error: 'pow' takes 2 arguments but 1 was given\n"
        "2:10: error: 'sqrt' takes 1 argument but 2 were given\n"
        "3:10: error: 'max' takes at least 1 argument but 0 were given\n"
        "4:10: error: unknown function 'sqrtt'\n"
        "5:14: error: argument 1 of 'abs' must be a float, not a vector\n");
  const Diagnostic* d = r->find("unknown function 'sqrtt'");
  REQUIRE(d);
  CHECK(d->range.end - d->range.begin == 5);  // the function's name
  REQUIRE(d->help.size() == 1);
  CHECK(d->help[0] == "did you mean 'sqrt'?");
}

TEST_CASE("lower expr: division by zero is infinite with a warning at the division, as in POV-Ray") {
  // POV-Ray printed inf for 1/0 and 1.000,inf,3.000 for <1,2,3>/<1,0,1>, each with the warning
  // "Divide by zero".
  auto r = run("#declare A = 1/0;\n#declare B = <1,2,3> / <1,0,1>;\n#debug str(A, 0, 3)\n");
  REQUIRE(r->scene);
  CHECK(r->debug == "inf");
  CHECK(r->listing() ==
        "1:14: warning: division by zero: the result is infinite, as in POV-Ray\n"
        "2:14: warning: division by zero: the result is infinite, as in POV-Ray\n");
  const Diagnostic& d = r->diags.all().at(0);
  CHECK(d.range.end - d.range.begin == 3);  // 1/0
  // Per component: the inf in y makes the sphere's centre unusable.
  auto s = at("<1,2,3> / <1,0,1>");
  CHECK_FALSE(s->scene);
  CHECK(s->warnings() == 1);
  CHECK(s->errors() == 1);
}

TEST_CASE("lower expr: declared names, undeclared names and names of the wrong kind") {
  const std::string names =
      "#declare Size = 2;\n"
      "#declare Offset = <1,2,3>;\n"
      "#declare F1 = finish { phong 1 }\n";
  auto r = run(names +
               "sphere { Size * 3, 1 }\n"
               "sphere { Offset + Size, 1 }\n");
  REQUIRE(r->scene);
  check_vec(centre(*r, 0), 6, 6, 6);
  check_vec(centre(*r, 1), 3, 4, 5);

  auto e = run(names +
               "sphere { Sise, 1 }\n"
               "sphere { Completely_Different, 1 }\n"
               "sphere { 0, 1 pigment { color F1 } }\n");
  CHECK_FALSE(e->scene);
  CHECK(e->listing() ==
        "4:10: error: undeclared identifier 'Sise'\n"
        "5:10: error: undeclared identifier 'Completely_Different'\n"
        "6:31: error: expected a colour but 'F1' is a finish\n");
  const auto& all = e->diags.all();
  REQUIRE(all[0].help.size() == 1);
  CHECK(all[0].help[0] == "did you mean 'Size'?");
  CHECK(all[1].help.empty());
  REQUIRE(all[2].notes.size() == 1);
  CHECK(all[2].notes[0].message == "'F1' is declared here");
  CHECK(e->line_of(all[2].notes[0].range) == 3);
}

TEST_CASE("lower expr: an expression stops at its first error; the next statement is still read") {
  // The old evaluator reported all three problems of this expression; the interpreter reads
  // tokens as POV-Ray does and leaves the statement at the first (the 1/0 is never reached).
  auto r =
      run("sphere { 0, sqrt(-1) + Nope * (1/0) }\n"
          "sphere { 0, Nope2 }\n");
  CHECK_FALSE(r->scene);
  CHECK(r->listing() ==
        "1:13: error: sqrt(-1) is undefined: the argument is negative\n"
        "2:13: error: undeclared identifier 'Nope2'\n");
}

TEST_CASE("lower expr: matrix needs 12 numbers") {
  auto r = run("sphere { 0, 1 matrix <1,0,0, 0,1,0, 0,0,1, 4,5,6> }\nsphere { 0, 1 matrix <1,2,3> }\n");
  REQUIRE(r->errors() == 1);
  CHECK(r->diags.all()[0].message == "a matrix needs 12 numbers but this one has 3");
  CHECK(r->line_of(r->diags.all()[0].range) == 2);
  auto ok = run("sphere { 0, 1 matrix <1,0,0, 0,1,0, 0,0,1, 4,5,6> }\n");
  REQUIRE(ok->scene);
  check_vec(to_world(ok->object(0), {0, 0, 0}), 4, 5, 6);
}

TEST_CASE("lower expr: nearest-name suggestions") {
  CHECK(lower::name_distance("kitten", "sitting") == 3);
  CHECK(lower::name_distance("Red", "red") == 0);
  CHECK(lower::nearest_name("Red_Pig", {"Blue_Pig", "Red_Pigment", "red_pig"}) == "red_pig");
  CHECK(lower::nearest_name("Glass", {"Glas", "Brass"}) == "Glas");
  CHECK(lower::nearest_name("ab", {"xyz"}).empty());
}

TEST_CASE("lower expr: a very long left-deep chain is read without running out of stack") {
  // 1 + 1 + ... + 1 (200,000 terms), and <1,2,3>.x.x... where the second .x is on a float.
  constexpr int kTerms = 200000;
  std::string sum = "1";
  sum.reserve(kTerms * 2);
  for (int i = 1; i < kTerms; ++i) sum += "+1";
  auto r = at(sum);
  REQUIRE(r->scene);
  CHECK(centre(*r).x == kTerms);
  std::string chain = "<1,2,3>";
  for (int i = 0; i < kTerms; ++i) chain += ".x";
  auto c = at(chain);
  CHECK_FALSE(c->scene);
  CHECK(c->errors() == 1);
  CHECK(c->diags.all()[0].message == "'.x' needs a vector or a colour but this is a float");
}
