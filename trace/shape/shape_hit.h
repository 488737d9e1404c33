// What a shape's intersection routine reports: the distance along the ray and, for shapes made
// of several surfaces, which one was hit, so the normal can be found afterwards without searching.
//
// Every routine takes the ray in the shape's own space, direction not normalised, so the
// parameter t is the world distance of the (unit-direction) world ray; it returns the nearest
// crossing with tmin < t < tmax.
#pragma once

#include <cstdint>

namespace povc::trace {

struct ShapeHit {
  double t = 0;
  int part = 0;       // box: side 0..5 (axis = part / 2); cylinder, cone: kBase, kCap or kSide
  uint32_t leaf = 0;  // a CSG node's: which of World's primitives (a child's, at any depth) was hit
};

// Convex shapes whose routine finds every crossing at once (sphere, box) list them, nearest
// first, through crossings(shape, o, d, out) -> count; a walk that meets the same object more
// than once (a shadow ray through glass) then intersects it once. Their intersect() is the
// first listed crossing within (tmin, tmax), so both give the same distances, bit for bit.
inline constexpr int kMaxListedCrossings = 2;

inline bool first_within(const ShapeHit* crossings, int count, double tmin, double tmax, ShapeHit& hit) {
  for (int k = 0; k < count; ++k)
    if (crossings[k].t > tmin && crossings[k].t < tmax) {
      hit = crossings[k];
      return true;
    }
  return false;
}

}  // namespace povc::trace
