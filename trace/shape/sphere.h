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

inline bool intersect(const SphereShape& s, const Vec3& o, const Vec3& d, double tmin, double tmax,
                      ShapeHit& hit) {
  const Vec3 oc = s.center - o;
  const double a = glm::dot(d, d);
  const double b = glm::dot(oc, d);  // a * (distance to the closest approach)
  const double oc2 = glm::dot(oc, oc);
  const double r2 = s.radius * s.radius;
  if (oc2 >= r2 && b < 0) return false;  // outside and moving away
  // disc / a is the squared half chord; a grazing ray (half chord ~ 0) misses, as in POV-Ray.
  const double disc = b * b - a * (oc2 - r2);
  if (disc <= kEpsilon * a) return false;
  const double root = std::sqrt(disc);
  const double t1 = (b - root) / a;
  if (t1 > tmin && t1 < tmax) {
    hit.t = t1;
    return true;
  }
  const double t2 = (b + root) / a;
  if (t2 > tmin && t2 < tmax) {
    hit.t = t2;
    return true;
  }
  return false;
}

inline Vec3 normal(const SphereShape& s, const Vec3& p, const ShapeHit&) { return (p - s.center) / s.radius; }

inline bool inside(const SphereShape& s, const Vec3& p) {
  const Vec3 v = p - s.center;
  return glm::dot(v, v) < s.radius * s.radius;
}

}  // namespace povc::trace
