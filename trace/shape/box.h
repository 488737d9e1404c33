// Axis-aligned box [lo, hi] in its own space. POV-Ray's Intersect_Box: slabs clipped from t = 0,
// so a ray starting inside reports only its exit.
#pragma once

#include <utility>

#include "trace/ray.h"
#include "trace/shape/shape_hit.h"

namespace povc::trace {

struct BoxShape {
  Vec3 lo{0.0};
  Vec3 hi{1.0};
};

// Where the ray enters and leaves, each with its side; a ray from inside "enters" at t = 0.
inline int crossings(const BoxShape& b, const Vec3& o, const Vec3& d, ShapeHit out[kMaxListedCrossings]) {
  double near = 0, far = 2e10;  // POV-Ray: tmin = 0, tmax = BOUND_HUGE
  int near_side = 0, far_side = 0;
  for (int axis = 0; axis < 3; ++axis) {
    if (d[axis] >= -kEpsilon && d[axis] <= kEpsilon) {
      if (o[axis] < b.lo[axis] || o[axis] > b.hi[axis]) return 0;  // parallel and outside
      continue;
    }
    // Where the ray enters and leaves this slab, and through which side.
    double t_enter = (b.lo[axis] - o[axis]) / d[axis];
    double t_leave = (b.hi[axis] - o[axis]) / d[axis];
    int enter_side = 2 * axis, leave_side = 2 * axis + 1;
    if (d[axis] < 0) {
      std::swap(t_enter, t_leave);
      std::swap(enter_side, leave_side);
    }
    if (t_leave < near) return 0;
    if (t_leave <= far) {
      far = t_leave;
      far_side = leave_side;
    }
    if (t_enter >= near) {
      if (t_enter > far) return 0;
      near = t_enter;
      near_side = enter_side;
    }
  }
  out[0] = {near, near_side};
  out[1] = {far, far_side};
  return 2;
}

inline bool intersect(const BoxShape& b, const Vec3& o, const Vec3& d, double tmin, double tmax,
                      ShapeHit& hit) {
  ShapeHit c[kMaxListedCrossings];
  return first_within(c, crossings(b, o, d, c), tmin, tmax, hit);
}

inline Vec3 normal(const BoxShape&, const Vec3&, const ShapeHit& hit) {
  Vec3 n(0.0);
  n[hit.part / 2] = (hit.part % 2) ? 1.0 : -1.0;
  return n;
}

inline bool inside(const BoxShape& b, const Vec3& p) {
  for (int axis = 0; axis < 3; ++axis)
    if (p[axis] < b.lo[axis] - kEpsilon || p[axis] > b.hi[axis] + kEpsilon) return false;
  return true;
}

}  // namespace povc::trace
