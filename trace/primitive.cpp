#include "trace/primitive.h"

#include <algorithm>

#include "trace/lighting.h"

namespace povc::trace {
namespace {

// Shapes intersected in their own object space just take the object's transform.
void use_object_space(Primitive& p, const ir::Transform& xf) {
  p.transformed = !xf.identity;
  p.local.to_shape = Affine::from(xf.to_local);
}

// Cylinders and cones: world -> object -> canonical.
void use_canonical_space(Primitive& p, const ir::Transform& xf, const Affine& canonical_to_object) {
  const Affine to_local = xf.identity ? Affine{} : Affine::from(xf.to_local);
  p.transformed = true;
  p.local.to_shape = compose(inverse(canonical_to_object), to_local);
}

struct Builder {
  Primitive& p;
  const ir::Transform& xf;
  SmoothNormals* smooth;

  void operator()(const ir::Sphere& s) {
    p.kind = ShapeKind::Sphere;
    p.local.sphere = SphereShape{s.center, s.radius};
    p.degenerate = !(s.radius > 0);
    use_object_space(p, xf);
  }
  void operator()(const ir::Box& b) {
    p.kind = ShapeKind::Box;
    p.local.box = BoxShape{glm::min(b.lo, b.hi), glm::max(b.lo, b.hi)};
    use_object_space(p, xf);
  }
  void operator()(const ir::Cylinder& c) {
    Affine frame;
    p.degenerate = !cylinder_frame(c.base, c.cap, c.radius, frame) || !(c.radius > 0);
    p.kind = ShapeKind::Cylinder;
    p.local.cylinder = CylinderShape{!c.open};
    if (!p.degenerate) use_canonical_space(p, xf, frame);
  }
  void operator()(const ir::Cone& c) {
    Affine frame;
    double dist = 0;
    switch (cone_frame(c.base, c.base_radius, c.cap, c.cap_radius, frame, dist)) {
      case ConeForm::Degenerate: p.degenerate = true; return;
      case ConeForm::Cylinder:
        p.kind = ShapeKind::Cylinder;
        p.local.cylinder = CylinderShape{!c.open};
        break;
      case ConeForm::Cone:
        p.kind = ShapeKind::Cone;
        p.local.cone = ConeShape{dist, !c.open};
        break;
    }
    use_canonical_space(p, xf, frame);
  }
  void operator()(const ir::Plane& s) {
    // Folded into world space: the normal by the inverse transpose, a point on the plane by the map.
    PlaneShape plane{s.normal, s.distance};
    if (!xf.identity) {
      const Affine to_world = Affine::from(xf.to_world);
      const Vec3 n = glm::transpose(Mat3(xf.to_local)) * s.normal;
      const Vec3 on_plane = to_world.point(s.normal * (s.distance / glm::dot(s.normal, s.normal)));
      plane.normal = glm::normalize(n);
      plane.distance = glm::dot(plane.normal, on_plane);
    } else {
      const double len = glm::length(s.normal);
      plane.normal = s.normal / len;  // IR normals are unit already; this keeps a stray one honest
      plane.distance = s.distance / len;
    }
    p.kind = ShapeKind::Plane;
    p.plane = plane;
    p.finite = false;
  }
  void operator()(const ir::Quadric& q) {
    p.kind = ShapeKind::Quadric;
    p.local.quadric = q;
    p.finite = false;
    use_object_space(p, xf);
  }
  void operator()(const ir::Triangle& t) {
    const Affine to_world = xf.identity ? Affine{} : Affine::from(xf.to_world);
    TriangleShape s = make_triangle(to_world.point(t.p[0]), to_world.point(t.p[1]), to_world.point(t.p[2]));
    p.degenerate = s.degenerate;
    p.kind = ShapeKind::Triangle;
    p.triangle = s;
  }
  void operator()(const ir::SmoothTriangle& t) {
    const Affine to_world = xf.identity ? Affine{} : Affine::from(xf.to_world);
    const Mat3 normals = xf.identity ? Mat3(1.0) : glm::transpose(Mat3(xf.to_local));
    SmoothTriangleShape s =
        make_smooth_triangle(to_world.point(t.p[0]), to_world.point(t.p[1]), to_world.point(t.p[2]),
                             normals * t.n[0], normals * t.n[1], normals * t.n[2]);
    p.degenerate = s.flat.degenerate;
    p.kind = ShapeKind::SmoothTriangle;
    p.triangle = s.flat;
    if (smooth) *smooth = s.normals;
  }
  void operator()(const ir::ModelRef& m) {
    p.kind = ShapeKind::Model;
    p.local.model = ModelShape{m.get()};
    p.finite = ir::is_bounded(m->bounds());
    use_object_space(p, xf);
  }
  void operator()(const ir::Csg&) {
    // Its children carry the whole transforms; World links the node (and decides its opacity).
    p.kind = ShapeKind::Csg;
    p.csg = CsgShape{};
  }
};

}  // namespace

Primitive make_primitive(const ir::Object& object, uint32_t index, SmoothNormals* smooth) {
  Primitive p;
  p.object = index;
  p.casts_shadow = !object.no_shadow;
  p.hidden = object.flags & (ir::kNoImage | ir::kNoReflection);
  p.opaque = filter_colour(object.pigment) == Vec3(0.0);
  p.inverted = object.inverse;
  std::visit(Builder{p, object.transform.get(), smooth}, object.shape);
  return p;
}

}  // namespace povc::trace
