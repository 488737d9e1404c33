// A scene object made ready for rays: its shape in the space where it is cheapest to intersect
// (world space for planes and triangles, a canonical space for cylinders and cones, the object's
// own space otherwise) and the map from world space into that space. Dispatch is a switch on the
// shape's kind: no virtual calls on the hot path.
#pragma once

#include <cstdint>

#include "trace/ir.h"
#include "trace/ray.h"
#include "trace/shape/box.h"
#include "trace/shape/cone.h"
#include "trace/shape/cylinder.h"
#include "trace/shape/model.h"
#include "trace/shape/plane.h"
#include "trace/shape/quadric.h"
#include "trace/shape/sphere.h"
#include "trace/shape/triangle.h"

namespace povc::trace {

enum class ShapeKind : uint8_t { Sphere, Box, Cylinder, Cone, Plane, Quadric, Triangle, SmoothTriangle, Csg, Model };

// A CSG node as the tracer holds it: its children's primitives, out of the hierarchy
// (trace/csg.h). A node's crossings are its children's, each kept where the node's rule allows;
// it lives in world space, as its children carry their whole transforms.
struct CsgNode;
struct CsgShape {
  const CsgNode* node = nullptr;  // World's, set once every primitive is in place
};
// In trace/csg.cpp. The hit's `leaf` names the child primitive crossed.
bool intersect(const CsgShape& s, const Vec3& o, const Vec3& d, double tmin, double tmax, ShapeHit& hit);
bool inside(const CsgShape& s, const Vec3& p);
inline Vec3 normal(const CsgShape&, const Vec3&, const ShapeHit&) {
  return Vec3(0, 1, 0);  // never asked: a node's hit is recorded as its leaf's
}

// Laid out for the intersection loop: the flags, then the map and the shape's data, so a test
// touches few cache lines. Planes and triangles live in world space and need no map: their data
// shares its bytes (192 bytes a primitive, not 240). Exactly one shape is live, the one named
// by `kind`; `local.to_shape` only where `transformed`.
struct Primitive {
  Primitive() : local() {}

  ShapeKind kind = ShapeKind::Sphere;
  bool transformed = false;  // world -> shape space is not the identity
  bool casts_shadow = true;  // false for no_shadow
  uint8_t hidden = 0;        // the ray kinds that pass through it (ir::kNoImage, ir::kNoReflection)
  bool opaque = true;        // its filter colour is black: it blocks light outright
  bool finite = true;        // has a bounding box (all but plane and quadric)
  bool degenerate = false;   // can never be hit (zero size)
  bool inverted = false;     // `inverse`: its inside test gives the opposite
  uint32_t object = 0;       // index into ir::Scene::objects
  // A smooth triangle's vertex normals, in a table beside the primitives (World's): kept out
  // of the union, which they would make 104 bytes larger for every primitive.
  uint32_t smooth = 0;
  // Shapes intersected in a space of their own, and the map into it.
  struct Local {
    Local() : sphere() {}
    Affine to_shape;  // world -> shape space
    union {
      SphereShape sphere;
      BoxShape box;
      CylinderShape cylinder;
      ConeShape cone;
      QuadricShape quadric;
      ModelShape model;  // every later shape, in its object space
    };
  };
  union {
    Local local;
    PlaneShape plane;        // world space
    TriangleShape triangle;  // world space; also a smooth triangle's face
    CsgShape csg;            // world space
  };
};

// A smooth triangle's vertex normals go to `smooth` (if given); the caller stores them and sets
// Primitive::smooth to where.
Primitive make_primitive(const ir::Object& object, uint32_t index, SmoothNormals* smooth = nullptr);

// Calls f with the concrete shape: a switch on the kind, no virtual call.
template <class F>
[[gnu::always_inline]] inline decltype(auto) with_shape(const Primitive& p, F&& f) {
  switch (p.kind) {
    case ShapeKind::Sphere: return f(p.local.sphere);
    case ShapeKind::Box: return f(p.local.box);
    case ShapeKind::Cylinder: return f(p.local.cylinder);
    case ShapeKind::Cone: return f(p.local.cone);
    case ShapeKind::Plane: return f(p.plane);
    case ShapeKind::Quadric: return f(p.local.quadric);
    case ShapeKind::Csg: return f(p.csg);
    case ShapeKind::Model: return f(p.local.model);
    default: return f(p.triangle);  // Triangle and SmoothTriangle: the same face
  }
}

// A world ray's origin and direction, taken into the shape's space in place (the direction not
// normalised, so that t stays a world distance).
[[gnu::always_inline]] inline void to_shape_space(const Primitive& p, Vec3& origin, Vec3& direction) {
  if (!p.transformed) return;
  origin = p.local.to_shape.point(origin);
  direction = p.local.to_shape.vector(direction);
}

// The nearest crossing with tmin < t < tmax; t is a world distance for a unit world direction.
[[gnu::always_inline]] inline bool intersect(const Primitive& p, const Ray& ray, double tmin, double tmax,
                                             ShapeHit& hit) {
  Vec3 o = ray.origin, d = ray.direction;
  to_shape_space(p, o, d);
  return with_shape(p, [&](const auto& s) { return intersect(s, o, d, tmin, tmax, hit); });
}

// Every crossing, nearest first, where the shape lists them (shape_hit.h); -1 where it does not.
inline int crossings(const Primitive& p, const Ray& ray, ShapeHit out[kMaxListedCrossings]) {
  Vec3 o = ray.origin, d = ray.direction;
  to_shape_space(p, o, d);
  return with_shape(p, [&](const auto& s) {
    if constexpr (requires { crossings(s, o, d, out); })
      return crossings(s, o, d, out);
    else
      return -1;
  });
}

// The unit world-space normal at a hit, as the shape defines it (not yet turned to face the ray);
// `smooth` is the table Primitive::smooth indexes.
inline Vec3 world_normal(const Primitive& p, const Ray& ray, const ShapeHit& hit,
                         const SmoothNormals* smooth) {
  // Smooth triangles live in world space: their normal is interpolated there.
  if (p.kind == ShapeKind::SmoothTriangle)
    return glm::normalize(normal(p.triangle, smooth[p.smooth], ray.at(hit.t)));
  Vec3 o = ray.origin, d = ray.direction;
  to_shape_space(p, o, d);
  const Vec3 local = o + hit.t * d;
  Vec3 n = with_shape(p, [&](const auto& s) { return normal(s, local, hit); });
  // Normals go back with the inverse transpose of the world -> shape map.
  if (p.transformed) n = glm::transpose(p.local.to_shape.m) * n;
  return glm::normalize(n);
}

inline bool inside(const Primitive& p, const Vec3& world_point) {
  if (p.degenerate) return p.inverted;
  const Vec3 q = p.transformed ? p.local.to_shape.point(world_point) : world_point;
  return p.inverted != with_shape(p, [&](const auto& s) { return inside(s, q); });
}

}  // namespace povc::trace
