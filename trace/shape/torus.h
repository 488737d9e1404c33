// torus { major, minor }: the points at distance `minor` from the circle of radius `major` about
// the y axis in the plane y = 0.
#pragma once

#include "trace/ir.h"
#include "trace/ray.h"

namespace povc::trace {

// minor > 0, major >= 0. `sturm` is kept to be written back; the roots are always found by Sturm
// sequences (trace/shape/polynomial.h).
ir::ModelRef make_torus(double major, double minor, bool sturm);

}  // namespace povc::trace
