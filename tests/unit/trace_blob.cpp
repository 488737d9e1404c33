// Blob (trace/shape/blob.cpp): crossings, normals, inside tests and boxes, hand-computed or
// POV-Ray 3.7.0.10's trace(), inside() and min_extent().
#include <cmath>

#include "tests/unit/trace_test_util.h"
#include "trace/shape/blob.h"

using namespace povc;
using namespace povc::trace;
using namespace povc::trace::test;

namespace {

BlobComponent sphere(Vec3 c, double r, double s) {
  BlobComponent b;
  b.a = c;
  b.radius = r;
  b.strength = s;
  return b;
}

BlobComponent cylinder(Vec3 a, Vec3 b, double r, double s) {
  BlobComponent c = sphere(a, r, s);
  c.kind = BlobComponent::Kind::Cylinder;
  c.b = b;
  return c;
}

// The surface of one component of strength 1 at threshold 0.5: (1 - r^2)^2 = 0.5.
const double kHalfRadius = std::sqrt(1 - std::sqrt(0.5));  // 0.541196...

}  // namespace

TEST_CASE("blob: one sphere component, by hand") {
  const Primitive b = keep_model(make_blob(0.5, {sphere({0, 0, 0}, 1, 1)}));
  CHECK(hit_distance(b, ray({0, 0, -5}, {0, 0, 1})) == doctest::Approx(5 - kHalfRadius));
  check_vec(hit_normal(b, ray({0, 0, -5}, {0, 0, 1})), {0, 0, -1});
  CHECK(hit_distance(b, ray({0, 0.6, -5}, {0, 0, 1})) == -1);  // beyond the surface's radius
  CHECK(inside(b, {0, 0, 0}));
  CHECK(inside(b, {0, 0, 0.5}));
  CHECK_FALSE(inside(b, {0, 0, 0.6}));
  // POV-Ray's box is the component's sphere of influence.
  const ir::Aabb box = ir::local_bounds(make_blob(0.5, {sphere({1, 2, 3}, 1, 1)}));
  check_vec(box.lo, {0, 1, 2});
  check_vec(box.hi, {2, 3, 4});
}

TEST_CASE("blob: a negative component hollows the core (POV-Ray's trace and inside)") {
  // blob { threshold 0.5 sphere { 0, 2, 2 } sphere { 0, 1, -3 } }
  const ir::ModelRef m = make_blob(0.5, {sphere({0, 0, 0}, 2, 2), sphere({0, 0, 0}, 1, -3)});
  const Primitive b = keep_model(m);
  // From outside: only the big one acts beyond r = 1, 2 (1 - r^2/4)^2 = 0.5 at r = sqrt 2.
  CHECK(hit_distance(b, ray({0, 0, -5}, {0, 0, 1})) == doctest::Approx(5 - std::sqrt(2.0)));
  // From the hollow centre: POV-Ray hits the inner wall at z = 0.620815427, facing inwards.
  CHECK(hit_distance(b, ray({0, 0, 0}, {0, 0, 1})) == doctest::Approx(0.620815427).epsilon(1e-8));
  check_vec(hit_normal(b, ray({0, 0, 0}, {0, 0, 1})), {0, 0, -1});
  CHECK_FALSE(inside(b, {0, 0, 0}));
  CHECK(inside(b, {0, 0.9, 0}));
  CHECK(inside(b, {0, 1.2, 0}));
  const ir::Aabb box = ir::local_bounds(m);  // the positive component only: POV-Ray's -2..2
  check_vec(box.lo, {-2, -2, -2});
  check_vec(box.hi, {2, 2, 2});
}

TEST_CASE("blob: a cylinder's body and round ends, by hand") {
  const Primitive b = keep_model(make_blob(0.5, {cylinder({-1, 0, 0}, {1, 0, 0}, 1, 1)}));
  CHECK(hit_distance(b, ray({0, 0, -5}, {0, 0, 1})) == doctest::Approx(5 - kHalfRadius));
  check_vec(hit_normal(b, ray({0, 0, -5}, {0, 0, 1})), {0, 0, -1});
  // Along the axis the half sphere at x = -1 gives the end at x = -1 - 0.5412.
  CHECK(hit_distance(b, ray({-5, 0, 0}, {1, 0, 0})) == doctest::Approx(4 - kHalfRadius));
  check_vec(hit_normal(b, ray({-5, 0, 0}, {1, 0, 0})), {-1, 0, 0});
  CHECK(inside(b, {1.5, 0, 0}));
  CHECK_FALSE(inside(b, {1.6, 0, 0}));
}

TEST_CASE("blob: a scaled sphere component and a slanted cylinder (POV-Ray's trace)") {
  // blob { threshold 0.6 cylinder { <-1,0,0>, <1,1,0>, 0.8, 1.5 }
  //        sphere { 0, 1, 1 scale <2,1,1> rotate z*30 } }
  BlobComponent e = sphere({0, 0, 0}, 1, 1);
  e.transformed = true;
  e.to_world = rotation(2, 30) * glm::scale(ir::Mat4(1.0), Vec3(2, 1, 1));
  const ir::ModelRef m = make_blob(0.6, {cylinder({-1, 0, 0}, {1, 1, 0}, 0.8, 1.5), e});
  const Primitive b = keep_model(m);
  CHECK(hit_distance(b, ray({0.3, 0.2, -5}, {0, 0, 1})) == doctest::Approx(5 - 0.534415595).epsilon(1e-8));
  check_vec(hit_normal(b, ray({0.3, 0.2, -5}, {0, 0, 1})), {0.218081382, -0.265369670, -0.93915890}, 1e-7);
  CHECK(hit_distance(b, ray({-5, 0, 0.1}, {1, 0, 0})) == doctest::Approx(5 - 1.475096661).epsilon(1e-8));
  check_vec(hit_normal(b, ray({-5, 0, 0.1}, {1, 0, 0})), {-0.978632344, 0.024498357, 0.204153290}, 1e-7);
  // POV-Ray's box: each element's sphere, widened under its transform.
  const ir::Aabb box = ir::local_bounds(m);
  check_vec(box.lo, {-2.317771, -2.232051, -2.264544}, 1e-6);
  check_vec(box.hi, {2.317771, 2.764544, 2.264544}, 1e-6);
}

TEST_CASE("blob: a uniform scale of one component equals the same sphere resized") {
  BlobComponent scaled = sphere({0.5, 0, 0}, 1, 1);
  scaled.transformed = true;
  scaled.to_world = glm::scale(ir::Mat4(1.0), Vec3(2));
  const Primitive a = keep_model(make_blob(0.5, {scaled}));
  const Primitive b = keep_model(make_blob(0.5, {sphere({1, 0, 0}, 2, 1)}));
  const Ray r = ray({-5, 0.3, 0.2}, {1, 0.05, 0});
  CHECK(hit_distance(a, r) == doctest::Approx(hit_distance(b, r)));
}
