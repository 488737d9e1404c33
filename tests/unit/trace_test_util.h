// Small helpers shared by the trace/ unit tests.
#pragma once

#include <doctest/doctest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "trace/ir.h"
#include "trace/primitive.h"

namespace povc::trace::test {

inline void check_vec(const Vec3& got, const Vec3& want, double eps = 1e-9) {
  CHECK(got.x == doctest::Approx(want.x).epsilon(eps));
  CHECK(got.y == doctest::Approx(want.y).epsilon(eps));
  CHECK(got.z == doctest::Approx(want.z).epsilon(eps));
}

// POV-Ray's rotate about one axis by `degrees`: rotate z*90 maps +x to +y.
inline ir::Mat4 rotation(int axis, double degrees) {
  const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  ir::Mat4 r(1.0);
  r[i][i] = c;
  r[j][i] = -s;
  r[i][j] = s;
  r[j][j] = c;
  return r;
}

inline ir::Transform transform(const ir::Mat4& to_world) { return {false, to_world, glm::inverse(to_world)}; }

inline ir::Object object(ir::Shape shape, ir::Transform xf = {}) {
  ir::Object o;
  o.shape = shape;
  o.transform = xf;
  o.finite = !(std::holds_alternative<ir::Plane>(shape) || std::holds_alternative<ir::Quadric>(shape));
  return o;
}

// The smooth triangles' normals of the primitives prim() made (a World keeps its own).
inline std::vector<SmoothNormals>& smooth_normals() {
  static std::vector<SmoothNormals> table;
  return table;
}

inline Primitive prim(ir::Shape shape, ir::Transform xf = {}) {
  SmoothNormals normals;
  Primitive p = make_primitive(object(shape, xf), 0, &normals);
  if (p.kind == ShapeKind::SmoothTriangle) {
    p.smooth = static_cast<uint32_t>(smooth_normals().size());
    smooth_normals().push_back(normals);
  }
  return p;
}

// A primitive of a shape model, the model kept alive for the test run (a Primitive only points
// at its model, which an ir::Scene owns in a render).
inline Primitive keep_model(const ir::ModelRef& m) {
  static std::vector<ir::ModelRef> models;
  models.push_back(m);
  return prim(m);
}

inline Ray ray(Vec3 origin, Vec3 direction) { return {origin, glm::normalize(direction)}; }

// The nearest hit past POV-Ray's 1e-4, or -1 for a miss.
inline double hit_distance(const Primitive& p, const Ray& r) {
  ShapeHit h;
  return intersect(p, r, 1e-4, 1e7, h) ? h.t : -1.0;
}

// The unit normal at the nearest hit (the hit must exist).
inline Vec3 hit_normal(const Primitive& p, const Ray& r) {
  ShapeHit h;
  REQUIRE(intersect(p, r, 1e-4, 1e7, h));
  return world_normal(p, r, h, smooth_normals().data());
}

}  // namespace povc::trace::test
