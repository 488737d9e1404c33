#include "trace/csg.h"

namespace povc::trace {
namespace {

// How many of one child's crossings are walked past before the rest are taken as missed: a
// bound for crossings met again and again where rounding holds a walk in place.
constexpr int kMaxWalk = 1024;

// Whether the point p on child `from`'s surface is on the node's surface.
bool keeps(const CsgNode& n, size_t from, const Vec3& p) {
  for (uint32_t c : n.clips)
    if (!inside(n.prims[c], p)) return false;
  switch (n.op) {
    case ir::CsgOp::Union: return true;
    case ir::CsgOp::Intersection:
      for (size_t i = 0; i < n.children.size(); ++i)
        if (i != from && !inside(n.prims[n.children[i]], p)) return false;
      return true;
    case ir::CsgOp::Merge:
      for (size_t i = 0; i < n.children.size(); ++i)
        if (i != from && inside(n.prims[n.children[i]], p)) return false;
      return true;
  }
  return true;
}

// POV-Ray's Ray_In_Bound: the ray, anywhere ahead, meets every bound or starts inside it.
bool ray_in_bounds(const CsgNode& n, const Ray& ray) {
  for (uint32_t b : n.bounds) {
    ShapeHit h;
    if (!intersect(n.prims[b], ray, kMinHitDistance, kMaxDistance, h) && !inside(n.prims[b], ray.origin))
      return false;
  }
  return true;
}

}  // namespace

bool intersect(const CsgShape& s, const Vec3& o, const Vec3& d, double tmin, double tmax, ShapeHit& hit) {
  const CsgNode& n = *s.node;
  const Ray ray{o, d};
  if (!n.bounds.empty() && !ray_in_bounds(n, ray)) return false;
  bool found = false;
  double best = tmax;
  for (size_t i = 0; i < n.children.size(); ++i) {
    const uint32_t c = n.children[i];
    const Primitive& child = n.prims[c];
    double from = tmin;
    for (int step = 0; step < kMaxWalk; ++step) {
      ShapeHit h;
      if (!intersect(child, ray, from, best, h)) break;
      if (keeps(n, i, ray.at(h.t))) {
        if (child.kind != ShapeKind::Csg) h.leaf = c;  // a node below names its own leaf
        hit = h;
        best = h.t;
        found = true;
        break;
      }
      from = h.t;
    }
  }
  return found;
}

bool inside(const CsgShape& s, const Vec3& p) {
  const CsgNode& n = *s.node;
  for (uint32_t c : n.clips)
    if (!inside(n.prims[c], p)) return false;
  if (n.op == ir::CsgOp::Intersection) {
    for (uint32_t c : n.children)
      if (!inside(n.prims[c], p)) return false;
    return !n.children.empty();
  }
  for (uint32_t c : n.children)
    if (inside(n.prims[c], p)) return true;
  return false;
}

}  // namespace povc::trace
