// disc { center, normal, radius [, hole_radius] }: a flat ring, one-sided for inside tests (the
// side opposite the normal is inside, as for a plane).
#pragma once

#include "trace/ir.h"
#include "trace/ray.h"

namespace povc::trace {

// `normal` is unit length; 0 <= hole < radius.
ir::ModelRef make_disc(const Vec3& center, const Vec3& normal, double radius, double hole);

}  // namespace povc::trace
