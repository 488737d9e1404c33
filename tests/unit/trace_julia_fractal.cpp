// Hand-computed hits, normals, inside tests and boxes of julia_fractal. With c = 0 the maps are
// powers: the quaternion z^2 and z^3 sets are the unit ball (the slice w = d cuts it to the ball
// of radius sqrt(1 - d^2), within 1e-8 for the exit radius 1 + 1e-7), and the hypercomplex z^2
// set is where the duplex parts a = (x - w) + i (y + z) and b = (x + w) + i (y - z), each squared
// at every step, stay within the exit radius 4. The bisection ends within 1e-7 of the surface.
#include <cmath>

#include "tests/unit/trace_test_util.h"
#include "trace/primitive.h"
#include "trace/shape/julia_fractal.h"

using namespace povc;
using namespace povc::trace;
using namespace povc::trace::test;

namespace {

ir::ModelRef fractal(JuliaAlgebra algebra, JuliaFunction function, double slice_distance = 0) {
  JuliaFractalParams p;
  p.c = {0, 0, 0, 0};
  p.algebra = algebra;
  p.function = function;
  p.slice_distance = slice_distance;
  p.max_iteration = 8;  // z^3's derivative over 20 steps (3^20) overflows at the surface
  return make_julia_fractal(p);
}

}  // namespace

TEST_CASE("julia_fractal: quaternion z^2 and z^3 with c = 0 are the unit ball") {
  for (JuliaFunction f : {JuliaFunction::Sqr, JuliaFunction::Cube}) {
    const ir::ModelRef m = fractal(JuliaAlgebra::Quaternion, f);
    const Primitive j = keep_model(m);
    CHECK(hit_distance(j, ray({0, 0, -5}, {0, 0, 1})) == doctest::Approx(4).epsilon(1e-6));
    check_vec(hit_normal(j, ray({0, 0, -5}, {0, 0, 1})), {0, 0, -1}, 1e-6);
    // x = 0.6: the ball begins at z = -0.8.
    CHECK(hit_distance(j, ray({0.6, 0, -5}, {0, 0, 1})) == doctest::Approx(4.2).epsilon(1e-6));
    check_vec(hit_normal(j, ray({0.6, 0, -5}, {0, 0, 1})), {0.6, 0, -0.8}, 1e-5);
    CHECK(hit_distance(j, ray({0, 1.5, -5}, {0, 0, 1})) == -1);  // passes above it
    CHECK(hit_distance(j, ray({0, 0, -5}, {0, 0, -1})) == -1);   // points away
    CHECK(inside(j, {0, 0, 0}));
    CHECK(inside(j, {0.5, -0.5, 0.5}));
    CHECK_FALSE(inside(j, {0, 0, 1.1}));
    // POV-Ray's bounding radius min(2, 1 + |c|) (and 1e-7 more).
    CHECK(m->bounds().hi.x == doctest::Approx(1 + 1e-7).epsilon(1e-12));
  }
}

TEST_CASE("julia_fractal: a slice w = 0.5 cuts the ball to radius sqrt(0.75)") {
  const ir::ModelRef m = fractal(JuliaAlgebra::Quaternion, JuliaFunction::Sqr, 0.5);
  const Primitive j = keep_model(m);
  CHECK(hit_distance(j, ray({0, -5, 0}, {0, 1, 0})) == doctest::Approx(5 - std::sqrt(0.75)).epsilon(1e-6));
  CHECK(inside(j, {0, 0.85, 0}));
  CHECK_FALSE(inside(j, {0, 0.88, 0}));
}

TEST_CASE("julia_fractal: hypercomplex z^2 with c = 0 and its bounding radius 4") {
  const ir::ModelRef m = fractal(JuliaAlgebra::Hypercomplex, JuliaFunction::Sqr);
  const Primitive j = keep_model(m);
  // a and b are squared at each step and the exit test is (|a|^2 + |b|^2) / 2 > 16 on the 8th
  // value, z_7 (a^128, b^128). On the axes |a| = |b| = r: the set ends at r^256 = 16, r = 2^(1/64).
  const double axis = std::pow(2.0, 1.0 / 64);
  CHECK(hit_distance(j, ray({0, 0, -5}, {0, 0, 1})) == doctest::Approx(5 - axis).epsilon(1e-6));
  CHECK(hit_distance(j, ray({-5, 0, 0}, {1, 0, 0})) == doctest::Approx(5 - axis).epsilon(1e-6));
  check_vec(hit_normal(j, ray({-5, 0, 0}, {1, 0, 0})), {-1, 0, 0}, 1e-6);
  // Along y at z = 0.3 (x = 0): |a| = |y + 0.3| stays near 0.4 while |b| = 0.3 - y reaches
  // 32^(1/256) (|a|^256 is negligible): y = 0.3 - 2^(5/256).
  const double y = 0.3 - std::pow(2.0, 5.0 / 256);
  CHECK(hit_distance(j, ray({0, -5, 0.3}, {0, 1, 0})) == doctest::Approx(5 + y).epsilon(1e-6));
  CHECK(inside(j, {0.5, 0.3, 0.3}));      // |a|^2 = 0.61, |b|^2 = 0.25
  CHECK_FALSE(inside(j, {0, 0.6, 0.6}));  // |a| = 1.2
  CHECK(m->bounds().hi.x == doctest::Approx(4));
}
