// lathe { [spline] n, <r, y>... }: a plane curve in (r, y) turned about the y axis.
#pragma once

#include <vector>

#include "trace/ir.h"
#include "trace/ray.h"
#include "trace/shape/spline2d.h"

namespace povc::trace {

struct LatheForm {
  SplineKind spline = SplineKind::Linear;
  std::vector<Vec2> points;  // <radius, height>, as written
  bool sturm = false;        // kept for listings: roots are always isolated by Sturm sequences
};

ir::ModelRef make_lathe(LatheForm form);
const LatheForm& lathe_form(const ir::ShapeModel& lathe);

}  // namespace povc::trace
