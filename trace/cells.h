// POV-Ray 3.7's cell patterns, built on one random point per unit cube: crackle (the distances
// to the nearest points, a Voronoi diagram) and cells (one random value per cube). The points
// come from POV-Ray's own table and hash, so the cells fall where POV-Ray's do.
#pragma once

#include "trace/ir.h"

namespace povc::trace {

// POV-Ray's pattern random table: 32768 numbers in [0, 1), indexed modulo its size.
double pattern_random(size_t index);

// crackle's value at q (pattern space), in [0, 1].
double crackle(const ir::Crackle& c, const ir::Vec3& q, int noise_generator);

// cells' value at q, in [0, 1).
double cells(const ir::Vec3& q);

}  // namespace povc::trace
