// POV-Ray 3.7's tiling pattern: 27 tilings of the x-z plane, each tile's value rising from 0 at
// its centre to its share's top at its edge (a tiling of n kinds of tile gives each a third,
// fifth ... of [0, 1]). povc builds tilings 1 to 23; lower/ names the others (24 to 27) as missing.
#pragma once

#include "trace/ir.h"

namespace povc::trace {

// The highest tiling number povc builds.
inline constexpr int kTilingsBuilt = 23;

double tiling(int number, const ir::Vec3& q);

}  // namespace povc::trace
