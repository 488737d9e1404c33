// POV-Ray 3.7's fractal patterns, mandel, julia and magnet, on the x-y plane: z iterated from
// the point (mandel, magnet's mandel kind: z from 0 or the point, c the point; julia: c fixed),
// the value from how it escapes (exterior) or stays within `iterations` (interior).
#pragma once

#include "trace/ir.h"

namespace povc::trace {

double fractal(const ir::Fractal& f, const ir::Vec3& q);

}  // namespace povc::trace
