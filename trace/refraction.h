// The refracted direction (Heckbert's method, POV-Ray's TraceRefractionRay).
#pragma once

#include <cmath>

#include "trace/affine.h"

namespace povc::trace {

// d: unit direction; n: unit normal facing d (n . d <= 0); eta = ior_from / ior_to.
// Returns false on total internal reflection; else out = eta d + (eta c - sqrt(k)) n with
// c = -d . n and k = 1 + eta^2 (c^2 - 1), a unit vector.
inline bool refract(const Vec3& d, const Vec3& n, double eta, Vec3& out) {
  const double c = -glm::dot(d, n);
  const double k = 1.0 + eta * eta * (c * c - 1.0);
  if (k < 0.0) return false;
  out = eta * d + (eta * c - std::sqrt(k)) * n;
  return true;
}

}  // namespace povc::trace
