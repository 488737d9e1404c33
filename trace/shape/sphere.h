// Sphere: |P - center| = radius. POV-Ray's Intersect_Sphere, written for an unnormalised direction.
#pragma once

#include <cmath>

#include "trace/ray.h"
#include "trace/shape/shape_hit.h"

namespace povc::trace {

struct SphereShape {
  Vec3 center{0.0};
  double radius = 1;
};

// Both crossings (entry first), or none.
inline int crossings(const SphereShape& s, const Vec3& o, const Vec3& d, ShapeHit out[kMaxListedCrossings]) {
  const Vec3 oc = s.center - o;
  const double a = glm::dot(d, d);
  const double b = glm::dot(oc, d);  // a * (distance to the closest approach)
  const double oc2 = glm::dot(oc, oc);
  const double r2 = s.radius * s.radius;
  if (oc2 >= r2 && b < 0) return 0;  // outside and moving away
  // disc / a is the squared half chord; a grazing ray (half chord ~ 0) misses, as in POV-Ray.
  const double disc = b * b - a * (oc2 - r2);
  if (disc <= kEpsilon * a) return 0;
  const double root = std::sqrt(disc);
  out[0] = {(b - root) / a, 0};
  out[1] = {(b + root) / a, 0};
  return 2;
}

inline bool intersect(const SphereShape& s, const Vec3& o, const Vec3& d, double tmin, double tmax,
                      ShapeHit& hit) {
  ShapeHit c[kMaxListedCrossings];
  return first_within(c, crossings(s, o, d, c), tmin, tmax, hit);
}

inline Vec3 normal(const SphereShape& s, const Vec3& p, const ShapeHit&) { return (p - s.center) / s.radius; }

inline bool inside(const SphereShape& s, const Vec3& p) {
  const Vec3 v = p - s.center;
  return glm::dot(v, v) < s.radius * s.radius;
}

}  // namespace povc::trace
