// Cone, in canonical space: x^2 + y^2 = z^2 for dist <= z <= 1, the apex at the origin, the wide
// end (the "cap", radius 1) at z = 1 and the narrow end ("base", radius dist) at z = dist.
// POV-Ray's Cone::Intersect and Compute_Cone_Data.
#pragma once

#include <cmath>
#include <utility>

#include "trace/shape/cylinder.h"

namespace povc::trace {

struct ConeShape {
  double dist = 0;  // canonical z of the narrow end
  bool closed = true;
};

enum class ConeForm { Cone, Cylinder, Degenerate };

// Canonical space -> object space. Equal (or nearly equal) radii make a cylinder, whose frame is
// then that of cylinder_frame().
inline ConeForm cone_frame(Vec3 base, double base_radius, Vec3 cap, double cap_radius, Affine& to_object,
                           double& dist) {
  Vec3 axis = cap - base;
  const double length = glm::length(axis);
  if (length < kEpsilon) return ConeForm::Degenerate;
  axis /= length;
  if (std::abs(cap_radius - base_radius) < kEpsilon) {
    to_object = axis_frame(base, axis, cap_radius, length);
    return ConeForm::Cylinder;
  }
  if (cap_radius < base_radius) {  // the wide end goes to z = 1
    std::swap(base, cap);
    std::swap(base_radius, cap_radius);
    axis = -axis;
  }
  const double apex_offset = base_radius * length / (cap_radius - base_radius);
  const double total = apex_offset + length;
  if ((cap_radius - base_radius) * length / total < kEpsilon) {
    to_object = axis_frame(base, axis, cap_radius, length);
    return ConeForm::Cylinder;
  }
  dist = apex_offset / total;
  to_object = axis_frame(base - axis * apex_offset, axis, cap_radius, total);
  return ConeForm::Cone;
}

inline bool intersect(const ConeShape& c, const Vec3& o, const Vec3& d_in, double tmin, double tmax,
                      ShapeHit& hit) {
  const double len = glm::length(d_in);
  const Vec3 d = d_in / len;
  NearestCrossing n{len, tmin, tmax};
  const double a = d.x * d.x + d.y * d.y - d.z * d.z;
  const double b = d.x * o.x + d.y * o.y - d.z * o.z;
  const double cc = o.x * o.x + o.y * o.y - o.z * o.z;
  auto offer_side = [&](double u) {
    const double z = o.z + u * d.z;
    if (z >= c.dist && z <= 1.0) n.offer(u, kSide);
  };
  if (std::abs(a) < kEpsilon) {
    if (std::abs(b) > kEpsilon) offer_side(-0.5 * cc / b);  // parallel to the surface: one crossing
  } else {
    double disc = b * b - a * cc;
    if (disc >= 0) {
      disc = std::sqrt(disc);
      offer_side((-b - disc) / a);
      offer_side((-b + disc) / a);
    }
  }
  if (c.closed) offer_caps(n, o, d, c.dist, c.dist * c.dist);
  if (!n.found) return false;
  hit = {n.best, n.part};
  return true;
}

inline Vec3 normal(const ConeShape&, const Vec3& p, const ShapeHit& hit) {
  switch (hit.part) {
    case kBase: return {0, 0, -1};
    case kCap: return {0, 0, 1};
    default: return {p.x, p.y, -p.z};
  }
}

inline bool inside(const ConeShape& c, const Vec3& p) {
  const double offset = c.closed ? -kEpsilon : kEpsilon;
  return !(p.x * p.x + p.y * p.y > p.z * p.z + offset || p.z < c.dist - offset || p.z > 1.0 + offset);
}

}  // namespace povc::trace
