// bicubic_patch { type 0|1 [u_steps U] [v_steps V] [flatness F] <16 control points> }: a Bezier
// patch, as POV-Ray 3.7 traces it: split into sub-patches (until flat within F or U and V times),
// each sub-patch two triangles whose normals blend the patch's own at their corners. No inside.
#pragma once

#include <array>

#include "trace/ir.h"
#include "trace/ray.h"

namespace povc::trace {

struct BicubicPatchParams {
  int type = 0;  // 0 and 1 give the same crossings: POV-Ray's type 1 stores the sub-patches
  int u_steps = 0, v_steps = 0;
  double flatness = 0;
  std::array<std::array<Vec3, 4>, 4> points{};  // [u][v], as written
};

ir::ModelRef make_bicubic_patch(const BicubicPatchParams& params);

}  // namespace povc::trace
