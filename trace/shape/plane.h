// Plane: normal . P = distance, inside on the side opposite the normal. Kept in world space (its
// transform is folded in when the scene is prepared), as POV-Ray does.
#pragma once

#include <cmath>

#include "trace/ray.h"
#include "trace/shape/shape_hit.h"

namespace povc::trace {

struct PlaneShape {
  Vec3 normal{0.0, 1.0, 0.0};  // unit
  double distance = 0;
};

inline bool intersect(const PlaneShape& p, const Vec3& o, const Vec3& d, double tmin, double tmax,
                      ShapeHit& hit) {
  const double n_dot_d = glm::dot(p.normal, d);
  if (std::abs(n_dot_d) < kEpsilon) return false;  // parallel
  const double t = (p.distance - glm::dot(p.normal, o)) / n_dot_d;
  if (!(t > tmin && t < tmax)) return false;
  hit.t = t;
  return true;
}

inline Vec3 normal(const PlaneShape& p, const Vec3&, const ShapeHit&) { return p.normal; }

inline bool inside(const PlaneShape& p, const Vec3& q) {
  return glm::dot(p.normal, q) - p.distance < kEpsilon;
}

}  // namespace povc::trace
