// An affine map x -> m x + t, the part of a 4x4 transform the tracer needs. Applying it is cheaper
// than a 4x4 product, and points and directions are told apart by name rather than by w.
#pragma once

#include <glm/glm.hpp>

#include "trace/ir.h"

namespace povc::trace {

using Vec3 = ir::Vec3;
using Mat3 = glm::dmat3;

struct Affine {
  Mat3 m{1.0};
  Vec3 t{0.0};

  Vec3 point(const Vec3& p) const { return m * p + t; }
  Vec3 vector(const Vec3& v) const { return m * v; }

  // The upper 3x4 of a column-major GLM matrix.
  static Affine from(const ir::Mat4& a) { return {Mat3(a), Vec3(a[3])}; }
};

// (a after b): first b, then a.
inline Affine compose(const Affine& a, const Affine& b) { return {a.m * b.m, a.m * b.t + a.t}; }

inline Affine inverse(const Affine& a) {
  Mat3 inv = glm::inverse(a.m);
  return {inv, -(inv * a.t)};
}

}  // namespace povc::trace
