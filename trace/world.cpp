#include "trace/world.h"

namespace povc::trace {

World::World(const ir::Scene& scene) {
  static const ir::Material kDefault;  // only if lower/ left a dangling index
  auto primitive = [&](uint32_t k, SmoothNormals* smooth = nullptr) {
    const ir::Object& o = scene.objects[k];
    return make_primitive(o, k, o.material < scene.materials.size() ? scene.materials[o.material] : kDefault,
                          smooth);
  };
  // First pass: which objects go into the hierarchy, and their boxes. The primitives are made
  // again afterwards, straight into their final order, so no second copy of them is ever held.
  iors_.reserve(scene.objects.size());
  std::vector<uint32_t> finite, infinite, degenerate;
  {
    std::vector<ir::Aabb> boxes;
    for (uint32_t k = 0; k < scene.objects.size(); ++k) {
      const Primitive p = primitive(k);
      iors_.push_back(p.ior);
      if (p.degenerate) {
        degenerate.push_back(k);
        continue;
      }
      if (p.casts_shadow && !p.opaque) transparent_casters_ = true;
      // The box is ours, not lower/'s copy, so the hierarchy always matches the intersection code.
      if (p.finite && scene.objects[k].finite) {
        boxes.push_back(ir::world_bounds(scene.objects[k]));
        finite.push_back(k);
      } else {
        infinite.push_back(k);
      }
    }
    bvh_.build(boxes);
  }
  prims_.reserve(scene.objects.size());
  auto add = [&](uint32_t k) {
    SmoothNormals normals;
    prims_.push_back(primitive(k, &normals));
    if (prims_.back().kind == ShapeKind::SmoothTriangle) {
      prims_.back().smooth = static_cast<uint32_t>(smooth_.size());
      smooth_.push_back(normals);
    }
  };
  for (uint32_t item : bvh_.order()) add(finite[item]);
  for (uint32_t k : infinite) {
    unbounded_.push_back(static_cast<uint32_t>(prims_.size()));
    add(k);
  }
  for (uint32_t k : degenerate) add(k);  // never hit; kept so every object has one
  scene_order_.resize(prims_.size());
  for (uint32_t k = 0; k < prims_.size(); ++k) scene_order_[prims_[k].object] = k;
}

template <class Test>
bool World::any_blocker(const Ray& ray, double tmin, double tmax, uint32_t hint, RenderStats& stats,
                        Test&& test) const {
  double limit = tmax;
  if (hint != kNone && test(hint, limit)) return true;
  for (uint32_t k : unbounded_)
    if (k != hint && test(k, limit)) return true;
  bool hit = false;
  bvh_.traverse<false>(ray, tmin, limit, stats.box_tests,
                       [&](uint32_t k, double& l) { return hit = test(k, l); });
  return hit;
}

bool World::blocked(const Ray& ray, double tmin, double tmax, uint32_t hint, uint32_t& blocker,
                    RenderStats& stats) const {
  ShapeHit h;
  return any_blocker(ray, tmin, tmax, hint, stats, [&](uint32_t k, double& limit) {
    const Primitive& p = prims_[k];
    if (!p.casts_shadow || !p.opaque) return false;
    ++stats.object_tests;
    if (!intersect(p, ray, tmin, limit, h)) return false;
    blocker = k;
    return true;
  });
}

bool World::blocked_collecting(const Ray& ray, double tmin, double tmax, uint32_t hint, uint32_t& blocker,
                               ShadowCandidates& candidates, RenderStats& stats) const {
  ShapeHit h;
  // The hint goes first only if opaque: a transparent one is collected where the walk finds it.
  if (hint != kNone && !prims_[hint].opaque) hint = kNone;
  return any_blocker(ray, tmin, tmax, hint, stats, [&](uint32_t k, double& limit) {
    const Primitive& p = prims_[k];
    if (!p.casts_shadow) return false;
    if (!p.opaque) {
      if (candidates.count < ShadowCandidates::kMax)
        candidates.prim[candidates.count++] = k;
      else
        candidates.overflow = true;
      return false;
    }
    ++stats.object_tests;
    if (!intersect(p, ray, tmin, limit, h)) return false;
    blocker = k;
    return true;
  });
}

Hit World::record(const Ray& ray, const SurfaceHit& hit) const {
  const Primitive& p = prims_[hit.prim];
  return {ray.at(hit.local.t), world_normal(p, ray, hit.local, smooth_.data()), p.object, p.material,
          hit.local.t};
}

InteriorStack World::containing(const Vec3& point) const {
  // POV-Ray lists the infinite objects first, then the finite ones, each in scene order; the
  // order decides which object a ray leaves "into" when it crosses a surface.
  InteriorStack stack;
  for (bool infinite : {true, false})
    for (uint32_t k : scene_order_) {
      const Primitive& p = prims_[k];
      if (p.finite != infinite && inside(p, point)) stack.push(p.object);
    }
  return stack;
}

}  // namespace povc::trace
