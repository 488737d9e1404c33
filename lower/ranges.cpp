// The range checks of what reaches the tracer: a value past the square root of the largest
// double (about 1.3e154) overflows when the tracer squares it, so a scene's coordinates, sizes
// and surface values are held within kLargestTraced here, each refusal or clamp a warning with its
// place. POV-Ray has no such checks; its pictures of such scenes are no better than noise.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "lower/interp.h"

namespace povc::lower {

namespace {

// The largest magnitude among `values`; infinity for a NaN.
double largest(std::initializer_list<double> values) {
  double m = 0;
  for (double v : values) m = std::isnan(v) ? INFINITY : std::max(m, std::abs(v));
  return m;
}

double largest(const Mat4& m) {
  double out = 0;
  for (int c = 0; c < 4; ++c) out = std::max(out, largest({m[c][0], m[c][1], m[c][2], m[c][3]}));
  return out;
}

// Calls `f` on every coordinate and size of a shape.
template <class F>
struct ShapeValues {
  F& f;
  void each(const Vec3& v) const {
    f(v.x);
    f(v.y);
    f(v.z);
  }
  void operator()(const ir::Sphere& s) const {
    each(s.center);
    f(s.radius);
  }
  void operator()(const ir::Box& b) const {
    each(b.lo);
    each(b.hi);
  }
  void operator()(const ir::Cylinder& c) const {
    each(c.base);
    each(c.cap);
    f(c.radius);
  }
  void operator()(const ir::Cone& c) const {
    each(c.base);
    each(c.cap);
    f(c.base_radius);
    f(c.cap_radius);
  }
  void operator()(const ir::Plane& p) const {
    each(p.normal);
    f(p.distance);
  }
  void operator()(const ir::Quadric& q) const {
    for (double v : {q.a, q.b, q.c, q.d, q.e, q.f, q.g, q.h, q.i, q.j}) f(v);
  }
  void operator()(const ir::Triangle& t) const {
    for (const Vec3& p : t.p) each(p);
  }
  void operator()(const ir::SmoothTriangle& t) const {
    for (const Vec3& p : t.p) each(p);
    for (int k = 0; k < 3; ++k) each(t.n[k]);
  }
  void operator()(const ir::ModelRef& m) const {
    for (double v : m->values()) f(v);
  }
  void operator()(const ir::Csg&) const {}  // its children are checked where they are placed
};

template <class F>
void for_each_value(const ObjectValue& o, F&& f) {
  std::visit(ShapeValues<F>{f}, o.shape);
}

// The largest magnitude of a shape's values; infinity for a NaN.
double shape_magnitude(const ObjectValue& o) {
  double m = 0;
  for_each_value(o, [&](double v) { m = std::isnan(v) ? INFINITY : std::max(m, std::abs(v)); });
  return m;
}

// Whether every value is within kLargestTraced (a NaN is not), in one pass without branches: the check
// runs for every object and nearly always holds.
bool all_within(const ObjectValue& o) {
  bool ok = true;
  auto check = [&](double v) { ok &= std::abs(v) <= kLargestTraced; };
  for_each_value(o, check);
  for (const Mat4* m : {&o.transform.to_world, &o.transform.to_local})
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) check((*m)[c][r]);
  return ok;
}

std::string magnitude_text(double m) { return std::isinf(m) ? "not finite" : fmt::format("{:g}", m); }

// Holds `v` within kLargestTraced; true if it had to.
bool clamp_value(double& v) {
  if (std::isnan(v)) {
    v = 0;
    return true;
  }
  if (std::abs(v) <= kLargestTraced) return false;
  v = std::copysign(kLargestTraced, v);
  return true;
}

}  // namespace

bool Interpreter::object_in_range(const ObjectValue& o) {
  if (all_within(o)) return true;
  const double shape = shape_magnitude(o);
  const double transform = std::max(largest(o.transform.to_world), largest(o.transform.to_local));
  const double m = std::max(shape, transform);
  if (m <= kLargestTraced) return true;
  warning(o.origin, fmt::format("this object has a {} of magnitude {}, beyond the {:g} povc can trace: "
                                "it is left out",
                                shape >= transform ? "size or coordinate" : "transform", magnitude_text(m),
                                kLargestTraced))
      .with_help("a double squares values up to about 1.3e154; scale the scene down");
  return false;
}

bool Interpreter::light_in_range(ir::Light& light) {
  const Vec3& p = light.position;
  const double far = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  if (far > kLargestTraced) {
    warning(light.origin, fmt::format("this light_source is {:g} from the origin, beyond the {:g} povc can "
                                      "trace: it is left out",
                                      far, kLargestTraced))
        .with_help("a double squares values up to about 1.3e154; scale the scene down");
    return false;
  }
  for (double* c : {&light.color.x, &light.color.y, &light.color.z}) {
    if (std::abs(*c) > kLargestTraced) {
      *c = std::copysign(kLargestTraced, *c);
      warning(light.origin,
              fmt::format("a colour channel of this light_source is beyond {:g}: it is held at that",
                          kLargestTraced));
    }
  }
  return true;
}

void Interpreter::clamp_surface(TextureValue& t, InteriorValue& interior, const SourceRange& where) {
  Colour& c = t.pigment.colour;
  FinishValue& f = t.finish;
  // Nearly always every value is within range: one pass without branches says so.
  bool ok = true;
  for (double v : {c.r, c.g, c.b, c.f, c.t, f.ambient.x, f.ambient.y, f.ambient.z, f.diffuse, f.brilliance,
                   f.phong, f.phong_size, f.specular, f.roughness, f.metallic, f.reflection.x, f.reflection.y,
                   f.reflection.z, f.refraction})
    ok &= std::abs(v) <= kLargestTraced;
  for (const std::optional<double>* ior : {&f.ior3_1, &interior.ior})
    ok &=
        !*ior || (std::abs(**ior) <= kLargestTraced && (**ior == 0 || std::abs(**ior) >= 1 / kLargestTraced));
  if (ok) return;
  bool clamped = false;
  for (double* v : {&c.r, &c.g, &c.b, &c.f, &c.t, &f.ambient.x, &f.ambient.y, &f.ambient.z, &f.diffuse,
                    &f.brilliance, &f.phong, &f.phong_size, &f.specular, &f.roughness, &f.metallic,
                    &f.reflection.x, &f.reflection.y, &f.reflection.z, &f.refraction})
    clamped |= clamp_value(*v);
  // An ior divides and is squared: it is held within [1/kLargestTraced, kLargestTraced].
  for (std::optional<double>* ior : {&f.ior3_1, &interior.ior}) {
    if (!*ior) continue;
    double& v = **ior;
    if (std::isnan(v) || std::abs(v) > kLargestTraced) {
      clamped = true;
      v = std::isnan(v) ? 1 : std::copysign(kLargestTraced, v);
    } else if (v != 0 && std::abs(v) < 1 / kLargestTraced) {
      clamped = true;
      v = std::copysign(1 / kLargestTraced, v);
    }
  }
  if (clamped)
    warning(where, fmt::format("a pigment, finish or interior value of this object is beyond the {:g} povc "
                               "can trace: it is held at that",
                               kLargestTraced));
}

}  // namespace povc::lower
