// Cylinder, in canonical space: x^2 + y^2 = 1 for 0 <= z <= 1, with caps at z = 0 (base) and
// z = 1 (cap) unless open. POV-Ray's Cone::Intersect with CYLINDER_FLAG.
#pragma once

#include <cmath>

#include "trace/ray.h"
#include "trace/shape/axis_frame.h"
#include "trace/shape/shape_hit.h"

namespace povc::trace {

// Parts of a cylinder or cone (ShapeHit::part).
inline constexpr int kBase = 1, kCap = 2, kSide = 3;
// POV-Ray's Cone_Tolerance, in canonical units along a unit direction.
inline constexpr double kConeTolerance = 1e-9;

struct CylinderShape {
  bool closed = true;
};

// Canonical space -> object space; false when base and cap coincide (POV-Ray: degenerate).
inline bool cylinder_frame(const Vec3& base, const Vec3& cap, double radius, Affine& to_object) {
  const Vec3 axis = cap - base;
  const double length = glm::length(axis);
  if (length < kEpsilon) return false;
  to_object = axis_frame(base, axis / length, radius, length);
  return true;
}

// Keeps the nearest of several candidate crossings. The candidates are in canonical units along
// a unit direction (POV-Ray's tolerances are stated so); len converts them to world distance.
struct NearestCrossing {
  double len, tmin, best;
  int part = 0;
  bool found = false;
  void offer(double u, int p) {
    if (!(u > kConeTolerance && u < kMaxDistance)) return;
    const double t = u / len;
    if (t > tmin && t < best) {
      best = t;
      part = p;
      found = true;
    }
  }
};

// The end caps of a canonical cylinder or cone: discs at z = 1 (radius 1) and z = z_base.
inline void offer_caps(NearestCrossing& n, const Vec3& o, const Vec3& d, double z_base, double base_r2) {
  if (std::abs(d.z) <= kEpsilon) return;
  double u = (1.0 - o.z) / d.z;
  double x = o.x + u * d.x, y = o.y + u * d.y;
  if (x * x + y * y <= 1.0) n.offer(u, kCap);
  u = (z_base - o.z) / d.z;
  x = o.x + u * d.x;
  y = o.y + u * d.y;
  if (x * x + y * y <= base_r2) n.offer(u, kBase);
}

inline bool intersect(const CylinderShape& c, const Vec3& o, const Vec3& d_in, double tmin, double tmax,
                      ShapeHit& hit) {
  // POV-Ray normalises the direction in canonical space; its thresholds assume a unit vector.
  const double len = glm::length(d_in);
  const Vec3 d = d_in / len;
  NearestCrossing n{len, tmin, tmax};
  const double a = d.x * d.x + d.y * d.y;
  if (a > kEpsilon) {
    const double b = o.x * d.x + o.y * d.y;
    const double cc = o.x * o.x + o.y * o.y - 1.0;
    double disc = b * b - a * cc;
    if (disc >= 0) {
      disc = std::sqrt(disc);
      for (double u : {(-b + disc) / a, (-b - disc) / a}) {
        const double z = o.z + u * d.z;
        if (z >= 0.0 && z <= 1.0) n.offer(u, kSide);
      }
    }
  }
  if (c.closed) offer_caps(n, o, d, 0.0, 1.0);
  if (!n.found) return false;
  hit = {n.best, n.part};
  return true;
}

inline Vec3 normal(const CylinderShape&, const Vec3& p, const ShapeHit& hit) {
  switch (hit.part) {
    case kBase: return {0, 0, -1};
    case kCap: return {0, 0, 1};
    default: return {p.x, p.y, 0};
  }
}

inline bool inside(const CylinderShape& c, const Vec3& p) {
  // An open cylinder counts its rim as inside, a closed one does not (POV-Ray's Inside_Cone).
  const double offset = c.closed ? -kEpsilon : kEpsilon;
  return !(p.x * p.x + p.y * p.y > 1.0 + offset || p.z < -offset || p.z > 1.0 + offset);
}

}  // namespace povc::trace
