// CSG nodes as the tracer runs them: union, intersection and merge over child primitives held
// beside the hierarchy (a difference arrives as an intersection with inverted children). A
// child's crossing is a crossing of the node where the node's rule keeps it, judged, as POV-Ray
// does, by the other children's inside tests at the crossing point:
//   union:        every crossing;
//   intersection: where the point is inside every other child;
//   merge:        where the point is inside no other child (no inner surfaces);
// and, for every kind, only inside all of the node's clipped_by shapes.
#pragma once

#include <cstdint>
#include <vector>

#include "trace/ir.h"
#include "trace/primitive.h"

namespace povc::trace {

struct CsgNode {
  ir::CsgOp op = ir::CsgOp::Union;
  const Primitive* prims = nullptr;  // World's primitives: children and clips index them
  std::vector<uint32_t> children;
  std::vector<uint32_t> clips;
  std::vector<uint32_t> bounds;  // bounded_by
};

}  // namespace povc::trace
