// The refracted direction (Heckbert's method, POV-Ray's TraceRefractionRay).
#pragma once

#include <cmath>

#include "trace/affine.h"

namespace povc::trace {

// d: unit direction; n: unit normal facing d (n . d <= 0); eta = ior_from / ior_to.
// Returns false on total internal reflection; else out = eta d + (eta c - sqrt(k)) n with
// c = -d . n and k = 1 + eta^2 (c^2 - 1), a unit vector.
//
// An eta so large that this cannot be computed (eta^2 overflows from about 1.3e154, and from
// 2^53 eta c - 1 rounds to eta c: the result is NaN, or not unit) counts as total internal
// reflection, which it is at every angle but exactly normal incidence.
inline bool refract(const Vec3& d, const Vec3& n, double eta, Vec3& out) {
  const double c = -glm::dot(d, n);
  const double k = 1.0 + eta * eta * (c * c - 1.0);
  if (!(k >= 0.0)) return false;
  out = eta * d + (eta * c - std::sqrt(k)) * n;
  return std::abs(glm::dot(out, out) - 1.0) < 1e-6;
}

}  // namespace povc::trace
