// A ray: origin + t * direction. World rays carry a unit direction, so t is a distance.
#pragma once

#include "trace/affine.h"

namespace povc::trace {

struct Ray {
  Vec3 origin{0.0};
  Vec3 direction{0.0, 0.0, 1.0};

  Vec3 at(double t) const { return origin + t * direction; }
};

// Distances a hit must lie between (docs/SEMANTICS.md, Surfaces and Shadows; POV-Ray's MIN_ISECT_DEPTH,
// SHADOW_TOLERANCE and MAX_DISTANCE).
inline constexpr double kMinHitDistance = 1e-4;
inline constexpr double kShadowTolerance = 1e-3;
inline constexpr double kMaxDistance = 1e7;
// POV-Ray's EPSILON: the "is it zero" threshold of dot products and colours.
inline constexpr double kEpsilon = 1e-10;

}  // namespace povc::trace
