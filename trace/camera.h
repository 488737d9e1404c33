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
    if (camera_.projection == ir::Projection::Orthographic)
      return {camera_.location + x0 * camera_.right + y0 * camera_.up, glm::normalize(camera_.direction)};
    return {camera_.location, glm::normalize(camera_.direction + x0 * camera_.right + y0 * camera_.up)};
  }
  // The ray through image point (px, py), in pixels from the top left corner: (i + 0.5, j + 0.5)
  // gives ray(i, j) exactly. Antialiasing's samples.
  Ray ray_at(double px, double py) const {
    const double x0 = px / width_ - 0.5;
    const double y0 = ((height_ - 1.0) - (py - 1.0)) / height_ - 0.5;
    if (camera_.projection == ir::Projection::Orthographic)
      return {camera_.location + x0 * camera_.right + y0 * camera_.up, glm::normalize(camera_.direction)};
    return {camera_.location, glm::normalize(camera_.direction + x0 * camera_.right + y0 * camera_.up)};
  }

 private:
  ir::Camera camera_;
  double width_, height_;
};

}  // namespace povc::trace
