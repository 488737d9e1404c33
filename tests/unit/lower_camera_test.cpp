// lower/: the camera a scene's camera { } block resolves to (docs/SEMANTICS.md, Camera): its items
// take effect in a fixed order (right, direction, angle, up, sky, location, look_at, then the
// transforms as written), and look_at keeps the vectors' lengths and handedness. POV-Ray has no
// way to print a camera's vectors, so every expected vector here is a hand computation from
// those rules; d, r and u are the new direction, right and up.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <string>

#include "lower_test_util.h"

using namespace povc;
using namespace povc::lower::test;

namespace {

const double kHalf = 1 / std::sqrt(2.0);

// The camera of a scene made of `camera { ITEMS }` alone, which must compile without a diagnostic.
ir::Camera camera_of(const std::string& items) {
  auto r = run("camera { " + items + " }\n");
  REQUIRE(r->scene);
  CHECK(r->listing() == "");
  return r->scene->camera;
}

// The diagnostics of `camera { ITEMS }`, which must fail.
std::string camera_errors(const std::string& items) {
  auto r = run("camera { " + items + " }\n");
  CHECK_FALSE(r->scene);
  return r->listing();
}

}  // namespace

TEST_CASE("lower camera: the default camera") {
  // POV-Ray's defaults: right is 1.33, not 4/3. A scene without a camera gets the same one.
  for (const char* text : {"camera { }\n", "sphere { 0, 1 }\n"}) {
    CAPTURE(text);
    auto r = run(text);
    REQUIRE(r->scene);
    const ir::Camera& c = r->scene->camera;
    check_vec(c.location, 0, 0, 0);
    check_vec(c.direction, 0, 0, 1);
    check_vec(c.up, 0, 1, 0);
    check_vec(c.right, 1.33, 0, 0);
  }
}

TEST_CASE("lower camera: angle sets the length of direction from |right|") {
  // |right| / (2 tan 45) = 1.33 / 2.
  check_vec(camera_of("angle 90").direction, 0, 0, 0.665);
  // 1 / (2 tan 30) = sqrt(3) / 2, whether angle is written after direction or before it.
  check_vec(camera_of("right x direction 10*z angle 60").direction, 0, 0, std::sqrt(3.0) / 2);
  check_vec(camera_of("angle 60 right x direction 10*z").direction, 0, 0, std::sqrt(3.0) / 2);
}

TEST_CASE("lower camera: look_at along an axis") {
  // d = -x; r = sky x d = y x -x = +z; u = d x r = -x x z = +y.
  const ir::Camera c = camera_of("location <5, 0, 0> look_at <0, 0, 0>");
  check_vec(c.location, 5, 0, 0);
  check_vec(c.direction, -1, 0, 0);
  check_vec(c.right, 0, 0, 1.33);
  check_vec(c.up, 0, 1, 0);
}

TEST_CASE("lower camera: look_at from above and behind") {
  // d = (0, -1, 1)/sqrt2; r = y x d normalised = +x; u = d x r = (0, 1, 1)/sqrt2.
  const ir::Camera c = camera_of("location <0, 5, -5> look_at <0, 0, 0>");
  check_vec(c.direction, 0, -kHalf, kHalf);
  check_vec(c.right, 1.33, 0, 0);
  check_vec(c.up, 0, kHalf, kHalf);
}

TEST_CASE("lower camera: look_at keeps the lengths of direction, up and right") {
  const ir::Camera c =
      camera_of("direction <0, 0, 3> up <0, 2, 0> right <4, 0, 0> location <5, 0, 0> look_at <0, 0, 0>");
  check_vec(c.direction, -3, 0, 0);
  check_vec(c.up, 0, 2, 0);
  check_vec(c.right, 0, 0, 4);
}

TEST_CASE("lower camera: angle with look_at") {
  // The angle's length 0.665 along d = -x.
  check_vec(camera_of("angle 90 location <5, 0, 0> look_at <0, 0, 0>").direction, -0.665, 0, 0);
}

TEST_CASE("lower camera: a right-handed right vector stays right-handed under look_at") {
  // h = sign((up x direction) . right) = sign(x . -1.33x) < 0, so right = -|right| r = -1.33x.
  const ir::Camera c = camera_of("right <-1.33, 0, 0> location <0, 0, -5> look_at <0, 0, 0>");
  check_vec(c.right, -1.33, 0, 0);
  check_vec(c.direction, 0, 0, 1);
  check_vec(c.up, 0, 1, 0);
}

TEST_CASE("lower camera: sky tilts the camera") {
  // d = z; r = sky x d = x x z = -y; u = d x r = z x -y = +x.
  const ir::Camera c = camera_of("sky <1, 0, 0> location <0, 0, -5> look_at <0, 0, 0>");
  check_vec(c.direction, 0, 0, 1);
  check_vec(c.right, 0, -1.33, 0);
  check_vec(c.up, 1, 0, 0);
}

TEST_CASE("lower camera: the sky parallel to the view keeps the old right, with a warning") {
  auto r = run("camera { location <0, 5, 0> look_at <0, 0, 0> }\n");
  REQUIRE(r->scene);
  CHECK(r->listing() == "1:29: warning: the camera looks along its sky vector; the right vector is kept\n");
  const Diagnostic& w = r->diags.all().at(0);
  REQUIRE(w.help.size() == 1);
  CHECK(w.help[0] == "set a sky vector that is not parallel to look_at - location");
  // d = -y; r = the old right, normalised: +x; u = d x r = -y x x = +z.
  const ir::Camera& c = r->scene->camera;
  check_vec(c.direction, 0, -1, 0);
  check_vec(c.right, 1.33, 0, 0);
  check_vec(c.up, 0, 0, 1);
}

TEST_CASE("lower camera: degenerate cameras are errors") {
  CHECK(camera_errors("location <1, 2, 3> look_at <1, 2, 3>") ==
        "1:29: error: the look_at point of a camera is at its location\n");
  CHECK(camera_errors("direction <0, 0, 0>") == "1:10: error: the direction of a camera must not be zero\n");
  // The angle is the horizontal field of view: it must lie strictly between 0 and 180.
  CHECK(camera_errors("angle 180") ==
        "1:10: error: the angle of a camera must be greater than 0 and less than 180 degrees, not 180\n");
  CHECK(camera_errors("angle 0") ==
        "1:10: error: the angle of a camera must be greater than 0 and less than 180 degrees, not 0\n");
}

TEST_CASE("lower camera: the camera's transforms apply after its items") {
  // rotate y*90 maps z to x and x to -z: location <0,0,-5> goes to <-5,0,0>, then up by 1.
  const ir::Camera c = camera_of("location <0, 0, -5> rotate <0, 90, 0> translate <0, 1, 0>");
  check_vec(c.location, -5, 1, 0);
  check_vec(c.direction, 1, 0, 0);
  check_vec(c.right, 0, 0, -1.33);
  check_vec(c.up, 0, 1, 0);
}

TEST_CASE("lower camera: the last item of each kind counts, and look_at follows location") {
  // look_at is applied after location although written first; the second location replaces the
  // first, and the translation comes last of all.
  const ir::Camera c =
      camera_of("look_at <0, 0, 0> location <0, 0, -9> location <5, 0, 0> translate <0, 0, 1>");
  check_vec(c.location, 5, 0, 1);
  check_vec(c.direction, -1, 0, 0);
  check_vec(c.right, 0, 0, 1.33);
}

TEST_CASE("lower camera: orthographic sizes its view from the look_at distance") {
  // No up or right: both scaled by |look_at - location| / |direction| = 5 / 1.
  ir::Camera c = camera_of("orthographic location <0, 0, -5> look_at <0, 0, 0>");
  CHECK(c.projection == ir::Projection::Orthographic);
  CHECK(c.right.x == doctest::Approx(6.65));
  CHECK(c.up.y == doctest::Approx(5));
  // angle 90: direction 1.33 / (2 tan 45) = 0.665, then scaled by 5 / 0.665 = 7.5188: right is
  // 2 * 5 * tan 45 = 10 wide.
  c = camera_of("orthographic angle 90 location <0, 0, -5> look_at <0, 0, 0>");
  CHECK(c.right.x == doctest::Approx(10));
  CHECK(c.up.y == doctest::Approx(7.518797));
  // Up or right written, no angle: kept as written.
  c = camera_of("orthographic location <0, 0, -5> up 3*y right 4*x look_at <0, 0, 0>");
  CHECK(c.right.x == doctest::Approx(4));
  CHECK(c.up.y == doctest::Approx(3));
  // A bare angle: no change of direction, but the look_at scaling.
  c = camera_of("orthographic angle location <0, 0, -2> up 3*y look_at <0, 0, 0>");
  CHECK(c.up.y == doctest::Approx(6));
  CHECK(camera_of("location <0, 0, -5>").projection == ir::Projection::Perspective);
}

TEST_CASE("lower camera: the other projections keep their angle; spherical's second is half the first") {
  ir::Camera c = camera_of("fisheye angle 180");
  CHECK(c.projection == ir::Projection::Fisheye);
  CHECK(c.angle == 180);
  CHECK(c.direction.z == doctest::Approx(1));  // the angle does not resize the direction
  c = camera_of("cylinder 3 angle 120");
  CHECK(c.projection == ir::Projection::Cylinder3);
  c = camera_of("spherical angle 300");
  CHECK(c.h_angle == 300);
  CHECK(c.v_angle == 150);
  c = camera_of("spherical angle 200, 90");
  CHECK(c.v_angle == 90);
  CHECK(camera_of("ultra_wide_angle").angle == 90);  // POV-Ray's default
  CHECK(camera_errors("cylinder 5") == "1:19: error: a cylinder camera is of kind 1, 2, 3 or 4, not 5\n");
}
