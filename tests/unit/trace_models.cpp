// Hand-computed roots, intersections, normals, inside tests and boxes for the shapes reached
// through ir::ShapeModel (trace/shape/*.cpp) and for the root solver they share.
#include <cmath>

#include "tests/unit/trace_test_util.h"
#include "trace/primitive.h"
#include "trace/shape/disc.h"
#include "trace/shape/polynomial.h"
#include "trace/shape/prism.h"
#include "trace/shape/torus.h"

using namespace povc;
using namespace povc::trace;
using namespace povc::trace::test;

TEST_CASE("real_roots: distinct, repeated and clustered roots, and the interval") {
  double r[4];
  // (x - 1)(x - 2)(x - 3)(x - 4) = x^4 - 10x^3 + 35x^2 - 50x + 24.
  const double c[5] = {1, -10, 35, -50, 24};
  REQUIRE(real_roots(c, 4, -100, 100, r) == 4);
  for (int i = 0; i < 4; ++i) CHECK(r[i] == doctest::Approx(i + 1).epsilon(1e-12));
  REQUIRE(real_roots(c, 4, 1.5, 3.5, r) == 2);  // only those inside (lo, hi)
  CHECK(r[0] == doctest::Approx(2));
  CHECK(r[1] == doctest::Approx(3));
  // (x - 1)^2 (x + 2) = x^3 - 3x + 2: the double root counts once.
  const double d[4] = {1, 0, -3, 2};
  REQUIRE(real_roots(d, 3, -10, 10, r) == 2);
  CHECK(r[0] == doctest::Approx(-2));
  CHECK(r[1] == doctest::Approx(1).epsilon(1e-6));
  // x^2 + 1 has none; a zero leading coefficient lowers the degree: 0 x^2 + 2x - 1 -> 0.5.
  const double e[3] = {1, 0, 1};
  CHECK(real_roots(e, 2, -10, 10, r) == 0);
  const double f[3] = {0, 2, -1};
  REQUIRE(real_roots(f, 2, -10, 10, r) == 1);
  CHECK(r[0] == doctest::Approx(0.5));
  // Roots 1e-3 apart are told apart: (x - 1)(x - 1.001).
  const double g[3] = {1, -2.001, 1.001};
  REQUIRE(real_roots(g, 2, 0, 2, r) == 2);
  CHECK(r[1] - r[0] == doctest::Approx(1e-3).epsilon(1e-6));
}

TEST_CASE("torus: hits through the tube and the hole, normals, inside, box") {
  // Major 2, minor 0.5 about y. Along x from -5: the tube spans x in [-2.5, -1.5] and [1.5, 2.5].
  const ir::ModelRef model = make_torus(2, 0.5, false);  // a Primitive points at its model
  const Primitive t = prim(model);
  CHECK(hit_distance(t, ray({-5, 0, 0}, {1, 0, 0})) == doctest::Approx(2.5));
  check_vec(hit_normal(t, ray({-5, 0, 0}, {1, 0, 0})), {-1, 0, 0});
  CHECK(hit_distance(t, ray({0, 0, 0}, {1, 0, 0})) == doctest::Approx(1.5));  // from the hole
  check_vec(hit_normal(t, ray({0, 0, 0}, {1, 0, 0})), {-1, 0, 0});            // the tube's inner side
  CHECK(hit_distance(t, ray({0, 5, 0}, {0, -1, 0})) == -1);                   // down the hole
  CHECK(hit_distance(t, ray({2, 5, 0}, {0, -1, 0})) == doctest::Approx(4.5));  // onto the tube's top
  check_vec(hit_normal(t, ray({2, 5, 0}, {0, -1, 0})), {0, 1, 0});
  CHECK(inside(t, {2, 0.4, 0}));
  CHECK_FALSE(inside(t, {0, 0, 0}));
  const ir::Aabb b = model->bounds();
  check_vec(b.lo, {-2.5, -0.5, -2.5});
  check_vec(b.hi, {2.5, 0.5, 2.5});
}

TEST_CASE("disc: the ring between hole and radius; inside is the side opposite the normal") {
  const ir::ModelRef model = make_disc({0, 1, 0}, {0, 1, 0}, 2, 0.5);
  const Primitive d = prim(model);
  CHECK(hit_distance(d, ray({1, 5, 0}, {0, -1, 0})) == doctest::Approx(4));
  check_vec(hit_normal(d, ray({1, 5, 0}, {0, -1, 0})), {0, 1, 0});
  CHECK(hit_distance(d, ray({0.2, 5, 0}, {0, -1, 0})) == -1);  // through the hole
  CHECK(hit_distance(d, ray({2.5, 5, 0}, {0, -1, 0})) == -1);  // beyond the rim
  CHECK(hit_distance(d, ray({-5, 1, 0}, {1, 0, 0})) == -1);    // along its plane
  CHECK(inside(d, {9, 0.5, 9}));  // below, however far out (POV-Ray's inside() agrees)
  CHECK_FALSE(inside(d, {0, 1.5, 0}));
}

TEST_CASE("prism: walls, caps, the hole of a second sub-curve, conic walls") {
  // A 2 x 2 square frame around a 1 x 1 hole, from y = 0 to 1.
  PrismForm f;
  f.points = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}, {-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5},
              {-0.5, -0.5}};
  const ir::ModelRef frame = make_prism(f);
  const Primitive p = prim(frame);
  CHECK(hit_distance(p, ray({-5, 0.5, 0.75}, {1, 0, 0})) == doctest::Approx(4));  // the outer wall
  check_vec(hit_normal(p, ray({-5, 0.5, 0.75}, {1, 0, 0})), {-1, 0, 0});
  CHECK(hit_distance(p, ray({-5, 0.5, 0}, {1, 0, 0})) == doctest::Approx(4));
  CHECK(hit_distance(p, ray({0, 0.5, 0}, {1, 0, 0})) == doctest::Approx(0.5));  // from the hole
  CHECK(hit_distance(p, ray({0.75, 5, 0}, {0, -1, 0})) == doctest::Approx(4));  // the top cap
  check_vec(hit_normal(p, ray({0.75, 5, 0}, {0, -1, 0})), {0, 1, 0});
  CHECK(hit_distance(p, ray({0, 5, 0}, {0, -1, 0})) == -1);  // down the hole
  CHECK(inside(p, {0.75, 0.5, 0}));
  CHECK_FALSE(inside(p, {0, 0.5, 0}));
  CHECK_FALSE(inside(p, {0.75, 1.5, 0}));
  // Conic: the unit square at y = 1 shrinks to the apex; at y = 0.5 its walls are at x = +-0.5.
  // The wall x = -y leans out as it rises: its outward normal is (-1, -1, 0) / sqrt 2.
  PrismForm c;
  c.sweep = SweepKind::Conic;
  c.height1 = 0.25;
  c.points = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
  const ir::ModelRef cone = make_prism(c);
  const Primitive q = prim(cone);
  CHECK(hit_distance(q, ray({-5, 0.5, 0}, {1, 0, 0})) == doctest::Approx(4.5));
  check_vec(hit_normal(q, ray({-5, 0.5, 0}, {1, 0, 0})), Vec3(-1, -1, 0) / std::sqrt(2.0));
  CHECK(inside(q, {0.4, 0.5, 0}));
  CHECK_FALSE(inside(q, {0.6, 0.5, 0}));
}
