// sor { n, <r, y>... [open] }: a surface of revolution about the y axis whose squared radius is
// a cubic in the height on each segment, through the written points.
#pragma once

#include <vector>

#include "trace/ir.h"
#include "trace/ray.h"
#include "trace/shape/spline2d.h"

namespace povc::trace {

struct SorForm {
  std::vector<Vec2> points;  // <radius, height>, at least 4, heights of the inner ones rising
  bool open = false;         // no base and cap discs
  bool sturm = false;        // kept for listings
};

ir::ModelRef make_sor(SorForm form);
const SorForm& sor_form(const ir::ShapeModel& sor);

}  // namespace povc::trace
