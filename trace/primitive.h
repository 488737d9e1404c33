// A scene object made ready for rays: its shape in the space where it is cheapest to intersect
// (world space for planes and triangles, a canonical space for cylinders and cones, the object's
// own space otherwise) and the map from world space into that space. Dispatch is a switch on the
// shape's kind: no virtual calls on the hot path.
#pragma once

#include <cstdint>
#include <variant>

#include "trace/ir.h"
#include "trace/ray.h"
#include "trace/shape/box.h"
#include "trace/shape/cone.h"
#include "trace/shape/cylinder.h"
#include "trace/shape/plane.h"
#include "trace/shape/quadric.h"
#include "trace/shape/sphere.h"
#include "trace/shape/triangle.h"

namespace povc::trace {

using Geometry = std::variant<SphereShape, BoxShape, CylinderShape, ConeShape, PlaneShape, QuadricShape,
                              TriangleShape, SmoothTriangleShape>;

struct Primitive {
  Geometry geometry;
  bool transformed = false;   // world -> shape space is not the identity
  Affine to_shape;            // world -> shape space
  Mat3 normal_to_world{1.0};  // transpose(to_shape.m): shape-space normals to world space
  uint32_t object = 0;        // index into ir::Scene::objects
  uint32_t material = 0;
  bool casts_shadow = true;  // false for no_shadow
  bool opaque = true;        // its filter colour is black: it blocks light outright
  bool finite = true;        // has a bounding box (all but plane and quadric)
  bool degenerate = false;   // can never be hit (zero size)
  double ior = 1;
};

Primitive make_primitive(const ir::Object& object, uint32_t index, const ir::Material& material);

// Calls f with the concrete shape. A switch rather than std::visit keeps it branch-cheap.
template <class F>
inline decltype(auto) with_shape(const Geometry& g, F&& f) {
  switch (g.index()) {
    case 0: return f(*std::get_if<0>(&g));
    case 1: return f(*std::get_if<1>(&g));
    case 2: return f(*std::get_if<2>(&g));
    case 3: return f(*std::get_if<3>(&g));
    case 4: return f(*std::get_if<4>(&g));
    case 5: return f(*std::get_if<5>(&g));
    case 6: return f(*std::get_if<6>(&g));
    default: return f(*std::get_if<7>(&g));
  }
}

// The nearest crossing with tmin < t < tmax; t is a world distance for a unit world direction.
inline bool intersect(const Primitive& p, const Ray& ray, double tmin, double tmax, ShapeHit& hit) {
  Vec3 o = ray.origin, d = ray.direction;
  if (p.transformed) {
    o = p.to_shape.point(o);
    d = p.to_shape.vector(d);
  }
  return with_shape(p.geometry, [&](const auto& s) { return intersect(s, o, d, tmin, tmax, hit); });
}

// The unit world-space normal at a hit, as the shape defines it (not yet turned to face the ray).
inline Vec3 world_normal(const Primitive& p, const Ray& ray, const ShapeHit& hit) {
  Vec3 n;
  if (p.transformed) {
    const Vec3 local = p.to_shape.point(ray.origin) + hit.t * p.to_shape.vector(ray.direction);
    n = p.normal_to_world * with_shape(p.geometry, [&](const auto& s) { return normal(s, local, hit); });
  } else {
    n = with_shape(p.geometry, [&](const auto& s) { return normal(s, ray.at(hit.t), hit); });
  }
  return glm::normalize(n);
}

inline bool inside(const Primitive& p, const Vec3& world_point) {
  if (p.degenerate) return false;
  const Vec3 q = p.transformed ? p.to_shape.point(world_point) : world_point;
  return with_shape(p.geometry, [&](const auto& s) { return inside(s, q); });
}

}  // namespace povc::trace
