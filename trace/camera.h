// Camera rays (docs/SEMANTICS.md, Camera): through pixel centres, no aspect correction.
#pragma once

#include "trace/ir.h"
#include "trace/ray.h"

namespace povc::trace {

class CameraRays {
 public:
  CameraRays(const ir::Camera& camera, int width, int height)
      : camera_(camera), width_(width), height_(height) {}

  // Pixel (i, j): i = 0..W-1 left to right, j = 0..H-1 top to bottom.
  Ray ray(int i, int j) const {
    // POV-Ray's own arithmetic (x + 0.5, then (H - 1 - (y - 0.5)) / H), to round as it does.
    const double x0 = (i + 0.5) / width_ - 0.5;
    const double y0 = ((height_ - 1.0) - (j - 0.5)) / height_ - 0.5;
    return {camera_.location, glm::normalize(camera_.direction + x0 * camera_.right + y0 * camera_.up)};
  }

 private:
  ir::Camera camera_;
  double width_, height_;
};

}  // namespace povc::trace
