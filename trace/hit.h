// The one record that crosses from geometry to shading (docs/DESIGN.md): where, which way the surface
// faces, what was hit and how far along the ray.
#pragma once

#include <cstdint>

#include "trace/affine.h"

namespace povc::trace {

struct Hit {
  Vec3 point{0.0};
  Vec3 normal{0.0, 1.0, 0.0};  // unit, world space, as the shape defines it (not yet facing the ray)
  uint32_t object = 0;         // index into ir::Scene::objects (its pigment and finish)
  uint32_t medium = 0;         // the object whose interior the surface bounds (a CSG node's)
  double distance = 0;         // along the (unit) ray direction
};

}  // namespace povc::trace
