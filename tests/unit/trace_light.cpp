// POV-Ray 3.7's light sources (trace/light.h): rays to spot, parallel and cylinder lights, their
// attenuation and area-light sample points, each expected value worked out by hand from POV-Ray's
// formulas (docs/SEMANTICS.md, Lights).
#include <cmath>

#include "tests/unit/trace_test_util.h"
#include "trace/camera.h"
#include "trace/light.h"

using namespace povc;
using namespace povc::trace;
using namespace povc::trace::test;

namespace {

constexpr double kDeg = 3.1415926535897932384626 / 180.0;

ir::Light spot_down() {  // at 5 on y, pointing down y, POV-Ray's defaults: radius 30, falloff 45
  ir::Light l;
  l.position = {0, 5, 0};
  l.kind = ir::LightKind::Spot;
  l.point_at = {0, 0, 0};
  l.direction = {0, -1, 0};
  l.radius = std::cos(30 * kDeg);
  l.falloff = std::cos(45 * kDeg);
  return l;
}

// The point at `angle` degrees off the spotlight's axis, 2 units from the light.
Vec3 off_axis(double angle) { return {2 * std::sin(angle * kDeg), 5 - 2 * std::cos(angle * kDeg), 0}; }

double attenuation_at(const ir::Light& l, const Vec3& p) { return light_attenuation(l, p, light_ray(l, p)); }

}  // namespace

TEST_CASE("cubic_spline: 0 below, 1 above, 3t^2 - 2t^3 between") {
  CHECK(cubic_spline(1, 2, 0.5) == 0);
  CHECK(cubic_spline(1, 2, 2) == 1);
  CHECK(cubic_spline(0, 1, 0.5) == doctest::Approx(0.5));
  CHECK(cubic_spline(0, 4, 1) == doctest::Approx(3.0 / 16 - 2.0 / 64));  // t = 1/4
}

TEST_CASE("spotlight: full inside the radius, a cubic between radius and falloff, none outside") {
  const ir::Light l = spot_down();
  CHECK(attenuation_at(l, off_axis(0)) == doctest::Approx(1.0));
  CHECK(attenuation_at(l, off_axis(20)) == doctest::Approx(1.0));
  // 40 degrees: t = (cos 40 - cos 45) / (cos 30 - cos 45) = 0.370866, (3 - 2t) t^2 = 0.310607.
  CHECK(attenuation_at(l, off_axis(40)) == doctest::Approx(0.310607).epsilon(1e-5));
  CHECK(attenuation_at(l, off_axis(50)) == 0);
  CHECK(attenuation_at(l, {0, 6, 0}) == 0);  // behind the light
}

TEST_CASE("spotlight: tightness raises the cosine to its power") {
  ir::Light l = spot_down();
  l.tightness = 10;
  CHECK(attenuation_at(l, off_axis(20)) == doctest::Approx(0.536856).epsilon(1e-5));  // cos(20)^10
}

TEST_CASE("fade_distance and fade_power: 2 / (1 + (d / fade_distance)^fade_power)") {
  ir::Light l;
  l.position = {0, 6, 0};
  l.fade_distance = 2;
  l.fade_power = 1;
  CHECK(attenuation_at(l, {0, 0, 0}) == doctest::Approx(0.5));  // 2 / (1 + 3)
  l.fade_power = 2;
  l.position = {0, 4, 0};
  CHECK(attenuation_at(l, {0, 0, 0}) == doctest::Approx(0.4));  // 2 / (1 + 2^2)
  CHECK(attenuation_at(l, {0, 2, 0}) == doctest::Approx(1.0));  // at fade_distance: 2 / (1 + 1)
  l.fade_power = 0;                                             // no power: no fading
  CHECK(attenuation_at(l, {0, 0, 0}) == 1);
}

TEST_CASE("parallel light: every ray along -direction, the distance to the light's plane") {
  ir::Light l;
  l.position = {0, 10, 0};
  l.parallel = true;
  l.point_at = {3, 0, 0};
  l.direction = glm::normalize(Vec3(3, -10, 0));
  const LightRay r = light_ray(l, {5, 0, 3});
  check_vec(r.dir, -l.direction);
  // (c - p) . -direction = (-5, 10, -3) . (-3, 10, 0) / sqrt(109) = 115 / sqrt(109).
  CHECK(r.depth == doctest::Approx(115 / std::sqrt(109.0)));
  l.fade_distance = r.depth;
  l.fade_power = 3;
  CHECK(light_attenuation(l, {5, 0, 3}, r) == doctest::Approx(1.0));
}

TEST_CASE("cylinder light: full inside the radius, a cubic out to falloff, none outside or behind") {
  ir::Light l;
  l.position = {0, 5, 0};
  l.kind = ir::LightKind::Cylinder;
  l.parallel = true;
  l.point_at = {0, 0, 0};
  l.direction = {0, -1, 0};
  l.radius = 0.75;
  l.falloff = 1;
  CHECK(attenuation_at(l, {0.5, 0, 0}) == doctest::Approx(1.0));
  // 0.9 from the axis: dist = 1 - 0.9 = 0.1, t = 0.1 / (1 - 0.75) = 0.4, (3 - 0.8) 0.16 = 0.352.
  CHECK(attenuation_at(l, {0.9, 0, 0}) == doctest::Approx(0.352));
  CHECK(attenuation_at(l, {1.1, 0, 0}) == 0);
  CHECK(attenuation_at(l, {0, 6, 0}) == 0);
  const LightRay r = light_ray(l, {0.5, 1, 0});
  check_vec(r.dir, {0, 1, 0});
  CHECK(r.depth == doctest::Approx(4.0));
}

TEST_CASE("area light samples: a grid from -axis/2 to +axis/2; circular squeezes it into a disc") {
  ir::Light l;
  l.area = true;
  l.size1 = 5;
  l.size2 = 3;
  const Vec3 a1(2, 0, 0), a2(0, 0, 4);
  check_vec(area_offset(l, a1, a2, 0, 0), {-1, 0, -2});
  check_vec(area_offset(l, a1, a2, 4, 2), {1, 0, 2});
  check_vec(area_offset(l, a1, a2, 1, 1), {-0.5, 0, 0});
  l.size2 = 1;  // one point along an axis: on the centre line
  check_vec(area_offset(l, a1, a2, 3, 0), {0.5, 0, 0});
  l.circular = true;
  l.size1 = l.size2 = 3;
  // Corner (0, 0): u = v = -0.499, scaled by max(|u|, |v|) / |(u, v)| = 1 / sqrt 2.
  check_vec(area_offset(l, a1, a2, 0, 0), {-0.499 / std::sqrt(2.0) * 2, 0, -0.499 / std::sqrt(2.0) * 4});
}

TEST_CASE("orthographic camera: parallel rays from the plane through the location") {
  ir::Camera c;
  c.projection = ir::Projection::Orthographic;
  const CameraRays cam(c, 5, 5);
  // Pixel (0, 0): x0 = -0.4, y0 = 0.4: origin -0.4 (1.33, 0, 0) + 0.4 (0, 1, 0).
  check_vec(cam.ray(0, 0).origin, {-0.532, 0.4, 0});
  check_vec(cam.ray(0, 0).direction, {0, 0, 1});
  check_vec(cam.ray(4, 2).origin, {0.532, 0, 0});
  c.direction = {0, 0, 3};
  c.location = {1, 2, 3};
  check_vec(CameraRays(c, 5, 5).ray(2, 2).origin, {1, 2, 3});
  check_vec(CameraRays(c, 5, 5).ray(2, 2).direction, {0, 0, 1});
}
