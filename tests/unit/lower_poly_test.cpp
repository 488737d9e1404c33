// Reading poly, cubic, quartic, superellipsoid and bounded_by: their errors name what is wrong
// and where; what POV-Ray accepts is read as it reads it.
#include <string>

#include "tests/unit/lower_test_util.h"

using namespace povc;
using namespace povc::lower::test;

namespace {
bool has(const Run& r, const std::string& text) { return r.listing().find(text) != std::string::npos; }
}  // namespace

TEST_CASE("poly: the coefficient count is the order's, and the message names it") {
  auto r = run("poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0> }\n");
  CHECK(r->errors() == 1);
  CHECK(has(*r, "1:11: error: a poly of order 2 has 10 coefficients, not 9"));
  r = run("quartic { <1, 2, 3> }\n");
  CHECK(has(*r, "1:11: error: a quartic of order 4 has 35 coefficients, not 3"));
  r = run("cubic { <0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1,2> }\n");
  CHECK(has(*r, "error: a cubic of order 3 has 20 coefficients, not 21"));
  // The right count reads, with sturm after it.
  r = run("poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, -1> sturm }\n");
  CHECK(r->errors() == 0);
  REQUIRE(r->scene->objects.size() == 1);
  const auto& m = std::get<ir::ModelRef>(r->object(0).shape);
  CHECK(m->describe() == "poly order 2 <1, 0, 0, 0, 1, 0, 0, 1, 0, -1> sturm yes");
}

TEST_CASE("poly: an order outside 2 to 35 is an error at the order") {
  auto r = run("poly { 1, <1, 2, 3, 4> }\n");
  CHECK(r->errors() == 1);
  CHECK(has(*r, "1:8: error: the order of a poly must be from 2 to 35, not 1"));
  r = run("poly { 36, <1> }\n");
  CHECK(has(*r, "1:8: error: the order of a poly must be from 2 to 35, not 36"));
  // POV-Ray takes the integer part of 2.5, with a warning here.
  r = run("poly { 2.5, <1, 0, 0, 0, 1, 0, 0, 1, 0, -1> }\n");
  CHECK(r->errors() == 0);
  CHECK(has(*r, "warning: the order 2.5 of this poly is taken as 2, as POV-Ray does"));
  // No '<', or a list left open.
  r = run("poly { 2, 1 }\n");
  CHECK(r->errors() == 1);
  r = run("quartic { <1, 2 }\n");
  CHECK(r->errors() == 1);
}

TEST_CASE("superellipsoid: two exponents, a float stands for both") {
  auto r = run("superellipsoid { <0.5, 1> }\nsuperellipsoid { 0.25 }\n");
  CHECK(r->errors() == 0);
  REQUIRE(r->scene->objects.size() == 2);
  CHECK(std::get<ir::ModelRef>(r->object(0).shape)->describe() == "superellipsoid e 0.5 n 1");
  CHECK(std::get<ir::ModelRef>(r->object(1).shape)->describe() == "superellipsoid e 0.25 n 0.25");
  r = run("superellipsoid { <1, 2, 3> }\n");
  CHECK(has(*r, "1:18: error: the exponents of a superellipsoid are a vector of two, <e, n>, not of 3"));
  r = run("superellipsoid { <0, 1> }\n");
  CHECK(r->errors() == 0);
  CHECK(r->warnings() == 1);
}

TEST_CASE("bounded_by: kept on a poly and on CSG, dropped from another shape at the top") {
  auto r =
      run("poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, -1> bounded_by { sphere { 0, 2 } } }\n"
          "sphere { 0, 1 bounded_by { box { -2, 2 } } }\n"
          "union { sphere { 0, 1 } sphere { x, 1 } bounded_by { box { -3, 3 } } }\n");
  CHECK(r->errors() == 0);
  size_t with_bounds = 0, sphere_leaves = 0;
  for (const ir::Object& o : r->scene->objects) {
    if (const auto* c = std::get_if<ir::Csg>(&o.shape)) with_bounds += !c->bounds.empty();
    if (std::holds_alternative<ir::Sphere>(o.shape) && !o.part) ++sphere_leaves;
  }
  CHECK(with_bounds == 2);    // the poly's node and the union's
  CHECK(sphere_leaves == 1);  // the lone sphere, its bound dropped
  r = run("sphere { 0, 1 clipped_by { box { -0.5, 0.5 } } bounded_by { clipped_by } }\n");
  CHECK(r->errors() == 0);
  r = run("sphere { 0, 1 bounded_by { 1 } }\n");
  CHECK(r->errors() == 1);
}
