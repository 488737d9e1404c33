// prism { [spline] [sweep] height1, height2, n, <u, v>... [open] }: closed curves in the x-z
// plane swept along y, straight up (linear_sweep) or towards the origin (conic_sweep, where
// the curve at height y is the written one scaled by y).
#pragma once

#include <vector>

#include "trace/ir.h"
#include "trace/ray.h"
#include "trace/shape/spline2d.h"

namespace povc::trace {

enum class SweepKind : uint8_t { Linear, Conic };

struct PrismForm {
  SplineKind spline = SplineKind::Linear;
  SweepKind sweep = SweepKind::Linear;
  double height1 = 0, height2 = 1;  // height1 <= height2
  std::vector<glm::dvec2> points;   // as written (a linear one closed already)
  bool open = false;                // no caps
  bool sturm = false;               // kept for listings: roots are always isolated by Sturm sequences
};

// The curve's segments, POV-Ray's way of grouping the points into closed sub-curves; fewer
// points than a spline needs for one segment give none.
ir::ModelRef make_prism(PrismForm form);

// The form a prism model was made from (for a modifier that makes a changed copy).
const PrismForm& prism_form(const ir::ShapeModel& prism);

// Whether every quadratic or cubic sub-curve is closed before the points run out (POV-Ray
// stops on "too few points in prism" otherwise); linear and bezier prisms always are.
bool prism_points_complete(const PrismForm& form);

// Where a linear_spline prism's last sub-curve starts, so that a reader can close it (POV-Ray
// closes it with a warning); the points' size if every sub-curve is closed.
size_t open_linear_start(const std::vector<glm::dvec2>& points);

}  // namespace povc::trace
