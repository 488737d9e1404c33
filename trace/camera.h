// Camera rays (docs/SEMANTICS.md, Camera): through pixel centres, no aspect correction; an
// orthographic camera's all parallel, from the plane through its location.
#pragma once

#include <cmath>
#include <string>

#include "trace/ir.h"
#include "trace/ray.h"

namespace povc::trace {

// Why no picture can come of this camera, or an empty string: a vector that is not finite, or
// a direction of zero length (what normalising look_at - location gives when that distance
// overflows a double: a location at 1e308). Every ray would be NaN, or the same.
inline std::string camera_problem(const ir::Camera& c) {
  auto finite = [](const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  if (!finite(c.location)) return "the camera's location is not finite";
  if (!finite(c.direction) || !finite(c.up) || !finite(c.right)) return "the camera's vectors are not finite";
  if (c.direction == Vec3(0.0))
    return "the camera has no direction: the distance from its location to its look_at point overflows a "
           "double (coordinates beyond about 1e154)";
  return {};
}

class CameraRays {
 public:
  CameraRays(const ir::Camera& camera, int width, int height)
      : camera_(camera), width_(width), height_(height) {}

  // Pixel (i, j): i = 0..W-1 left to right, j = 0..H-1 top to bottom.
  Ray ray(int i, int j) const {
    // POV-Ray's own arithmetic (x + 0.5, then (H - 1 - (y - 0.5)) / H), to round as it does.
    const double x0 = (i + 0.5) / width_ - 0.5;
    const double y0 = ((height_ - 1.0) - (j - 0.5)) / height_ - 0.5;
    if (camera_.projection == ir::Projection::Perspective)
      return {camera_.location, glm::normalize(camera_.direction + x0 * camera_.right + y0 * camera_.up)};
    if (camera_.projection == ir::Projection::Orthographic)
      return {camera_.location + x0 * camera_.right + y0 * camera_.up, glm::normalize(camera_.direction)};
    return other(x0, y0);
  }
  // The ray through image point (px, py), in pixels from the top left corner: (i + 0.5, j + 0.5)
  // gives ray(i, j) exactly. Antialiasing's samples. A ray of direction 0 is not traced (black):
  // a point outside a fisheye's or an omnimax's circle.
  Ray ray_at(double px, double py) const {
    const double u = px / width_;
    const double v = ((height_ - 1.0) - (py - 1.0)) / height_;  // 1 at the top
    const double x0 = u - 0.5, y0 = v - 0.5;
    const ir::Camera& c = camera_;
    switch (c.projection) {
      case ir::Projection::Perspective:
        return {c.location, glm::normalize(c.direction + x0 * c.right + y0 * c.up)};
      case ir::Projection::Orthographic:
        return {c.location + x0 * c.right + y0 * c.up, glm::normalize(c.direction)};
      default: return other(x0, y0);
    }
  }

 private:
  // POV-Ray 3.7's other projections (TracePixel::CreateCameraRay), with x0, y0 in [-0.5, 0.5].
  Ray other(double x0, double y0) const {
    const ir::Camera& c = camera_;
    constexpr double kPi = 3.1415926535897932384626;
    const double len_right = glm::length(c.right), len_up = glm::length(c.up);
    const Vec3 r = c.right / len_right, up = c.up / len_up, d = glm::normalize(c.direction);
    const Ray none{c.location, Vec3(0.0)};
    auto out = [&](const Vec3& dir) { return Ray{c.location, glm::normalize(dir)}; };
    switch (c.projection) {
      case ir::Projection::Fisheye:
      case ir::Projection::Omnimax: {
        double x = 2 * x0, y = 2 * y0;
        const double aspect = len_right / len_up;
        if (c.projection == ir::Projection::Fisheye) {  // the circle is right by up
          x *= len_right;
          y *= len_up;
        } else {
          if (aspect > 1.0) {
            if (aspect > 1.283458) {
              x *= aspect / 1.283458;
              y = (y - 1.0) / 1.283458 + 1.0;
            } else {
              y = (y - 1.0) / aspect + 1.0;
            }
          } else {
            y /= aspect;
          }
        }
        const double rad = std::sqrt(x * x + y * y);
        if (rad > 1.0) return none;
        const double phi = rad == 0.0 ? 0.0 : x < 0.0 ? kPi - std::asin(y / rad) : std::asin(y / rad);
        const double theta = c.projection == ir::Projection::Fisheye
                                 ? rad * c.angle * kPi / 360
                                 : 1.411269 * rad - 0.09439 * rad * rad * rad + 0.25674 * std::pow(rad, 5);
        const double cx = std::cos(phi), sx = std::sin(phi), cy = std::cos(theta), sy = std::sin(theta);
        if (c.projection == ir::Projection::Omnimax && sx * sy < std::tan(135.0 * kPi / 180) * cy)
          return none;
        return out(cx * sy * r + sx * sy * up + cy * d);
      }
      case ir::Projection::Panoramic: {
        const double a = (1.0 - (x0 + 0.5)) * kPi;
        const double b = kPi / 2 * (2 * y0);
        const double ty = std::abs(kPi / 2 - std::abs(b)) < 1e-10 ? (b > 0 ? 2e10 : -2e10) : std::tan(b);
        return Ray{c.location, glm::normalize(std::cos(a) * c.right + ty * c.up + std::sin(a) * c.direction)};
      }
      case ir::Projection::UltraWideAngle: {
        const double a = x0 * c.angle * kPi / 180, b = y0 * c.angle * (len_up / len_right) * kPi / 180;
        return out(std::sin(a) * r + std::sin(b) * up + std::cos(a) * std::cos(b) * d);
      }
      case ir::Projection::Cylinder1: {
        const double a = x0 * c.angle * kPi / 180;
        return out(std::sin(a) * r + y0 * len_up * up + std::cos(a) * d);
      }
      case ir::Projection::Cylinder2: {
        const double b = y0 * c.angle * kPi / 180;
        return out(x0 * len_right * r + std::sin(b) * up + std::cos(b) * d);
      }
      case ir::Projection::Cylinder3: {
        const double a = x0 * c.angle * kPi / 180;
        return {c.location + y0 * len_up * up, glm::normalize(std::sin(a) * r + std::cos(a) * d)};
      }
      case ir::Projection::Cylinder4: {
        const double b = y0 * c.angle * kPi / 180;
        return {c.location + x0 * len_right * r, glm::normalize(std::sin(b) * up + std::cos(b) * d)};
      }
      case ir::Projection::Spherical: {
        // Turned by the latitude about right, then by the longitude about up (unnormalised, as
        // POV-Ray leaves them for this camera).
        const Vec3 v1 = rotate(c.direction, glm::normalize(c.right), -y0 * c.v_angle / 360 * 2 * kPi);
        return out(rotate(v1, glm::normalize(c.up), x0 * c.h_angle / 360 * 2 * kPi));
      }
      default: return none;
    }
  }
  // v turned by `angle` radians about the unit axis k (right-handed).
  static Vec3 rotate(const Vec3& v, const Vec3& k, double angle) {
    const double cs = std::cos(angle), sn = std::sin(angle);
    return v * cs + glm::cross(k, v) * sn + k * glm::dot(k, v) * (1 - cs);
  }

  ir::Camera camera_;
  double width_, height_;
};

}  // namespace povc::trace
