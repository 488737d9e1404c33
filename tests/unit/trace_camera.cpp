// Camera rays for the default camera, computed by hand from docs/SEMANTICS.md's formula.
#include <cmath>
#include <limits>
#include <string>

#include "tests/unit/trace_test_util.h"
#include "trace/camera.h"

using namespace povc;
using namespace povc::trace;
using namespace povc::trace::test;

TEST_CASE("default camera: the centre pixel looks straight down +z") {
  const CameraRays cam(ir::Camera{}, 5, 5);
  const Ray r = cam.ray(2, 2);  // x0 = 2.5/5 - 0.5 = 0, y0 = 0.5 - 2.5/5 = 0
  check_vec(r.origin, {0, 0, 0});
  check_vec(r.direction, {0, 0, 1});
}

TEST_CASE("default camera: corner pixels, right = 1.33 and no aspect correction") {
  const CameraRays cam(ir::Camera{}, 5, 5);
  // Top left (0, 0): x0 = 0.5/5 - 0.5 = -0.4, y0 = 0.5 - 0.5/5 = 0.4;
  // direction (0, 0, 1) + x0 (1.33, 0, 0) + y0 (0, 1, 0) = (-0.532, 0.4, 1).
  const double len = std::sqrt(0.532 * 0.532 + 0.4 * 0.4 + 1.0);
  check_vec(cam.ray(0, 0).direction, Vec3(-0.532, 0.4, 1) / len);
  // Bottom right (4, 4): x0 = 0.4, y0 = -0.4.
  check_vec(cam.ray(4, 4).direction, Vec3(0.532, -0.4, 1) / len);
  // A wide image keeps the same right vector: pixel (0, 1) of 4 x 2 has x0 = -0.375, y0 = -0.25.
  const CameraRays wide(ir::Camera{}, 4, 2);
  const Vec3 d(-0.375 * 1.33, -0.25, 1);
  check_vec(wide.ray(0, 1).direction, d / glm::length(d));
}

TEST_CASE("camera: location and vectors are used as given") {
  ir::Camera c;
  c.location = {1, 2, 3};
  c.direction = {0, 0, 2};
  c.up = {0, 3, 0};
  c.right = {4, 0, 0};
  const CameraRays cam(c, 2, 2);
  // Pixel (1, 0): x0 = 1.5/2 - 0.5 = 0.25, y0 = 0.5 - 0.5/2 = 0.25 -> (1, 0.75, 2).
  const Ray r = cam.ray(1, 0);
  check_vec(r.origin, {1, 2, 3});
  check_vec(r.direction, Vec3(1, 0.75, 2) / std::sqrt(1 + 0.5625 + 4));
}

TEST_CASE("camera_problem: a camera no picture can come of, and an ordinary one") {
  ir::Camera c;
  CHECK(camera_problem(c) == "");
  c.location = {0, 0, 1e308};
  CHECK(camera_problem(c) == "");  // far out, but with a direction
  c.direction = Vec3(0.0);         // as lower/ resolves look_at 0 from there
  CHECK(camera_problem(c).find("has no direction") != std::string::npos);
  c = ir::Camera{};
  c.location.x = std::nan("");
  CHECK(camera_problem(c).find("location is not finite") != std::string::npos);
  c = ir::Camera{};
  c.right.y = std::numeric_limits<double>::infinity();
  CHECK(camera_problem(c).find("vectors are not finite") != std::string::npos);
}

TEST_CASE("POV-Ray's other projections: panoramic, cylinder 3, fisheye, by hand") {
  ir::Camera c;
  c.projection = ir::Projection::Panoramic;
  // 4 x 2, pixel (0, 0): u = 0.125, so the angle is (1 - 0.125) pi = 157.5 degrees; v = 0.75, so
  // up's factor is tan(pi/2 (2 * 0.25)) = 1: cos(157.5) 1.33 x + y + sin(157.5) z.
  const Vec3 p(-0.9238795325 * 1.33, 1, 0.3826834324);
  check_vec(CameraRays(c, 4, 2).ray(0, 0).direction, p / glm::length(p));
  c.projection = ir::Projection::Cylinder3;
  c.angle = 90;
  // 2 x 2, pixel (1, 1): x0 = 0.25 turns by 0.25 * 90 = 22.5 degrees about up; y0 = -0.25 moves
  // the origin down by a quarter of up.
  const Ray r = CameraRays(c, 2, 2).ray(1, 1);
  check_vec(r.origin, {0, -0.25, 0});
  check_vec(r.direction, {0.3826834324, 0, 0.9238795325});
  c.projection = ir::Projection::Fisheye;
  c.angle = 180;
  c.right = {1, 0, 0};
  check_vec(CameraRays(c, 3, 3).ray(1, 1).direction, {0, 0, 1});
  // Pixel (0, 1) of 3 x 3: x = -2/3, radius 2/3, 60 degrees off the axis towards -right.
  check_vec(CameraRays(c, 3, 3).ray(0, 1).direction, {-std::sqrt(3.0) / 2, 0, 0.5});
  // Outside the circle (right 2: x = -1.5 at pixel (0, 0) of 4 x 2): no ray, direction 0.
  c.right = {2, 0, 0};
  check_vec(CameraRays(c, 4, 2).ray(0, 0).direction, {0, 0, 0});
}
