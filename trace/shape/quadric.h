// Quadric: A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J = 0, inside where the
// polynomial is <= 0, normal along its gradient. POV-Ray's Intersect_Quadric.
#pragma once

#include <cmath>
#include <utility>

#include "trace/ir.h"
#include "trace/ray.h"
#include "trace/shape/shape_hit.h"

namespace povc::trace {

using QuadricShape = ir::Quadric;

inline double evaluate(const QuadricShape& q, const Vec3& p) {
  return p.x * (q.a * p.x + q.d * p.y + q.e * p.z + q.g) + p.y * (q.b * p.y + q.f * p.z + q.h) +
         p.z * (q.c * p.z + q.i) + q.j;
}

inline bool intersect(const QuadricShape& q, const Vec3& o, const Vec3& d, double tmin, double tmax,
                      ShapeHit& hit) {
  // The polynomial along the ray is a t^2 + 2 b t + c.
  const double a =
      d.x * (q.a * d.x + q.d * d.y + q.e * d.z) + d.y * (q.b * d.y + q.f * d.z) + d.z * q.c * d.z;
  const double b = d.x * (q.a * o.x + 0.5 * (q.d * o.y + q.e * o.z + q.g)) +
                   d.y * (q.b * o.y + 0.5 * (q.d * o.x + q.f * o.z + q.h)) +
                   d.z * (q.c * o.z + 0.5 * (q.e * o.x + q.f * o.y + q.i));
  const double c = evaluate(q, o);
  double t1, t2;
  if (a != 0.0) {
    double disc = b * b - a * c;
    if (disc <= 0.0) return false;
    disc = std::sqrt(disc);
    t1 = (-b + disc) / a;
    t2 = (-b - disc) / a;
    if (t2 < t1) std::swap(t1, t2);
  } else {
    if (b == 0.0) return false;
    t1 = t2 = -0.5 * c / b;
  }
  for (double t : {t1, t2}) {
    if (t > tmin && t < tmax && t < kMaxDistance) {
      hit.t = t;
      return true;
    }
  }
  return false;
}

inline Vec3 normal(const QuadricShape& q, const Vec3& p, const ShapeHit&) {
  const Vec3 g(2.0 * q.a * p.x + q.d * p.y + q.e * p.z + q.g, q.d * p.x + 2.0 * q.b * p.y + q.f * p.z + q.h,
               q.e * p.x + q.f * p.y + 2.0 * q.c * p.z + q.i);
  // Where the gradient vanishes the normal is undefined; POV-Ray picks +x.
  return (g.x == 0 && g.y == 0 && g.z == 0) ? Vec3(1, 0, 0) : g;
}

inline bool inside(const QuadricShape& q, const Vec3& p) { return evaluate(q, p) <= 0.0; }

}  // namespace povc::trace
