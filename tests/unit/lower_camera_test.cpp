// lower/: camera resolution (docs/SEMANTICS.md, Camera), with hand-computed vectors.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <string>

#include "ast/diagnostics.h"
#include "ast/scene.h"
#include "lower/camera.h"
#include "lower/eval.h"
#include "lower/symbols.h"
#include "lower/transform.h"
#include "lower_test_ast.h"

using namespace povc;
using namespace povc::lower;
using namespace povc::test_ast;

namespace {

struct Env {
  Diagnostics diags;
  Env() { diags.add_file(std::make_shared<SourceFile>("test.pov", std::string(100, ' '))); }
};

void check_vec(const Vec3& v, double x, double y, double z) {
  CHECK(v.x == doctest::Approx(x));
  CHECK(v.y == doctest::Approx(y));
  CHECK(v.z == doctest::Approx(z));
}

Located<Vec3> at_(Vec3 v) { return {v, {}}; }

const double kHalf = 1 / std::sqrt(2.0);

}  // namespace

TEST_CASE("lower camera: the default camera") {
  Env env;
  auto c = resolve_camera(CameraSpec{}, env.diags);
  REQUIRE(c);
  check_vec(c->location, 0, 0, 0);
  check_vec(c->direction, 0, 0, 1);
  check_vec(c->up, 0, 1, 0);
  check_vec(c->right, 1.33, 0, 0);
}

TEST_CASE("lower camera: angle sets the length of direction from |right|") {
  Env env;
  CameraSpec s;
  s.angle = Located<double>{90, {}};
  auto c = resolve_camera(s, env.diags);
  REQUIRE(c);
  // |right| / (2 tan 45) = 1.33 / 2.
  check_vec(c->direction, 0, 0, 0.665);

  CameraSpec t;
  t.right = at_({1, 0, 0});
  t.direction = at_({0, 0, 10});
  t.angle = Located<double>{60, {}};
  auto d = resolve_camera(t, env.diags);
  REQUIRE(d);
  // 1 / (2 tan 30) = sqrt(3) / 2; direction is applied before angle whatever the written order.
  check_vec(d->direction, 0, 0, std::sqrt(3.0) / 2);
  CHECK(env.diags.error_count() == 0);
}

TEST_CASE("lower camera: look_at along an axis") {
  Env env;
  CameraSpec s;
  s.location = at_({5, 0, 0});
  s.look_at = at_({0, 0, 0});
  auto c = resolve_camera(s, env.diags);
  REQUIRE(c);
  // d = -x; r = sky x d = y x -x = +z; u = d x r = -x x z = +y.
  check_vec(c->location, 5, 0, 0);
  check_vec(c->direction, -1, 0, 0);
  check_vec(c->right, 0, 0, 1.33);
  check_vec(c->up, 0, 1, 0);
}

TEST_CASE("lower camera: look_at from above and behind") {
  Env env;
  CameraSpec s;
  s.location = at_({0, 5, -5});
  s.look_at = at_({0, 0, 0});
  auto c = resolve_camera(s, env.diags);
  REQUIRE(c);
  // d = (0, -1, 1)/sqrt2; r = y x d normalised = +x; u = d x r = (0, 1, 1)/sqrt2.
  check_vec(c->direction, 0, -kHalf, kHalf);
  check_vec(c->right, 1.33, 0, 0);
  check_vec(c->up, 0, kHalf, kHalf);
}

TEST_CASE("lower camera: look_at keeps the lengths of direction, up and right") {
  Env env;
  CameraSpec s;
  s.direction = at_({0, 0, 3});
  s.up = at_({0, 2, 0});
  s.right = at_({4, 0, 0});
  s.location = at_({5, 0, 0});
  s.look_at = at_({0, 0, 0});
  auto c = resolve_camera(s, env.diags);
  REQUIRE(c);
  check_vec(c->direction, -3, 0, 0);
  check_vec(c->up, 0, 2, 0);
  check_vec(c->right, 0, 0, 4);
}

TEST_CASE("lower camera: angle with look_at") {
  Env env;
  CameraSpec s;
  s.angle = Located<double>{90, {}};
  s.location = at_({5, 0, 0});
  s.look_at = at_({0, 0, 0});
  auto c = resolve_camera(s, env.diags);
  REQUIRE(c);
  check_vec(c->direction, -0.665, 0, 0);
}

TEST_CASE("lower camera: a right-handed right vector stays right-handed under look_at") {
  Env env;
  CameraSpec s;
  s.right = at_({-1.33, 0, 0});
  s.location = at_({0, 0, -5});
  s.look_at = at_({0, 0, 0});
  auto c = resolve_camera(s, env.diags);
  REQUIRE(c);
  // h = ((up x direction) . right) < 0, so right = -|right| r.
  check_vec(c->right, -1.33, 0, 0);
  check_vec(c->direction, 0, 0, 1);
  check_vec(c->up, 0, 1, 0);
}

TEST_CASE("lower camera: sky tilts the camera") {
  Env env;
  CameraSpec s;
  s.sky = at_({1, 0, 0});
  s.location = at_({0, 0, -5});
  s.look_at = at_({0, 0, 0});
  auto c = resolve_camera(s, env.diags);
  REQUIRE(c);
  // d = z; r = x x z = -y; u = z x -y = +x.
  check_vec(c->direction, 0, 0, 1);
  check_vec(c->right, 0, -1.33, 0);
  check_vec(c->up, 1, 0, 0);
}

TEST_CASE("lower camera: the sky parallel to the view keeps the old right, with a warning") {
  Env env;
  CameraSpec s;
  s.location = at_({0, 5, 0});
  s.look_at = at_({0, 0, 0});
  auto c = resolve_camera(s, env.diags);
  REQUIRE(c);
  CHECK(env.diags.error_count() == 0);
  CHECK(env.diags.warning_count() == 1);
  // d = -y; r = the old right, normalised: +x; u = -y x x = +z.
  check_vec(c->direction, 0, -1, 0);
  check_vec(c->right, 1.33, 0, 0);
  check_vec(c->up, 0, 0, 1);
}

TEST_CASE("lower camera: degenerate cameras are errors") {
  Env env;
  CameraSpec same;
  same.location = at_({1, 2, 3});
  same.look_at = at_({1, 2, 3});
  CHECK_FALSE(resolve_camera(same, env.diags));
  CHECK(env.diags.all().back().message == "the look_at point of a camera is at its location");

  CameraSpec zero;
  zero.direction = at_({0, 0, 0});
  CHECK_FALSE(resolve_camera(zero, env.diags));
  CHECK(env.diags.all().back().message == "the direction of a camera must not be zero");

  CameraSpec wide;
  wide.angle = Located<double>{180, {}};
  CHECK_FALSE(resolve_camera(wide, env.diags));
  CameraSpec none;
  none.angle = Located<double>{0, {}};
  CHECK_FALSE(resolve_camera(none, env.diags));
  CHECK(env.diags.error_count() == 4);
}

TEST_CASE("lower camera: the camera's transforms apply after its items") {
  Env env;
  CameraSpec s;
  s.location = at_({0, 0, -5});
  s.transforms.push_back(rotation({0, 90, 0}));
  s.transforms.push_back(translation({0, 1, 0}));
  auto c = resolve_camera(s, env.diags);
  REQUIRE(c);
  // rotate y*90 maps z to x and x to -z.
  check_vec(c->location, -5, 1, 0);
  check_vec(c->direction, 1, 0, 0);
  check_vec(c->right, 0, 0, -1.33);
  check_vec(c->up, 0, 1, 0);
}

TEST_CASE("lower camera: items from the AST, the last of each kind written") {
  Env env;
  Symbols symbols;
  Evaluator ev(symbols, env.diags);
  ast::Camera cam;
  cam.items.emplace_back(ast::CameraItem{{}, ast::CameraItemKind::LookAt, vec(0, 0, 0)});
  cam.items.emplace_back(ast::CameraItem{{}, ast::CameraItemKind::Location, vec(0, 0, -9)});
  cam.items.emplace_back(ast::CameraItem{{}, ast::CameraItemKind::Location, vec(5, 0, 0)});
  cam.items.emplace_back(ast::Transform{{}, ast::TransformKind::Translate, vec(0, 0, 1)});
  auto spec = eval_camera(ev, cam);
  REQUIRE(spec);
  auto c = resolve_camera(*spec, env.diags);
  REQUIRE(c);
  // look_at is applied after location although written first.
  check_vec(c->location, 5, 0, 1);
  check_vec(c->direction, -1, 0, 0);
  CHECK(env.diags.error_count() == 0);
}
