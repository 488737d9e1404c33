// Cylinders and cones are intersected in a canonical space where their axis is z from 0 to 1 and
// their radius is 1 (POV-Ray's Compute_Coordinate_Transform). This builds the map from that space
// to the object's own space.
#pragma once

#include <cmath>

#include "trace/affine.h"

namespace povc::trace {

// origin + z * length * axis is the axis; x and y are scaled by radius. axis must be unit length.
inline Affine axis_frame(const Vec3& origin, const Vec3& axis, double radius, double length) {
  // Any unit u, v perpendicular to the axis will do: the shapes are round.
  const Vec3 helper = std::abs(axis.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 u = glm::normalize(glm::cross(axis, helper));
  const Vec3 v = glm::cross(axis, u);
  return {Mat3(u * radius, v * radius, axis * length), origin};
}

}  // namespace povc::trace
