// blob { threshold T components }: the surface where the summed density of the components equals
// the threshold, inside where it is above. A component of radius R and strength S adds
// S (1 - (r/R)^2)^2 within distance R of its centre (a sphere) or of its axis segment (a
// cylinder, with a half sphere at either end), nothing beyond.
#pragma once

#include <vector>

#include "trace/ir.h"
#include "trace/ray.h"

namespace povc::trace {

// A component as written, in blob space after its own transforms (`to_world`, identity unless
// `transformed`).
struct BlobComponent {
  enum class Kind { Sphere, Cylinder };
  Kind kind = Kind::Sphere;
  Vec3 a{0.0}, b{0.0};  // a sphere's centre (a); a cylinder's axis from a to b (|b - a| > 0)
  double radius = 1;    // > 0
  double strength = 1;  // may be negative
  bool transformed = false;
  ir::Mat4 to_world{1.0};
};

// At least one component. `sturm` and `hierarchy` only change how POV-Ray computes the same
// surface; they are kept to be written back.
ir::ModelRef make_blob(double threshold, std::vector<BlobComponent> components, bool sturm = false);

}  // namespace povc::trace
