// superellipsoid { <e, n> }: (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1, inside the cube
// [-1, 1]^3; inside where the left side is below 1.
#pragma once

#include "trace/ir.h"

namespace povc::trace {

// e > 0, n > 0 (lower/shape/superellipsoid.cpp checks them).
ir::ModelRef make_superellipsoid(double e, double n);

}  // namespace povc::trace
