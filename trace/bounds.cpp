// Bounding boxes: tight in the shape's own space, then the 8 corners carried to world space.
#include <cmath>
#include <limits>

#include "trace/ir.h"
#include "trace/ray.h"

namespace povc::ir {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Aabb around(const Vec3& p) { return {p, p}; }
void grow(Aabb& b, const Vec3& p) {
  b.lo = glm::min(b.lo, p);
  b.hi = glm::max(b.hi, p);
}

// A disc of radius r centred on c, perpendicular to the unit vector a, reaches r * sqrt(1 - a_i^2)
// along axis i.
Vec3 disc_extent(const Vec3& a, double r) {
  return std::abs(r) * glm::sqrt(glm::max(Vec3(0.0), Vec3(1.0) - a * a));
}

Aabb between_discs(const Vec3& p0, double r0, const Vec3& p1, double r1) {
  const Vec3 axis = p1 - p0;
  const double len = glm::length(axis);
  const Vec3 a = len > 0 ? axis / len : Vec3(0.0);
  const Vec3 e0 = len > 0 ? disc_extent(a, r0) : Vec3(std::abs(r0));
  const Vec3 e1 = len > 0 ? disc_extent(a, r1) : Vec3(std::abs(r1));
  Aabb b{p0 - e0, p0 + e0};
  grow(b, p1 - e1);
  grow(b, p1 + e1);
  return b;
}

struct LocalBounds {
  Aabb operator()(const Sphere& s) const { return {s.center - Vec3(s.radius), s.center + Vec3(s.radius)}; }
  // A box's inside test takes points within kEpsilon of its faces (POV-Ray's Inside_Box): its
  // bounds reach as far, so that every point inside an object lies in the object's bounds.
  Aabb operator()(const Box& b) const {
    return {glm::min(b.lo, b.hi) - trace::kEpsilon, glm::max(b.lo, b.hi) + trace::kEpsilon};
  }
  Aabb operator()(const Cylinder& c) const { return between_discs(c.base, c.radius, c.cap, c.radius); }
  Aabb operator()(const Cone& c) const { return between_discs(c.base, c.base_radius, c.cap, c.cap_radius); }
  Aabb operator()(const Plane&) const { return {Vec3(-kInf), Vec3(kInf)}; }
  Aabb operator()(const Quadric&) const { return {Vec3(-kInf), Vec3(kInf)}; }
  Aabb operator()(const Triangle& t) const {
    Aabb b = around(t.p[0]);
    grow(b, t.p[1]);
    grow(b, t.p[2]);
    return b;
  }
  Aabb operator()(const SmoothTriangle& t) const { return (*this)(Triangle{{t.p[0], t.p[1], t.p[2]}}); }
  Aabb operator()(const ModelRef& m) const { return m->bounds(); }
  Aabb operator()(const Csg&) const { return {Vec3(-kInf), Vec3(kInf)}; }  // see world_bounds(scene, k)
};

Aabb overlap(const Aabb& a, const Aabb& b) {
  Aabb o{glm::max(a.lo, b.lo), glm::min(a.hi, b.hi)};
  o.hi = glm::max(o.hi, o.lo);  // no overlap: an empty box at a corner, never hit
  return o;
}

}  // namespace

Aabb local_bounds(const Shape& shape) { return std::visit(LocalBounds{}, shape); }

Aabb world_bounds(const Object& object) {
  const Aabb local = local_bounds(object.shape);
  if (object.transform->identity || std::isinf(local.lo.x)) return local;
  const Mat4& m = object.transform->to_world;
  Aabb b = around(Vec3(m * glm::dvec4(local.lo, 1.0)));
  for (int corner = 1; corner < 8; ++corner) {
    const Vec3 p((corner & 1) ? local.hi.x : local.lo.x, (corner & 2) ? local.hi.y : local.lo.y,
                 (corner & 4) ? local.hi.z : local.lo.z);
    grow(b, Vec3(m * glm::dvec4(p, 1.0)));
  }
  return b;
}

}  // namespace povc::ir

namespace povc::ir {

Aabb world_bounds(const Scene& scene, uint32_t k) {
  const Object& o = scene.objects[k];
  const Aabb unbounded{Vec3(-kInf), Vec3(kInf)};
  // An inverted object holds all of space but its shape.
  if (o.inverse) return unbounded;
  const auto* csg = std::get_if<Csg>(&o.shape);
  if (!csg) return world_bounds(o);
  Aabb b = unbounded;
  if (csg->op == CsgOp::Intersection) {
    for (uint32_t c : csg->children)
      if (const Aabb cb = world_bounds(scene, c); is_bounded(cb)) b = overlap(b, cb);
  } else if (!csg->children.empty()) {
    // A union or merge is as large as all of its children.
    b = world_bounds(scene, csg->children[0]);
    for (size_t i = 1; i < csg->children.size() && is_bounded(b); ++i) {
      const Aabb cb = world_bounds(scene, csg->children[i]);
      b = is_bounded(cb) ? Aabb{glm::min(b.lo, cb.lo), glm::max(b.hi, cb.hi)} : unbounded;
    }
  }
  for (uint32_t c : csg->clips)
    if (const Aabb cb = world_bounds(scene, c); is_bounded(cb)) b = overlap(b, cb);
  return b;
}

}  // namespace povc::ir
