// POV-Ray 3.7's tiling pattern: 27 tilings of the x-z plane, each tile's value rising from 0 at
// its centre to its share's top at its edge (a tiling of n kinds of tile gives each a third,
// fifth ... of [0, 1]). povc builds all but tiling 25; lower/ names that one as missing.
#pragma once

#include "trace/ir.h"

namespace povc::trace {

// Whether povc builds tiling `number` (all but 25, Penrose's pentagons, stars, boats and
// diamonds; a number POV-Ray has no tiling for is tiling 1).
inline bool tiling_built(int number) { return number != 25; }

double tiling(int number, const ir::Vec3& q);

}  // namespace povc::trace
