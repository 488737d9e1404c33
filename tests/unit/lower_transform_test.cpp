// lower/: an object's transforms read from scene text: POV-Ray's rotation convention, the order in
// which transforms compose, matrix, and the checks on scale and matrix. Points are mapped with the
// object's to_world (and back with to_local). Where a comment says POV-Ray printed a value, it is
// POV-Ray 3.7's #debug output for the same vrotate, or the min_extent/max_extent of the same box
// (`povray +Iscene.pov -D`); the rest are hand computations.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <string>

#include "lower_test_util.h"

using namespace povc;
using namespace povc::lower::test;

namespace {

// `sphere { 0, 1 MODIFIERS }`: one object carrying the transforms under test.
std::unique_ptr<Run> moved(const std::string& modifiers) {
  return run("sphere { 0, 1 " + modifiers + " }\n");
}

ir::Vec3 to_local(const ir::Object& o, ir::Vec3 p) {
  return ir::Vec3(o.transform->to_local * glm::dvec4(p, 1.0));
}

// to_local must be the inverse of to_world: their product is the identity.
void check_inverse(const ir::Object& o) {
  const ir::Mat4 p = o.transform->to_local * o.transform->to_world;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) CHECK(p[c][r] == doctest::Approx(c == r ? 1.0 : 0.0));
  }
}

// Where the object of `modifiers` maps the point p, with no diagnostic on the way.
ir::Vec3 image_of(const std::string& modifiers, ir::Vec3 p) {
  auto r = moved(modifiers);
  REQUIRE(r->scene);
  CHECK(r->listing() == "");
  return to_world(r->object(0), p);
}

}  // namespace

TEST_CASE("lower transform: rotate z*90 maps +x to +y (POV-Ray's convention)") {
  // POV-Ray printed 0,1,0 for vrotate(x, z*90) and -1,0,0 for vrotate(y, z*90).
  auto r = moved("rotate z*90");
  REQUIRE(r->scene);
  const ir::Object& o = r->object(0);
  check_vec(to_world(o, {1, 0, 0}), 0, 1, 0);
  check_vec(to_world(o, {0, 1, 0}), -1, 0, 0);
  check_vec(to_local(o, {0, 1, 0}), 1, 0, 0);
  check_inverse(o);
}

TEST_CASE("lower transform: rotate x*90 maps +y to +z, rotate y*90 maps +z to +x and +x to -z") {
  // POV-Ray printed 0,0,1; 1,0,0 and 0,0,-1 for the same vrotate calls.
  check_vec(image_of("rotate x*90", {0, 1, 0}), 0, 0, 1);
  check_vec(image_of("rotate y*90", {0, 0, 1}), 1, 0, 0);
  check_vec(image_of("rotate y*90", {1, 0, 0}), 0, 0, -1);
}

TEST_CASE("lower transform: rotate <a,b,c> is about x, then y, then z") {
  // POV-Ray printed each of these for vrotate with the same vectors.
  // y --x 90--> z --y 90--> x.
  check_vec(image_of("rotate <90, 90, 0>", {0, 1, 0}), 1, 0, 0);
  // x --y 90--> -z --z 90--> -z (a rotation about z leaves it).
  check_vec(image_of("rotate <0, 90, 90>", {1, 0, 0}), 0, 0, -1);
  // x --x 90--> x --z 90--> y.
  check_vec(image_of("rotate <90, 0, 90>", {1, 0, 0}), 0, 1, 0);
  // 30 degrees about z: (cos 30, sin 30, 0).
  check_vec(image_of("rotate z*30", {1, 0, 0}), std::sqrt(3.0) / 2, 0.5, 0);
  auto r = moved("rotate <10, 20, 30>");
  REQUIRE(r->scene);
  check_inverse(r->object(0));
}

TEST_CASE("lower transform: transforms compose in the order written") {
  // translate x then scale 2: the origin goes to x, then to 2x.
  auto a = moved("translate x scale 2");
  REQUIRE(a->scene);
  check_vec(to_world(a->object(0), {0, 0, 0}), 2, 0, 0);
  check_inverse(a->object(0));
  // scale 2 then translate x: the origin goes to x, and <1,1,1> to <3,2,2>.
  auto b = moved("scale 2 translate x");
  REQUIRE(b->scene);
  check_vec(to_world(b->object(0), {0, 0, 0}), 1, 0, 0);
  check_vec(to_world(b->object(0), {1, 1, 1}), 3, 2, 2);
  check_inverse(b->object(0));
  // rotate z*90 then translate <0,0,5>: x goes to y, then to <0,1,5>; and back.
  auto c = moved("rotate z*90 translate <0, 0, 5>");
  REQUIRE(c->scene);
  check_vec(to_world(c->object(0), {1, 0, 0}), 0, 1, 5);
  check_vec(to_local(c->object(0), {0, 1, 5}), 1, 0, 0);
  check_inverse(c->object(0));
}

TEST_CASE("lower transform: matrix <m00..m32> maps x' = x m00 + y m10 + z m20 + m30") {
  // A translation by <4,5,6>.
  check_vec(image_of("matrix <1,0,0, 0,1,0, 0,0,1, 4,5,6>", {1, 1, 1}), 5, 6, 7);
  // A shear: m10 = 2 means x' = x + 2y (POV-Ray printed max_extent 3,1,1 for the unit box
  // under this matrix).
  auto s = moved("matrix <1,0,0, 2,1,0, 0,0,1, 0,0,0>");
  REQUIRE(s->scene);
  check_vec(to_world(s->object(0), {0, 1, 0}), 2, 1, 0);
  check_vec(to_world(s->object(0), {1, 0, 0}), 1, 0, 0);
  check_inverse(s->object(0));
  // m01 = 3 means y' = 3x + y.
  auto u = moved("matrix <1,3,0, 0,1,0, 0,0,1, 0,0,0>");
  REQUIRE(u->scene);
  check_vec(to_world(u->object(0), {1, 0, 0}), 1, 3, 0);
  check_inverse(u->object(0));
  // The matrix of rotate z*90 does what rotate z*90 does.
  check_vec(image_of("matrix <0,1,0, -1,0,0, 0,0,1, 0,0,0>", {1, 0, 0}), 0, 1, 0);
}

TEST_CASE("lower transform: translate, a float scale, rotate and matrix, without a diagnostic") {
  check_vec(image_of("translate <1, 2, 3>", {0, 0, 0}), 1, 2, 3);
  // A float scale is uniform.
  check_vec(image_of("scale 3", {1, 1, 1}), 3, 3, 3);
  check_vec(image_of("rotate <0, 0, 90>", {1, 0, 0}), 0, 1, 0);
  // Scale 2 and translate <1,1,1> in one matrix.
  check_vec(image_of("matrix <2,0,0, 0,2,0, 0,0,2, 1,1,1>", {1, 1, 1}), 3, 3, 3);
}

TEST_CASE("lower transform: a zero scale component becomes 1 with a warning, as POV-Ray does") {
  // POV-Ray warns "Illegal Value: Scale X by 0.0. Changed to 1.0." and printed max_extent
  // 1,2,3 for the unit box scaled by <0,2,3>.
  auto r = moved("scale <0, 2, 3>");
  REQUIRE(r->scene);
  check_vec(to_world(r->object(0), {1, 1, 1}), 1, 2, 3);
  CHECK(r->listing() == "1:21: warning: scaling x by 0; changed to 1, as POV-Ray does\n");
}

TEST_CASE(
    "lower transform: a matrix with zero columns is fixed as POV-Ray does; a singular one is an error") {
  // POV-Ray warns "Illegal matrix column: Scale by 0.0. Changed to 1.0." three times and
  // printed the extents 1,2,3 / 2,3,4 for the unit box under this matrix: a translation by <1,2,3>.
  auto z = moved("matrix <0,0,0, 0,0,0, 0,0,0, 1,2,3>");
  REQUIRE(z->scene);
  check_vec(to_world(z->object(0), {1, 1, 1}), 2, 3, 4);
  CHECK(z->listing() ==
        "1:22: warning: matrix column 0 scales by 0; m00 changed to 1, as POV-Ray does\n"
        "1:22: warning: matrix column 1 scales by 0; m11 changed to 1, as POV-Ray does\n"
        "1:22: warning: matrix column 2 scales by 0; m22 changed to 1, as POV-Ray does\n");
  // Singular without a zero column: POV-Ray stops with "Singular matrix in MInvers".
  // (A matrix of the wrong length is in lower_expr_test.cpp.)
  auto s = moved("matrix <1,1,0, 1,1,0, 0,0,1, 0,0,0>");
  CHECK_FALSE(s->scene);
  CHECK(s->listing() == "1:22: error: this matrix is singular (it has no inverse)\n");
}

TEST_CASE("lower transform: an object without transforms, or with identities only, has the identity") {
  auto r =
      run("sphere { 0, 1 }\n"
          "sphere { 0, 1 translate 0 rotate 0 scale 1 }\n"
          "sphere { 0, 1 translate <1, 2, 3> scale 2 }\n");
  REQUIRE(r->scene);
  CHECK(r->object(0).transform->identity);
  CHECK(r->object(1).transform->identity);
  const ir::Object& o = r->object(2);
  CHECK_FALSE(o.transform->identity);
  check_vec(to_world(o, {0, 0, 0}), 2, 4, 6);
  check_vec(to_local(o, {2, 4, 6}), 0, 0, 0);
}
