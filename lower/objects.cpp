#include "lower/objects.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ast/overloaded.h"
#include "lower/surface.h"
#include "lower/transform.h"

namespace povc::lower {

namespace {

const char* ir_shape_name(const ir::Shape& s) {
  static constexpr const char* kNames[] = {"sphere", "box",     "cylinder", "cone",
                                           "plane",  "quadric", "triangle", "smooth_triangle"};
  return kNames[s.index()];
}

// Evaluates each expression in `exprs`, all of them even after a failure; false if any failed.
template <class T, class F>
bool eval_all(std::initializer_list<std::pair<const ast::ExprPtr*, std::optional<T>*>> items, F&& eval) {
  bool ok = true;
  for (auto& [expr, out] : items) {
    if (*expr) *out = eval(**expr);
    ok = ok && out->has_value();
  }
  return ok;
}

bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const double area2 = glm::length(glm::cross(e1, e2));
  return !(area2 > 1e-12 * glm::length(e1) * glm::length(e2));
}

// What eval_shape left in its `out`: for a reuse, the whole declared object; else the shape only.
struct ShapeResult {
  bool object = false;  // `out` holds the shape (or the reused object)
  bool ok = true;
  bool dropped = false;
};

ShapeResult eval_shape(Evaluator& ev, const ast::Object& obj, ObjectValue& target) {
  Diagnostics& diags = ev.diags();
  auto vec = [&](const ast::Expr& e) { return ev.vector(e); };
  auto flt = [&](const ast::Expr& e) { return ev.scalar(e); };
  auto shape_only = [&](const auto& s) {
    target.shape.emplace<std::decay_t<decltype(s)>>(s);
    ShapeResult r;
    r.object = true;
    return r;
  };
  auto failed = [] {
    ShapeResult r;
    r.ok = false;
    return r;
  };
  return std::visit(
      overloaded{
          [&](const ast::Sphere& s) -> ShapeResult {
            std::optional<Vec3> c;
            std::optional<double> r;
            bool ok = eval_all<Vec3>({{&s.center, &c}}, vec);
            ok &= eval_all<double>({{&s.radius, &r}}, flt);
            if (r && *r <= 0) {
              diags.error(s.radius->range,
                          fmt::format("the radius of a sphere must be positive, not {}", *r));
              ok = false;
            }
            if (!ok) return failed();
            return shape_only(ir::Sphere{*c, *r});
          },
          [&](const ast::Box& b) -> ShapeResult {
            std::optional<Vec3> c1, c2;
            if (!eval_all<Vec3>({{&b.corner1, &c1}, {&b.corner2, &c2}}, vec)) return failed();
            return shape_only(ir::Box{glm::min(*c1, *c2), glm::max(*c1, *c2)});
          },
          [&](const ast::Cylinder& c) -> ShapeResult {
            std::optional<Vec3> base, cap;
            std::optional<double> r;
            bool ok = eval_all<Vec3>({{&c.base, &base}, {&c.cap, &cap}}, vec);
            ok &= eval_all<double>({{&c.radius, &r}}, flt);
            if (r && *r <= 0) {
              diags.error(c.radius->range,
                          fmt::format("the radius of a cylinder must be positive, not {}", *r));
              ok = false;
            }
            if (base && cap && *base == *cap) {
              diags.error(obj.keyword_range, "the base and the cap of this cylinder are the same point")
                  .with_note(c.cap->range, "the cap is here");
              ok = false;
            }
            if (!ok) return failed();
            return shape_only(ir::Cylinder{*base, *cap, *r, false});
          },
          [&](const ast::Cone& c) -> ShapeResult {
            std::optional<Vec3> base, cap;
            std::optional<double> r0, r1;
            bool ok = eval_all<Vec3>({{&c.base, &base}, {&c.cap, &cap}}, vec);
            ok &= eval_all<double>({{&c.base_radius, &r0}, {&c.cap_radius, &r1}}, flt);
            if (r0 && *r0 < 0) {
              diags.error(c.base_radius->range,
                          fmt::format("the radius of a cone must not be negative, not {}", *r0));
              ok = false;
            }
            if (r1 && *r1 < 0) {
              diags.error(c.cap_radius->range,
                          fmt::format("the radius of a cone must not be negative, not {}", *r1));
              ok = false;
            }
            if (r0 && r1 && *r0 == 0 && *r1 == 0) {
              diags.error(obj.keyword_range, "both radii of this cone are zero");
              ok = false;
            }
            if (base && cap && *base == *cap) {
              diags.error(obj.keyword_range, "the base and the cap of this cone are the same point")
                  .with_note(c.cap->range, "the cap is here");
              ok = false;
            }
            if (!ok) return failed();
            if (*r0 == *r1) return shape_only(ir::Cylinder{*base, *cap, *r0, false});  // equal radii
            return shape_only(ir::Cone{*base, *r0, *cap, *r1, false});
          },
          [&](const ast::Plane& p) -> ShapeResult {
            std::optional<Vec3> n;
            std::optional<double> d;
            bool ok = eval_all<Vec3>({{&p.normal, &n}}, vec);
            ok &= eval_all<double>({{&p.distance, &d}}, flt);
            if (n && *n == Vec3(0.0)) {
              diags.error(p.normal->range, "the normal of a plane must not be zero");
              ok = false;
            }
            if (!ok) return failed();
            return shape_only(ir::Plane{glm::normalize(*n), *d});
          },
          [&](const ast::Quadric& q) -> ShapeResult {
            std::optional<Vec3> abc, def, ghi;
            std::optional<double> j;
            bool ok = eval_all<Vec3>({{&q.abc, &abc}, {&q.def, &def}, {&q.ghi, &ghi}}, vec);
            ok &= eval_all<double>({{&q.j, &j}}, flt);
            if (!ok) return failed();
            return shape_only(
                ir::Quadric{abc->x, abc->y, abc->z, def->x, def->y, def->z, ghi->x, ghi->y, ghi->z, *j});
          },
          [&](const ast::Triangle& t) -> ShapeResult {
            std::optional<Vec3> p[3];
            if (!eval_all<Vec3>({{&t.corners[0], &p[0]}, {&t.corners[1], &p[1]}, {&t.corners[2], &p[2]}},
                                vec))
              return failed();
            if (is_degenerate_triangle(*p[0], *p[1], *p[2])) {
              diags.warning(obj.keyword_range,
                            "degenerate triangle: its corners are on one line; it is dropped");
              ShapeResult r;
              r.dropped = true;
              return r;
            }
            return shape_only(ir::Triangle{{*p[0], *p[1], *p[2]}});
          },
          [&](const ast::SmoothTriangle& t) -> ShapeResult {
            std::optional<Vec3> p[3], n[3];
            bool ok = eval_all<Vec3>({{&t.corners[0], &p[0]},
                                      {&t.normals[0], &n[0]},
                                      {&t.corners[1], &p[1]},
                                      {&t.normals[1], &n[1]},
                                      {&t.corners[2], &p[2]},
                                      {&t.normals[2], &n[2]}},
                                     vec);
            for (int i = 0; i < 3; ++i) {
              if (n[i] && *n[i] == Vec3(0.0)) {
                diags.error(t.normals[i]->range, "the normal of a smooth_triangle corner must not be zero");
                ok = false;
              }
            }
            if (!ok) return failed();
            if (is_degenerate_triangle(*p[0], *p[1], *p[2])) {
              diags.warning(obj.keyword_range,
                            "degenerate triangle: its corners are on one line; it is dropped");
              ShapeResult r;
              r.dropped = true;
              return r;
            }
            return shape_only(
                ir::SmoothTriangle{{*p[0], *p[1], *p[2]},
                                   {glm::normalize(*n[0]), glm::normalize(*n[1]), glm::normalize(*n[2])}});
          },
          [&](const ast::ObjectRef& r) -> ShapeResult {
            const Symbol* s = ev.symbols().find(r.name.name);
            if (!s) {
              ev.symbols().report_undeclared(diags, r.name.name, r.name.range);
              return failed();
            }
            if (s->kind == Kind::Invalid) return failed();
            if (s->kind != Kind::Object) {
              ev.symbols().report_wrong_kind(diags, r.name.name, r.name.range, "an object", *s);
              return failed();
            }
            const auto& ptr = std::get<std::shared_ptr<const ObjectValue>>(s->value);
            ShapeResult out;
            if (!ptr) {
              out.dropped = true;  // a declared degenerate triangle
            } else {
              target = *ptr;
              out.object = true;
            }
            return out;
          },
          [&](const ast::ObjectWrap& w) -> ShapeResult {
            if (!w.inner) return failed();
            const ObjectStatus inner = eval_object_into(ev, *w.inner, target);
            ShapeResult out;
            out.ok = inner != ObjectStatus::Failed;
            out.dropped = inner == ObjectStatus::Dropped;
            out.object = inner == ObjectStatus::Ok;
            return out;
          },
      },
      obj.shape);
}

}  // namespace

ObjectStatus eval_object_into(Evaluator& ev, const ast::Object& obj, ObjectValue& out) {
  const ShapeResult shape = eval_shape(ev, obj, out);
  // The modifiers are evaluated even when the shape failed, so that their errors are reported
  // too, on a fresh object (a failed inner object may have left part of itself in `out`).
  if (!shape.object) out = ObjectValue{};
  bool ok = shape.ok;
  for (const ast::Modifier& m : obj.modifiers) {
    std::visit(overloaded{
                   [&](const ast::Pigment& p) { ok &= apply_pigment(ev, p, out.texture.pigment); },
                   [&](const ast::Finish& f) { ok &= apply_finish(ev, f, out.texture.finish); },
                   [&](const ast::Texture& t) {
                     // A texture{} starts from the default texture, not from the object's: POV-Ray
                     // layers it over the earlier one, which it hides unless it is transparent.
                     TextureValue tex;
                     ok &= apply_texture(ev, t, tex);
                     if (out.has_texture && (tex.pigment.colour.f != 0 || tex.pigment.colour.t != 0)) {
                       ev.diags().warning(
                           t.range,
                           "povc has no layered textures: this transparent texture replaces the "
                           "earlier one instead of being layered over it");
                     }
                     out.texture = tex;
                     out.has_texture = true;
                   },
                   [&](const ast::Interior& i) { ok &= apply_interior(ev, i, out.interior); },
                   [&](const ast::Transform& t) {
                     if (auto x = eval_transform(ev, t)) {
                       out.transform = then(out.transform, *x);
                     } else {
                       ok = false;
                     }
                   },
                   [&](const ast::OpenFlag& f) {
                     if (!shape.object) return;
                     if (auto* c = std::get_if<ir::Cylinder>(&out.shape)) {
                       c->open = true;
                     } else if (auto* k = std::get_if<ir::Cone>(&out.shape)) {
                       k->open = true;
                     } else {
                       ev.diags().warning(
                           f.range, fmt::format("'open' has no effect on a {}", ir_shape_name(out.shape)));
                     }
                   },
                   [&](const ast::NoShadowFlag&) { out.no_shadow = true; },
               },
               m);
  }
  if (!ok) return ObjectStatus::Failed;
  if (shape.dropped) return ObjectStatus::Dropped;
  out.origin = obj.range;
  return ObjectStatus::Ok;
}

ObjectResult eval_object(Evaluator& ev, const ast::Object& obj) {
  ObjectResult result;
  ObjectValue& out = result.object.emplace();
  const ObjectStatus status = eval_object_into(ev, obj, out);
  if (status != ObjectStatus::Ok) result.object.reset();
  result.dropped = status == ObjectStatus::Dropped;
  return result;
}

bool is_finite(const ir::Shape& shape) {
  return !std::holds_alternative<ir::Plane>(shape) && !std::holds_alternative<ir::Quadric>(shape);
}

}  // namespace povc::lower
