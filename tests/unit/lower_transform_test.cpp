// lower/: transforms: POV-Ray's rotation convention, composition order, matrix, and the checks.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <string>

#include "ast/diagnostics.h"
#include "ast/scene.h"
#include "lower/eval.h"
#include "lower/symbols.h"
#include "lower/transform.h"
#include "lower_test_ast.h"

using namespace povc;
using namespace povc::lower;
using namespace povc::test_ast;

namespace {

ast::Transform transform(ast::TransformKind k, ast::ExprPtr v) { return ast::Transform{{}, k, std::move(v)}; }

struct Env {
  Diagnostics diags;
  Symbols symbols;
  Evaluator ev{symbols, diags};
  Env() { diags.add_file(std::make_shared<SourceFile>("test.pov", std::string(100, ' '))); }
};

void check_vec(const Vec3& v, double x, double y, double z) {
  CHECK(v.x == doctest::Approx(x));
  CHECK(v.y == doctest::Approx(y));
  CHECK(v.z == doctest::Approx(z));
}

void check_inverse(const Xform& x) {
  const Mat4 p = x.to_local * x.to_world;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) CHECK(p[c][r] == doctest::Approx(c == r ? 1.0 : 0.0));
  }
}

}  // namespace

TEST_CASE("lower transform: rotate z*90 maps +x to +y (POV-Ray's convention)") {
  const Xform r = rotation({0, 0, 90});
  check_vec(transform_point(r.to_world, {1, 0, 0}), 0, 1, 0);
  check_vec(transform_point(r.to_world, {0, 1, 0}), -1, 0, 0);
  check_inverse(r);
}

TEST_CASE("lower transform: rotate x*90 maps +y to +z, rotate y*90 maps +z to +x and +x to -z") {
  check_vec(transform_point(rotation({90, 0, 0}).to_world, {0, 1, 0}), 0, 0, 1);
  check_vec(transform_point(rotation({0, 90, 0}).to_world, {0, 0, 1}), 1, 0, 0);
  check_vec(transform_point(rotation({0, 90, 0}).to_world, {1, 0, 0}), 0, 0, -1);
}

TEST_CASE("lower transform: rotate <a,b,c> is about x, then y, then z") {
  // y --x 90--> z --y 90--> x.
  check_vec(transform_point(rotation({90, 90, 0}).to_world, {0, 1, 0}), 1, 0, 0);
  // x --y 90--> -z --z 90--> -z (z rotation leaves it).
  check_vec(transform_point(rotation({0, 90, 90}).to_world, {1, 0, 0}), 0, 0, -1);
  // x --x 90--> x --z 90--> y.
  check_vec(transform_point(rotation({90, 0, 90}).to_world, {1, 0, 0}), 0, 1, 0);
  // 30 degrees about z: (cos 30, sin 30, 0).
  check_vec(transform_point(rotation({0, 0, 30}).to_world, {1, 0, 0}), std::sqrt(3.0) / 2, 0.5, 0);
  check_inverse(rotation({10, 20, 30}));
}

TEST_CASE("lower transform: transforms compose in written order") {
  // translate x then scale 2: the origin goes to x, then to 2x.
  const Xform a = then(translation({1, 0, 0}), scaling(Vec3(2)));
  check_vec(transform_point(a.to_world, {0, 0, 0}), 2, 0, 0);
  // scale 2 then translate x: the origin goes to x.
  const Xform b = then(scaling(Vec3(2)), translation({1, 0, 0}));
  check_vec(transform_point(b.to_world, {0, 0, 0}), 1, 0, 0);
  check_vec(transform_point(b.to_world, {1, 1, 1}), 3, 2, 2);
  // rotate z*90 then translate <0,0,5>: x goes to y, then to <0,1,5>.
  const Xform c = then(rotation({0, 0, 90}), translation({0, 0, 5}));
  check_vec(transform_point(c.to_world, {1, 0, 0}), 0, 1, 5);
  check_vec(transform_point(c.to_local, {0, 1, 5}), 1, 0, 0);
  check_inverse(a);
  check_inverse(b);
  check_inverse(c);
}

TEST_CASE("lower transform: matrix <m00..m32> maps x' = x m00 + y m10 + z m20 + m30") {
  // A translation by <4,5,6>.
  auto t = from_matrix({1, 0, 0, 0, 1, 0, 0, 0, 1, 4, 5, 6});
  REQUIRE(t);
  check_vec(transform_point(t->to_world, {1, 1, 1}), 5, 6, 7);
  // A shear: m10 = 2 means x' = x + 2y.
  auto s = from_matrix({1, 0, 0, 2, 1, 0, 0, 0, 1, 0, 0, 0});
  REQUIRE(s);
  check_vec(transform_point(s->to_world, {0, 1, 0}), 2, 1, 0);
  check_vec(transform_point(s->to_world, {1, 0, 0}), 1, 0, 0);
  // m01 = 3 means y' = 3x + y.
  auto u = from_matrix({1, 3, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0});
  REQUIRE(u);
  check_vec(transform_point(u->to_world, {1, 0, 0}), 1, 3, 0);
  check_inverse(*s);
  check_inverse(*u);
  // The same as the equivalent rotation: rotate z*90 is <0,1,0, -1,0,0, 0,0,1, 0,0,0>.
  auto r = from_matrix({0, 1, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0});
  REQUIRE(r);
  check_vec(transform_point(r->to_world, {1, 0, 0}), 0, 1, 0);
  // Singular.
  CHECK_FALSE(from_matrix({1, 1, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0}));
}

TEST_CASE("lower transform: evaluating transform items") {
  Env env;
  auto t = eval_transform(env.ev, transform(ast::TransformKind::Translate, vec(1, 2, 3)));
  REQUIRE(t);
  check_vec(transform_point(t->to_world, {0, 0, 0}), 1, 2, 3);
  // A float scale is uniform.
  auto s = eval_transform(env.ev, transform(ast::TransformKind::Scale, num(3)));
  REQUIRE(s);
  check_vec(transform_point(s->to_world, {1, 1, 1}), 3, 3, 3);
  auto r = eval_transform(env.ev, transform(ast::TransformKind::Rotate, vec(0, 0, 90)));
  REQUIRE(r);
  check_vec(transform_point(r->to_world, {1, 0, 0}), 0, 1, 0);
  auto m =
      eval_transform(env.ev, transform(ast::TransformKind::Matrix, vec(2, 0, 0, 0, 2, 0, 0, 0, 2, 1, 1, 1)));
  REQUIRE(m);
  check_vec(transform_point(m->to_world, {1, 1, 1}), 3, 3, 3);
  CHECK(env.diags.error_count() == 0);
  CHECK(env.diags.warning_count() == 0);
}

TEST_CASE("lower transform: a zero scale component becomes 1 with a warning, as POV-Ray does") {
  Env env;
  auto s = eval_transform(env.ev, transform(ast::TransformKind::Scale, vec(0, 2, 3)));
  REQUIRE(s);
  check_vec(transform_point(s->to_world, {1, 1, 1}), 1, 2, 3);
  CHECK(env.diags.error_count() == 0);
  CHECK(env.diags.warning_count() == 1);
  CHECK(env.diags.all().back().message == "scaling x by 0; changed to 1, as POV-Ray does");
}

TEST_CASE("lower transform: matrix checks") {
  Env env;
  // An all-zero column is changed to scale by 1, as POV-Ray does (three warnings here).
  auto z =
      eval_transform(env.ev, transform(ast::TransformKind::Matrix, vec(0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 2, 3)));
  REQUIRE(z);
  check_vec(transform_point(z->to_world, {1, 1, 1}), 2, 3, 4);
  CHECK(env.diags.warning_count() == 3);
  // Singular without a zero column: an error.
  CHECK_FALSE(
      eval_transform(env.ev, transform(ast::TransformKind::Matrix, vec(1, 1, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0))));
  CHECK(env.diags.error_count() == 1);
  CHECK(env.diags.all().back().message == "this matrix is singular (it has no inverse)");
  // The wrong number of numbers.
  CHECK_FALSE(eval_transform(env.ev, transform(ast::TransformKind::Matrix, vec(1, 0, 0))));
  CHECK(env.diags.error_count() == 2);
}

TEST_CASE("lower transform: the IR transform and its identity flag") {
  CHECK(to_ir(Xform{}).identity);
  CHECK(to_ir(translation({0, 0, 0})).identity);
  const ir::Transform t = to_ir(then(translation({1, 2, 3}), scaling({2, 2, 2})));
  CHECK_FALSE(t.identity);
  check_vec(Vec3(t.to_world * glm::dvec4(0, 0, 0, 1)), 2, 4, 6);
  check_vec(Vec3(t.to_local * glm::dvec4(2, 4, 6, 1)), 0, 0, 0);
}
