// isosurface { function { F } contained_by { box | sphere } threshold accuracy max_gradient
// max_trace open }: the points where F(x, y, z) = threshold, inside where F is below it, cut by
// its container (whose surface shows where F is below the threshold, unless `open`).
#pragma once

#include <memory>

#include "trace/function.h"
#include "trace/ir.h"
#include "trace/ray.h"

namespace povc::trace {

struct IsosurfaceParams {
  std::shared_ptr<const ir::Function> function;  // a float function of (x, y, z)
  bool sphere = false;                           // the container: a sphere, else a box
  Vec3 lo{-1.0}, hi{1.0};                        // the box's corners, lo < hi
  Vec3 center{0.0};
  double radius = 1;
  double threshold = 0;
  double accuracy = 0.001;
  double max_gradient = 1.1;
  int max_trace = 1;  // how many crossings a ray looks for; all_intersections: many
  bool all_intersections = false;
  bool open = false;
};

ir::ModelRef make_isosurface(IsosurfaceParams params);

}  // namespace povc::trace
