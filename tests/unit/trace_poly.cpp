// The polynomial shapes and the superellipsoid: POV-Ray's root finder on polynomials with known
// roots, and hits, normals and inside tests worked out by hand.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "tests/unit/trace_test_util.h"
#include "trace/shape/poly.h"
#include "trace/shape/pov_solver.h"
#include "trace/shape/superellipsoid.h"

using namespace povc;
using namespace povc::trace;
using namespace povc::trace::test;

namespace {

std::vector<double> solve(std::vector<double> c, bool sturm, double epsilon = 0) {
  double r[kMaxPovSolverOrder];
  const int n = pov_solve_polynomial(static_cast<int>(c.size()) - 1, c.data(), r, sturm, epsilon);
  std::vector<double> out(r, r + n);
  std::sort(out.begin(), out.end());
  return out;
}

void check_roots(const std::vector<double>& got, const std::vector<double>& want) {
  REQUIRE(got.size() == want.size());
  for (size_t i = 0; i < got.size(); ++i) CHECK(got[i] == doctest::Approx(want[i]).epsilon(1e-9));
}

// The coefficient list of a poly of `order` with the terms given as {c, i, j, k} (c x^i y^j z^k),
// placed by POV-Ray's term order, counted out here independently of trace/shape/poly.cpp.
std::vector<double> coefficients(int order, std::initializer_list<std::array<double, 4>> terms) {
  std::vector<double> c(poly_term_count(order), 0.0);
  for (const auto& t : terms) {
    size_t n = 0;
    for (int i = order; i >= 0; --i)
      for (int j = order - i; j >= 0; --j)
        for (int k = order - i - j; k >= 0; --k, ++n)
          if (i == t[1] && j == t[2] && k == t[3]) c[n] = t[0];
  }
  return c;
}

// A primitive holds its model by a plain pointer (the scene keeps the model): kept here.
Primitive model(ir::ModelRef m) {
  static std::vector<ir::ModelRef> kept;
  kept.push_back(m);
  return prim(ir::Shape(std::move(m)));
}

}  // namespace

TEST_CASE("POV-Ray's solver: the closed forms and the Sturm solver find known roots") {
  // (x - 1)(x - 2)(x - 3)(x - 4) = x^4 - 10 x^3 + 35 x^2 - 50 x + 24.
  check_roots(solve({1, -10, 35, -50, 24}, false), {1, 2, 3, 4});
  check_roots(solve({1, -10, 35, -50, 24}, true), {1, 2, 3, 4});
  // (x - 1)(x - 2)(x - 3) = x^3 - 6 x^2 + 11 x - 6; (x + 2)(x^2 + 1) = x^3 + 2 x^2 + x + 2.
  check_roots(solve({1, -6, 11, -6}, false), {1, 2, 3});
  check_roots(solve({1, -6, 11, -6}, true), {1, 2, 3});
  check_roots(solve({1, 2, 1, 2}, false), {-2});
  // Sturm looks only in [0, 1e7]: the root at -2 is not found.
  check_roots(solve({1, 2, 1, 2}, true), {});
  // x^2 - 1, and x^2 + 1 (no real root); a discriminant below 1e-10 is one double root.
  check_roots(solve({1, 0, -1}, false), {-1, 1});
  check_roots(solve({1, 0, 1}, false), {});
  check_roots(solve({1, -2, 1}, false), {1});
  // Degree 5, always Sturm: (x - 1)(x - 2)(x - 3)(x - 4)(x - 5).
  check_roots(solve({1, -15, 85, -225, 274, -120}, false), {1, 2, 3, 4, 5});
  // x (x - 2)(x - 3) = x^3 - 5 x^2 + 6 x: with epsilon the root at 0 is dropped.
  check_roots(solve({1, -5, 6, 0}, false, 1e-4), {2, 3});
  check_roots(solve({1, -5, 6, 0}, false), {0, 2, 3});
  // Leading coefficients below 1e-10 lower the degree.
  check_roots(solve({1e-12, 1, 0, -4}, false), {-2, 2});
}

TEST_CASE("poly: a sphere of order 2 hits, and is inside, where the sphere is") {
  // x^2 + y^2 + z^2 - 1: the sphere of radius 1.
  const Primitive s = model(make_poly(
      "poly", 2, coefficients(2, {{1, 2, 0, 0}, {1, 0, 2, 0}, {1, 0, 0, 2}, {-1, 0, 0, 0}}), false));
  CHECK(hit_distance(s, ray({0, 0, -5}, {0, 0, 1})) == doctest::Approx(4));
  check_vec(hit_normal(s, ray({0, 0, -5}, {0, 0, 1})), {0, 0, -1});
  CHECK(hit_distance(s, ray({0, 0, 0}, {1, 0, 0})) == doctest::Approx(1));  // from inside: the exit
  CHECK(hit_distance(s, ray({0.6, 0, -5}, {0, 0, 1})) == doctest::Approx(4.2));
  CHECK(hit_distance(s, ray({2, 0, -5}, {0, 0, 1})) == -1);
  CHECK(inside(s, {0, 0, 0}));
  CHECK(inside(s, {0.99, 0, 0}));
  CHECK_FALSE(inside(s, {1.01, 0, 0}));
  // The same sphere written as a cubic (its cubic terms 0) gives the same hits.
  const Primitive c = model(make_poly(
      "cubic", 3, coefficients(3, {{1, 2, 0, 0}, {1, 0, 2, 0}, {1, 0, 0, 2}, {-1, 0, 0, 0}}), false));
  CHECK(hit_distance(c, ray({0, 0, -5}, {0, 0, 1})) == doctest::Approx(4));
  CHECK(hit_distance(c, ray({0.6, 0, -5}, {0, 0, 1})) == doctest::Approx(4.2));
}

TEST_CASE("quartic: a torus written out, with and without sturm") {
  // (x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2), R = 1, r = 0.25, K = R^2 - r^2 = 0.9375:
  // x^4 + y^4 + z^4 + 2x^2y^2 + 2x^2z^2 + 2y^2z^2 + (2K - 4)(x^2 + z^2) + 2K y^2 + K^2.
  const double k = 0.9375;
  const auto c = coefficients(4, {{1, 4, 0, 0},
                                  {1, 0, 4, 0},
                                  {1, 0, 0, 4},
                                  {2, 2, 2, 0},
                                  {2, 2, 0, 2},
                                  {2, 0, 2, 2},
                                  {2 * k - 4, 2, 0, 0},
                                  {2 * k, 0, 2, 0},
                                  {2 * k - 4, 0, 0, 2},
                                  {k * k, 0, 0, 0}});
  for (bool sturm : {false, true}) {
    CAPTURE(sturm);
    const Primitive t = model(make_poly("quartic", 4, c, sturm));
    // Along the x axis from x = -5: the outer edge at x = -1.25.
    CHECK(hit_distance(t, ray({-5, 0, 0}, {1, 0, 0})) == doctest::Approx(3.75));
    check_vec(hit_normal(t, ray({-5, 0, 0}, {1, 0, 0})), {-1, 0, 0}, 1e-6);
    // Down onto the tube's top at (1, 0.25, 0); through the hole, nothing.
    CHECK(hit_distance(t, ray({1, 5, 0}, {0, -1, 0})) == doctest::Approx(4.75));
    check_vec(hit_normal(t, ray({1, 5, 0}, {0, -1, 0})), {0, 1, 0}, 1e-6);
    CHECK(hit_distance(t, ray({0, 5, 0}, {0, -1, 0})) == -1);
    CHECK(inside(t, {1, 0, 0}));
    CHECK_FALSE(inside(t, {0, 0, 0}));
  }
}

TEST_CASE("superellipsoid: <1, 1> is the unit sphere, <2, 2> the octahedron |x| + |y| + |z| = 1") {
  const Primitive s = model(make_superellipsoid(1, 1));
  CHECK(hit_distance(s, ray({0, 0, -5}, {0, 0, 1})) == doctest::Approx(4).epsilon(1e-6));
  CHECK(hit_distance(s, ray({0.6, 0, -5}, {0, 0, 1})) == doctest::Approx(4.2).epsilon(1e-6));
  check_vec(hit_normal(s, ray({0, 0, -5}, {0, 0, 1})), {0, 0, -1}, 1e-6);
  CHECK(hit_distance(s, ray({1.5, 0, -5}, {0, 0, 1})) == -1);
  CHECK(inside(s, {0.5, 0.5, 0.5}));
  CHECK_FALSE(inside(s, {0.6, 0.6, 0.6}));
  const Primitive o = model(make_superellipsoid(2, 2));
  // At x = y = 0.25 the face is at z = -0.5; its normal is (1, 1, -1) / sqrt 3.
  CHECK(hit_distance(o, ray({0.25, 0.25, -5}, {0, 0, 1})) == doctest::Approx(4.5).epsilon(1e-6));
  check_vec(hit_normal(o, ray({0.25, 0.25, -5}, {0, 0, 1})), Vec3(1, 1, -1) / std::sqrt(3.0), 1e-6);
  CHECK(hit_distance(o, ray({0.6, 0.6, -5}, {0, 0, 1})) == -1);
  CHECK(inside(o, {0.3, 0.3, 0.3}));
  CHECK_FALSE(inside(o, {0.4, 0.4, 0.4}));
}
