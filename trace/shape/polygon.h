// polygon { N, P1, ..., PN }: flat, in the plane of its points, filled by the even-odd rule; a
// point equal to its sub-polygon's first closes it and the next begins another. No inside.
#pragma once

#include <vector>

#include "trace/ir.h"
#include "trace/ray.h"

namespace povc::trace {

// `points` closed as POV-Ray closes them (lower/shape/polygon.cpp). Null if they do not span a
// plane (POV-Ray ignores such a polygon).
ir::ModelRef make_polygon(const std::vector<Vec3>& points);

}  // namespace povc::trace
