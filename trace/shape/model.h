// A shape reached through ir::ShapeModel (every shape beyond the eight built into Primitive's
// switch): the free functions the primitive dispatch expects, each one virtual call.
#pragma once

#include "trace/ir.h"
#include "trace/ray.h"
#include "trace/shape/shape_hit.h"

namespace povc::trace {

struct ModelShape {
  const ir::ShapeModel* model = nullptr;  // the object's (ir::Scene outlives the World)
};

inline bool intersect(const ModelShape& s, const Vec3& o, const Vec3& d, double tmin, double tmax,
                      ShapeHit& hit) {
  return s.model->intersect(o, d, tmin, tmax, hit);
}
inline Vec3 normal(const ModelShape& s, const Vec3& p, const ShapeHit& hit) {
  return s.model->normal(p, hit);
}
inline bool inside(const ModelShape& s, const Vec3& p) { return s.model->inside(p); }

}  // namespace povc::trace
