#include "lower/camera.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "lower/transform.h"

namespace povc::lower {

namespace {

constexpr double kPi = 3.1415926535897932384626;
constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

bool is_zero(const Vec3& v) { return v.x == 0 && v.y == 0 && v.z == 0; }

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

std::optional<ir::Camera> resolve_camera(const CameraSpec& spec, Diagnostics& diags) {
  ir::Camera cam;  // location 0, direction z, up y, right 1.33 x
  Vec3 sky(0, 1, 0);
  bool ok = true;
  // A vector past the square root of the largest double overflows the camera's own arithmetic.
  for (const auto* item :
       {&spec.location, &spec.look_at, &spec.up, &spec.right, &spec.direction, &spec.sky}) {
    if (!*item) continue;
    const Vec3& v = (*item)->value;
    const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (!(m <= kLargestTraced)) {
      diags.error((*item)->range, fmt::format("this camera vector has a component of {:g}, beyond the {:g} "
                                              "povc can trace",
                                              m, kLargestTraced));
      ok = false;
    }
  }
  if (!ok) return std::nullopt;

  if (spec.right) {
    cam.right = spec.right->value;
    if (is_zero(cam.right)) {
      diags.error(spec.right->range, "the right vector of a camera must not be zero");
      ok = false;
    }
  }
  if (spec.direction) {
    cam.direction = spec.direction->value;
    if (is_zero(cam.direction)) {
      diags.error(spec.direction->range, "the direction of a camera must not be zero");
      ok = false;
    }
  }
  const bool ortho = spec.projection == ir::Projection::Orthographic;
  cam.projection = spec.projection;
  const bool sizes_view = ortho || spec.projection == ir::Projection::Perspective;
  if (spec.angle && !sizes_view) {
    // The other cameras keep the angle as their field of view (POV-Ray: 90 unless given).
    const double a = spec.angle->value;
    if (!(a >= 0) || !std::isfinite(a)) {
      diags.error(spec.angle->range, fmt::format("the angle of a camera must not be negative, not {}", a));
      ok = false;
    }
    cam.angle = a;
    if (spec.projection == ir::Projection::Spherical) {
      cam.h_angle = a;
      cam.v_angle = spec.v_angle.value_or(a / 2);
      if (!(cam.v_angle >= 0) || !std::isfinite(cam.v_angle)) {
        diags.error(spec.angle->range, "the vertical angle of a spherical camera must not be negative");
        ok = false;
      }
    }
  }
  if (spec.angle && ok && sizes_view && !(ortho && spec.angle->value == 0)) {
    const double a = spec.angle->value;
    if (!(a > 0 && a < 180)) {
      diags.error(
          spec.angle->range,
          fmt::format("the angle of a camera must be greater than 0 and less than 180 degrees, not {}", a));
      ok = false;
    } else {
      cam.direction =
          glm::normalize(cam.direction) * glm::length(cam.right) / (2 * std::tan(a * kPi / 360.0));
    }
  }
  if (spec.up) {
    cam.up = spec.up->value;
    if (is_zero(cam.up)) {
      diags.error(spec.up->range, "the up vector of a camera must not be zero");
      ok = false;
    }
  }
  if (spec.sky) sky = spec.sky->value;
  if (spec.location) cam.location = spec.location->value;
  if (spec.look_at && ok) {
    const double direction_length = glm::length(cam.direction);
    const double up_length = glm::length(cam.up);
    const double right_length = glm::length(cam.right);
    const double handedness = glm::dot(glm::cross(cam.up, cam.direction), cam.right);
    Vec3 d = spec.look_at->value - cam.location;
    if (glm::dot(d, d) < kEpsilon) {
      Diagnostic& diag = diags.error(spec.look_at->range, "the look_at point of a camera is at its location");
      if (spec.location) diag.with_note(spec.location->range, "the location is set here");
      diag.with_help("the camera needs a direction to look in: move look_at away from the location");
      return std::nullopt;
    }
    d = glm::normalize(d);
    Vec3 r = glm::cross(sky, d);
    if (std::fabs(r.x) < kEpsilon && std::fabs(r.y) < kEpsilon && std::fabs(r.z) < kEpsilon) {
      Diagnostic& diag = diags.warning(spec.look_at->range,
                                       "the camera looks along its sky vector; the right vector is kept");
      if (spec.sky) diag.with_note(spec.sky->range, "the sky vector is set here");
      diag.with_help("set a sky vector that is not parallel to look_at - location");
      r = cam.right;
    }
    r = glm::normalize(r);
    const Vec3 u = glm::cross(d, r);
    cam.direction = direction_length * d;
    cam.right = (handedness > 0 ? right_length : -right_length) * r;
    cam.up = up_length * u;
  }
  if (!ok) return std::nullopt;
  if (ortho && ((!spec.up && !spec.right) || spec.angle)) {
    // POV-Ray 3.7: without up and right, or with an angle, the view is as wide at the look_at
    // point as the perspective camera's would be.
    const Vec3 look_at = spec.look_at ? spec.look_at->value : Vec3(0, 0, 1);
    const double k1 = glm::length(look_at - cam.location);
    const double k2 = glm::length(cam.direction);
    if (k1 > kEpsilon && k2 > kEpsilon) {
      cam.right *= k1 / k2;
      cam.up *= k1 / k2;
    }
  }
  for (const Xform& x : spec.transforms) {
    cam.location = transform_point(x.to_world, cam.location);
    cam.direction = transform_direction(x.to_world, cam.direction);
    cam.up = transform_direction(x.to_world, cam.up);
    cam.right = transform_direction(x.to_world, cam.right);
  }
  if (!finite(cam.location) || !finite(cam.direction) || !finite(cam.up) || !finite(cam.right)) {
    diags.error(spec.range, "this camera is degenerate: its vectors are not finite");
    return std::nullopt;
  }
  return cam;
}

}  // namespace povc::lower
