// What a shape's intersection routine reports: the distance along the ray and, for shapes made
// of several surfaces, which one was hit, so the normal can be found afterwards without searching.
//
// Every routine takes the ray in the shape's own space, direction not normalised, so the
// parameter t is the world distance of the (unit-direction) world ray; it returns the nearest
// crossing with tmin < t < tmax.
#pragma once

namespace povc::trace {

struct ShapeHit {
  double t = 0;
  int part = 0;  // box: side 0..5 (axis = part / 2); cylinder, cone: kBase, kCap or kSide
};

}  // namespace povc::trace
