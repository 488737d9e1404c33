// julia_fractal { <c> quaternion|hypercomplex sqr|cube ... }: the 3-D slice of a 4-D Julia set
// of z -> f(z) + c, traced as POV-Ray 3.7 traces it (a march through the bounding sphere with
// distance-estimated steps, bisection to 1e-7, the normal from the iterates' derivative).
#pragma once

#include <array>

#include "trace/ir.h"
#include "trace/ray.h"

namespace povc::trace {

enum class JuliaAlgebra { Quaternion, Hypercomplex };
enum class JuliaFunction { Sqr, Cube };

struct JuliaFractalParams {
  std::array<double, 4> c{1, 0, 0, 0};      // the Julia parameter
  JuliaAlgebra algebra = JuliaAlgebra::Quaternion;
  JuliaFunction function = JuliaFunction::Sqr;
  int max_iteration = 20;                   // >= 1
  double precision = 20;                    // >= 1; the smallest step is 1 / precision
  std::array<double, 4> slice{0, 0, 0, 1};  // unit 4-D normal of the slice, t component not 0
  double slice_distance = 0;
};

ir::ModelRef make_julia_fractal(const JuliaFractalParams& p);

}  // namespace povc::trace
