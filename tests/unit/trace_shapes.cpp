// Hand-computed intersections, normals and inside tests for every IR shape.
#include <cmath>

#include "tests/unit/trace_test_util.h"
#include "trace/ir.h"
#include "trace/primitive.h"

using namespace povc;
using namespace povc::trace;
using namespace povc::trace::test;

const double kSqrt2 = std::sqrt(2.0);

TEST_CASE("sphere: from outside, from inside, misses and grazing rays") {
  const Primitive s = prim(ir::Sphere{{0, 0, 5}, 1});
  CHECK(hit_distance(s, ray({0, 0, 0}, {0, 0, 1})) == doctest::Approx(4));
  check_vec(hit_normal(s, ray({0, 0, 0}, {0, 0, 1})), {0, 0, -1});
  CHECK(hit_distance(s, ray({0, 0, 5}, {0, 0, 1})) == doctest::Approx(1));  // inside: the exit
  check_vec(hit_normal(s, ray({0, 0, 5}, {0, 0, 1})), {0, 0, 1});
  CHECK(hit_distance(s, ray({0, 0, 0}, {1, 0, 0})) == -1);   // passes beside it
  CHECK(hit_distance(s, ray({0, 0, 0}, {0, 0, -1})) == -1);  // behind the ray
  CHECK(hit_distance(s, ray({0, 0, 10}, {0, 0, 1})) == -1);  // already past it
  // x = 0.6: the chord starts at z = 5 - sqrt(1 - 0.36) = 4.2.
  CHECK(hit_distance(s, ray({0.6, 0, 0}, {0, 0, 1})) == doctest::Approx(4.2));
  CHECK(hit_distance(s, ray({1, 0, 0}, {0, 0, 1})) == -1);  // tangent: POV-Ray counts no hit
  // Starting on the surface, the crossing at t = 0 is below 1e-4: the far side counts.
  CHECK(hit_distance(s, ray({0, 0, 4}, {0, 0, 1})) == doctest::Approx(2));
}

TEST_CASE("sphere: a scaled sphere keeps world distances") {
  // Radius 1 scaled by 2 is radius 2; from z = -10 the surface is 8 away.
  const Primitive s = prim(ir::Sphere{{0, 0, 0}, 1}, transform(glm::scale(ir::Mat4(1.0), ir::Vec3(2))));
  CHECK(hit_distance(s, ray({0, 0, -10}, {0, 0, 1})) == doctest::Approx(8));
  CHECK(inside(s, {0, 0, 1.9}));
  CHECK_FALSE(inside(s, {0, 0, 2.1}));
}

TEST_CASE("normals under a non-uniform scale and a rotation use the inverse transpose") {
  // Unit sphere scaled by <2, 1, 1>: the ellipsoid x^2/4 + y^2 + z^2 = 1. At P = (sqrt2, sqrt2/2, 0)
  // the gradient is (x/2, 2y, 0) = (sqrt2/2, sqrt2, 0), i.e. (1, 2, 0)/sqrt5 (P itself would be
  // (2, 1, 0)/sqrt5).
  const ir::Mat4 scale = glm::scale(ir::Mat4(1.0), ir::Vec3(2, 1, 1));
  const Vec3 p(kSqrt2, kSqrt2 / 2, 0);
  const Primitive e = prim(ir::Sphere{{0, 0, 0}, 1}, transform(scale));
  const Ray r = ray(2.0 * p, -p);
  CHECK(hit_distance(e, r) == doctest::Approx(glm::length(p)));
  check_vec(hit_normal(e, r), Vec3(1, 2, 0) / std::sqrt(5.0));
  // Then rotate z*90 (+x to +y): the point becomes (-sqrt2/2, sqrt2, 0), the normal (-2, 1, 0)/sqrt5.
  const Primitive er = prim(ir::Sphere{{0, 0, 0}, 1}, transform(rotation(2, 90) * scale));
  const Vec3 q(-kSqrt2 / 2, kSqrt2, 0);
  const Ray rr = ray(2.0 * q, -q);
  CHECK(hit_distance(er, rr) == doctest::Approx(glm::length(q)));
  check_vec(hit_normal(er, rr), Vec3(-2, 1, 0) / std::sqrt(5.0));
}

TEST_CASE("box: faces, from inside, misses and an edge-on ray") {
  const Primitive b = prim(ir::Box{{-1, -1, -1}, {1, 1, 1}});
  CHECK(hit_distance(b, ray({0, 0, -5}, {0, 0, 1})) == doctest::Approx(4));
  check_vec(hit_normal(b, ray({0, 0, -5}, {0, 0, 1})), {0, 0, -1});
  CHECK(hit_distance(b, ray({0, 0, 0}, {0, 0, 1})) == doctest::Approx(1));  // inside: the exit
  check_vec(hit_normal(b, ray({0, 0, 0}, {0, 0, 1})), {0, 0, 1});
  check_vec(hit_normal(b, ray({5, 0.5, 0.5}, {-1, 0, 0})), {1, 0, 0});
  CHECK(hit_distance(b, ray({2, 0, -5}, {0, 0, 1})) == -1);  // parallel to x, outside the x slab
  CHECK(hit_distance(b, ray({0, 0, 5}, {0, 0, 1})) == -1);   // behind
  // In the plane x = 1 of a face: POV-Ray's slab test counts the face's edge as inside.
  CHECK(hit_distance(b, ray({1, 0, -5}, {0, 0, 1})) == doctest::Approx(4));
  // Diagonally through the edge x = z = -1.
  CHECK(hit_distance(b, ray({-3, 0, -3}, {1, 0, 1})) == doctest::Approx(2 * kSqrt2));
  CHECK(inside(b, {0.5, 0.5, 0.5}));
  CHECK_FALSE(inside(b, {1.5, 0, 0}));
}

TEST_CASE("crossings: spheres and boxes list both, nearest first, other shapes do not list") {
  ShapeHit c[kMaxListedCrossings];
  // Unit sphere at z = 5: in at 4, out at 6; scaled by 2 (world distances): in at 3, out at 7.
  REQUIRE(crossings(prim(ir::Sphere{{0, 0, 5}, 1}), ray({0, 0, 0}, {0, 0, 1}), c) == 2);
  CHECK(c[0].t == doctest::Approx(4));
  CHECK(c[1].t == doctest::Approx(6));
  const Primitive big = prim(ir::Sphere{{0, 0, 2.5}, 1}, transform(glm::scale(ir::Mat4(1.0), ir::Vec3(2))));
  REQUIRE(crossings(big, ray({0, 0, 0}, {0, 0, 1}), c) == 2);
  CHECK(c[0].t == doctest::Approx(3));
  CHECK(c[1].t == doctest::Approx(7));
  CHECK(crossings(prim(ir::Sphere{{0, 0, 5}, 1}), ray({0, 0, 0}, {1, 0, 0}), c) == 0);
  // A box from outside (in through -z, out through +z), and from inside (the entry is t = 0).
  const Primitive b = prim(ir::Box{{-1, -1, -1}, {1, 1, 1}});
  REQUIRE(crossings(b, ray({0, 0, -5}, {0, 0, 1}), c) == 2);
  CHECK(c[0].t == doctest::Approx(4));
  CHECK(c[0].part == 4);
  CHECK(c[1].t == doctest::Approx(6));
  CHECK(c[1].part == 5);
  REQUIRE(crossings(b, ray({0, 0, 0}, {0, 0, 1}), c) == 2);
  CHECK(c[0].t == 0);
  CHECK(c[1].t == doctest::Approx(1));
  CHECK(crossings(b, ray({2, 0, -5}, {0, 0, 1}), c) == 0);
  CHECK(crossings(prim(ir::Cylinder{{0, 0, 0}, {0, 1, 0}, 1, false}), ray({0, 0.5, -5}, {0, 0, 1}), c) == -1);
}

TEST_CASE("box: corners given in any order are sorted") {
  const Primitive b = prim(ir::Box{{1, 1, 1}, {-1, -1, -1}});
  CHECK(hit_distance(b, ray({0, 0, -5}, {0, 0, 1})) == doctest::Approx(4));
}

TEST_CASE("cylinder: side, caps, open versus closed") {
  // Along y from 0 to 2, radius 1.
  const ir::Cylinder closed{{0, 0, 0}, {0, 2, 0}, 1, false};
  ir::Cylinder open = closed;
  open.open = true;
  const Primitive c = prim(closed), o = prim(open);
  CHECK(hit_distance(c, ray({0, 1, -5}, {0, 0, 1})) == doctest::Approx(4));
  check_vec(hit_normal(c, ray({0, 1, -5}, {0, 0, 1})), {0, 0, -1});
  CHECK(hit_distance(c, ray({0, 1, 0}, {0, 0, 1})) == doctest::Approx(1));  // from inside
  // Down the axis: the cap at y = 2 when closed; nothing at all when open.
  CHECK(hit_distance(c, ray({0.5, 5, 0}, {0, -1, 0})) == doctest::Approx(3));
  check_vec(hit_normal(c, ray({0.5, 5, 0}, {0, -1, 0})), {0, 1, 0});
  CHECK(hit_distance(o, ray({0.5, 5, 0}, {0, -1, 0})) == -1);
  // From (0, 4, -2) at 45 degrees down: the closed one is hit on its cap at (0, 2, 0), the open one
  // only on the inside of its wall at (0, 1, 1).
  CHECK(hit_distance(c, ray({0, 4, -2}, {0, -1, 1})) == doctest::Approx(2 * kSqrt2));
  CHECK(hit_distance(o, ray({0, 4, -2}, {0, -1, 1})) == doctest::Approx(3 * kSqrt2));
  check_vec(hit_normal(o, ray({0, 4, -2}, {0, -1, 1})), {0, 0, 1});
  CHECK(hit_distance(c, ray({1.5, 1, -5}, {0, 0, 1})) == -1);  // beside it
  CHECK(hit_distance(c, ray({0, 3, -5}, {0, 0, 1})) == -1);    // above it
  CHECK(inside(c, {0, 1, 0}));
  CHECK_FALSE(inside(c, {0, 2.5, 0}));
  CHECK_FALSE(inside(c, {1.1, 1, 0}));
}

TEST_CASE("cylinder: a tilted one transformed, normal from the axis") {
  // Along x from -1 to 1, radius 0.5, then translated by <0, 0, 3>.
  const Primitive c = prim(ir::Cylinder{{-1, 0, 0}, {1, 0, 0}, 0.5, false},
                           transform(glm::translate(ir::Mat4(1.0), ir::Vec3(0, 0, 3))));
  CHECK(hit_distance(c, ray({0.3, 0, 0}, {0, 0, 1})) == doctest::Approx(2.5));
  check_vec(hit_normal(c, ray({0.3, 0, 0}, {0, 0, 1})), {0, 0, -1});
  CHECK(hit_distance(c, ray({5, 0, 3}, {-1, 0, 0})) == doctest::Approx(4));  // the cap at x = 1
  check_vec(hit_normal(c, ray({5, 0, 3}, {-1, 0, 0})), {1, 0, 0});
}

TEST_CASE("cone: side, base, open versus closed, truncated") {
  // Base radius 1 at y = 0, apex (radius 0) at y = 1: the surface x^2 + z^2 = (1 - y)^2.
  const ir::Cone pointed{{0, 0, 0}, 1, {0, 1, 0}, 0, false};
  ir::Cone open = pointed;
  open.open = true;
  const Primitive c = prim(pointed), o = prim(open);
  // At y = 0.5 the radius is 0.5.
  CHECK(hit_distance(c, ray({0, 0.5, -5}, {0, 0, 1})) == doctest::Approx(4.5));
  // Gradient (2x, 2(1 - y), 2z) at (0, 0.5, -0.5) is (0, 1, -1).
  check_vec(hit_normal(c, ray({0, 0.5, -5}, {0, 0, 1})), Vec3(0, 1, -1) / kSqrt2);
  // From below at x = 0.5: the base disc when closed; the inside of the wall at y = 0.5 when open.
  CHECK(hit_distance(c, ray({0.5, -5, 0}, {0, 1, 0})) == doctest::Approx(5));
  check_vec(hit_normal(c, ray({0.5, -5, 0}, {0, 1, 0})), {0, -1, 0});
  CHECK(hit_distance(o, ray({0.5, -5, 0}, {0, 1, 0})) == doctest::Approx(5.5));
  check_vec(hit_normal(o, ray({0.5, -5, 0}, {0, 1, 0})), Vec3(1, 1, 0) / kSqrt2);
  CHECK(hit_distance(c, ray({0, 1.5, -5}, {0, 0, 1})) == -1);  // above the apex
  CHECK(inside(c, {0, 0.5, 0}));
  CHECK_FALSE(inside(c, {0.6, 0.5, 0}));

  // Truncated: radius 0.5 at y = 0 and 1 at y = 1, so r(y) = 0.5 + 0.5 y.
  const Primitive t = prim(ir::Cone{{0, 0, 0}, 0.5, {0, 1, 0}, 1, false});
  CHECK(hit_distance(t, ray({0, 5, 0}, {0, -1, 0})) == doctest::Approx(4));  // wide cap
  check_vec(hit_normal(t, ray({0, 5, 0}, {0, -1, 0})), {0, 1, 0});
  CHECK(hit_distance(t, ray({0, -5, 0}, {0, 1, 0})) == doctest::Approx(5));  // narrow base
  check_vec(hit_normal(t, ray({0, -5, 0}, {0, 1, 0})), {0, -1, 0});
  // x = 0.75 is outside the base disc; the wall has r = 0.75 at y = 0.5.
  CHECK(hit_distance(t, ray({0.75, -5, 0}, {0, 1, 0})) == doctest::Approx(5.5));
}

TEST_CASE("cone: equal radii make a cylinder") {
  const Primitive c = prim(ir::Cone{{0, 0, 0}, 1, {0, 2, 0}, 1, false});
  CHECK(c.kind == ShapeKind::Cylinder);
  CHECK(hit_distance(c, ray({0, 1, -5}, {0, 0, 1})) == doctest::Approx(4));
  CHECK(hit_distance(c, ray({0.5, 5, 0}, {0, -1, 0})) == doctest::Approx(3));
}

TEST_CASE("cone and cylinder with coincident ends are degenerate") {
  CHECK(prim(ir::Cylinder{{1, 1, 1}, {1, 1, 1}, 1, false}).degenerate);
  CHECK(prim(ir::Cone{{1, 1, 1}, 1, {1, 1, 1}, 0.5, false}).degenerate);
}

TEST_CASE("plane: hit, parallel, behind, inside, transformed") {
  const Primitive p = prim(ir::Plane{{0, 1, 0}, -1});  // y = -1
  CHECK(hit_distance(p, ray({0, 1, 0}, {0, -1, 1})) == doctest::Approx(2 * kSqrt2));
  check_vec(hit_normal(p, ray({0, 1, 0}, {0, -1, 1})), {0, 1, 0});
  CHECK(hit_distance(p, ray({0, 1, 0}, {1, 0, 0})) == -1);  // parallel
  CHECK(hit_distance(p, ray({0, 1, 0}, {0, 1, 0})) == -1);  // moving away
  CHECK(hit_distance(p, ray({0, -3, 0}, {0, 1, 0})) == doctest::Approx(2));
  CHECK(inside(p, {0, -2, 0}));  // the side opposite the normal
  CHECK_FALSE(inside(p, {0, 0, 0}));
  CHECK_FALSE(p.finite);
  // y = 0 rotated z*90 (normal +y to -x) then moved 3 along x: the plane x = 3, normal -x.
  const Primitive q = prim(ir::Plane{{0, 1, 0}, 0},
                           transform(glm::translate(ir::Mat4(1.0), ir::Vec3(3, 0, 0)) * rotation(2, 90)));
  CHECK(hit_distance(q, ray({0, 0, 0}, {1, 0, 0})) == doctest::Approx(3));
  check_vec(hit_normal(q, ray({0, 0, 0}, {1, 0, 0})), {-1, 0, 0});
  CHECK(inside(q, {4, 0, 0}));
  CHECK_FALSE(inside(q, {2, 0, 0}));
}

TEST_CASE("quadric: sphere, cylinder, plane-like and cross terms") {
  ir::Quadric ball;  // x^2 + y^2 + z^2 - 4
  ball.a = ball.b = ball.c = 1;
  ball.j = -4;
  const Primitive s = prim(ball);
  CHECK(hit_distance(s, ray({0, 0, -5}, {0, 0, 1})) == doctest::Approx(3));
  check_vec(hit_normal(s, ray({0, 0, -5}, {0, 0, 1})), {0, 0, -1});
  CHECK(hit_distance(s, ray({0, 0, 0}, {0, 1, 0})) == doctest::Approx(2));  // from inside
  CHECK(hit_distance(s, ray({3, 0, -5}, {0, 0, 1})) == -1);
  CHECK(inside(s, {0, 0, 0}));
  CHECK_FALSE(inside(s, {0, 0, 3}));
  CHECK_FALSE(s.finite);

  ir::Quadric tube;  // x^2 + y^2 - 1: infinite along z
  tube.a = tube.b = 1;
  tube.j = -1;
  CHECK(hit_distance(prim(tube), ray({0, 0, 100}, {1, 0, 0})) == doctest::Approx(1));

  ir::Quadric flat;  // y - 2: no quadratic terms, the linear case
  flat.h = 1;
  flat.j = -2;
  CHECK(hit_distance(prim(flat), ray({0, 0, 0}, {0, 1, 0})) == doctest::Approx(2));
  check_vec(hit_normal(prim(flat), ray({0, 0, 0}, {0, 1, 0})), {0, 1, 0});

  ir::Quadric saddle;  // xy - 1: along (1, 1, 0) the point (s, s, 0)/sqrt2 meets it at s = sqrt2
  saddle.d = 1;
  saddle.j = -1;
  const Primitive q = prim(saddle);
  CHECK(hit_distance(q, ray({0, 0, 0}, {1, 1, 0})) == doctest::Approx(kSqrt2));
  check_vec(hit_normal(q, ray({0, 0, 0}, {1, 1, 0})), Vec3(1, 1, 0) / kSqrt2);  // gradient (y, x, 0)
}

TEST_CASE("triangle: inside, outside, on an edge, parallel, no inside") {
  const Primitive t = prim(ir::Triangle{{{0, 0, 5}, {1, 0, 5}, {0, 1, 5}}});
  CHECK(hit_distance(t, ray({0.2, 0.2, 0}, {0, 0, 1})) == doctest::Approx(5));
  const Vec3 n = hit_normal(t, ray({0.2, 0.2, 0}, {0, 0, 1}));
  CHECK(std::abs(n.z) == doctest::Approx(1));
  CHECK(hit_distance(t, ray({0.6, 0.6, 0}, {0, 0, 1})) == -1);   // beyond the long edge
  CHECK(hit_distance(t, ray({0.5, 0.5, 0}, {0, 0, 1})) == 5.0);  // on the long edge: counts
  CHECK(hit_distance(t, ray({-0.1, 0.2, 0}, {0, 0, 1})) == -1);
  CHECK(hit_distance(t, ray({0.2, 0.2, 0}, {1, 0, 0})) == -1);  // parallel to it
  CHECK(hit_distance(t, ray({0.2, 0.2, 0}, {0, 0, -1})) == -1);
  CHECK_FALSE(inside(t, {0.2, 0.2, 5}));
  CHECK(prim(ir::Triangle{{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}}).degenerate);  // zero area
}

TEST_CASE("triangle: a transformed one is hit where its vertices went") {
  // Rotated x*90 (+y to +z), then moved 5 along z: the vertices (0, 0, 5), (1, 0, 5), (0, 0, 6).
  const Primitive t = prim(ir::Triangle{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}},
                           transform(glm::translate(ir::Mat4(1.0), ir::Vec3(0, 0, 5)) * rotation(0, 90)));
  CHECK(hit_distance(t, ray({0.2, 3, 5.2}, {0, -1, 0})) == doctest::Approx(3));
  CHECK(hit_distance(t, ray({0.2, 3, 4.8}, {0, -1, 0})) == -1);
}

TEST_CASE("smooth triangle: interpolated normals") {
  // Normals (0,0,1), (1,0,1), (0,1,1) at (0,0,0), (1,0,0), (0,1,0). At (0.25, 0.25) the
  // barycentric weights are 0.5, 0.25, 0.25: n = (0.25, 0.25, 1), normalised.
  const Primitive s =
      prim(ir::SmoothTriangle{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}});
  const Ray r = ray({0.25, 0.25, -1}, {0, 0, 1});
  CHECK(hit_distance(s, r) == doctest::Approx(1));
  check_vec(hit_normal(s, r), Vec3(0.25, 0.25, 1) / std::sqrt(1.125));
  // At a vertex, that vertex's normal.
  check_vec(hit_normal(s, ray({0.999999, 0.0000005, -1}, {0, 0, 1})), Vec3(1, 0, 1) / kSqrt2, 1e-5);
  // Vertex normals on both sides of the face: POV-Ray calls it degenerate and never hits it.
  const Primitive bad =
      prim(ir::SmoothTriangle{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 1}, {0, 0, -1}, {0, 0, 1}}});
  CHECK(bad.degenerate);
  CHECK(hit_distance(bad, r) == -1);
}

TEST_CASE("ir::SmoothTriangle: its normals (held out of line) are copied with it") {
  ir::SmoothTriangle a{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}};
  ir::SmoothTriangle b = a;
  CHECK(&b.n[1] != &a.n[1]);
  CHECK(b.n[1] == Vec3(1, 0, 1));
  ir::Shape shape = b;  // into the variant and out again
  b = ir::SmoothTriangle{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, -1}, {0, 0, -1}, {0, 0, -1}}};
  CHECK(b.n[2] == Vec3(0, 0, -1));
  CHECK(std::get<ir::SmoothTriangle>(shape).n[2] == Vec3(0, 1, 1));
  CHECK(a.n[0] == Vec3(0, 0, 1));
}

TEST_CASE("world_bounds: the local box's corners through the transform") {
  // Unit sphere scaled by 2 and moved to (1, 2, 3).
  ir::Object s = object(ir::Sphere{{0, 0, 0}, 1}, transform(glm::translate(ir::Mat4(1.0), ir::Vec3(1, 2, 3)) *
                                                            glm::scale(ir::Mat4(1.0), ir::Vec3(2))));
  ir::Aabb b = ir::world_bounds(s);
  check_vec(b.lo, {-1, 0, 1});
  check_vec(b.hi, {3, 4, 5});
  // The box [-1, 1]^3 turned 45 degrees about z reaches sqrt2 along x and y.
  b = ir::world_bounds(object(ir::Box{{-1, -1, -1}, {1, 1, 1}}, transform(rotation(2, 45))));
  check_vec(b.lo, {-kSqrt2, -kSqrt2, -1});
  check_vec(b.hi, {kSqrt2, kSqrt2, 1});
  // A cylinder along y: exactly its radius across, its length along.
  b = ir::world_bounds(object(ir::Cylinder{{0, 0, 0}, {0, 2, 0}, 0.5, false}));
  check_vec(b.lo, {-0.5, 0, -0.5});
  check_vec(b.hi, {0.5, 2, 0.5});
  // A cone: each end with its own radius.
  b = ir::world_bounds(object(ir::Cone{{0, 0, 0}, 1, {0, 3, 0}, 0.25, false}));
  check_vec(b.lo, {-1, 0, -1});
  check_vec(b.hi, {1, 3, 1});
  b = ir::world_bounds(object(ir::Triangle{{{0, 0, 5}, {1, -2, 5}, {0, 1, 7}}}));
  check_vec(b.lo, {0, -2, 5});
  check_vec(b.hi, {1, 1, 7});
  CHECK(std::isinf(ir::world_bounds(object(ir::Plane{})).hi.x));
}
