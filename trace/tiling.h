// POV-Ray 3.7's tiling pattern: 27 tilings of the x-z plane, each tile's value rising from 0 at
// its centre to its share's top at its edge (a tiling of n kinds of tile gives each a third,
// fifth ... of [0, 1]). A number POV-Ray has no tiling for is tiling 1.
#pragma once

#include "trace/ir.h"

namespace povc::trace {

double tiling(int number, const ir::Vec3& q);

}  // namespace povc::trace
