#include "trace/world.h"

#include <algorithm>
#include <utility>

#include "trace/parallel.h"
#include "trace/pattern.h"
#include "trace/texture.h"

namespace povc::trace {

namespace {
// Both passes share the objects out among the threads; below this many a thread, fewer.
constexpr uint32_t kPerThread = 8192;
}  // namespace

World::World(const ir::Scene& scene, int threads) {
  // Threads only if one of the build's loops can share its work out.
  Workers workers(scene.objects.size() >= std::min(kPerThread, Bvh::kParallelItems) ? threads : 1);
  build(scene, workers);
}

World::World(const ir::Scene& scene, Workers& workers) { build(scene, workers); }

void World::build(const ir::Scene& scene, Workers& workers) {
  auto primitive = [&](uint32_t k, SmoothNormals* smooth = nullptr) {
    Primitive p = make_primitive(scene.objects[k], k, smooth);
    if (scene.objects[k].texture != ir::kNoTexture)
      p.opaque = !texture_may_transmit(scene, scene.objects[k].texture);
    else if (scene.objects[k].pigment.pattern != ir::kNoPattern)
      p.opaque = !may_transmit(scene, scene.objects[k].pigment);
    return p;
  };
  const auto n = static_cast<uint32_t>(scene.objects.size());
  // First pass: where each object goes (the hierarchy, the infinite list, or nowhere). The
  // primitives are made again afterwards, straight into their final order, so no second copy
  // of them is ever held; the hierarchy's build asks for each object's box as it needs it.
  enum Place : uint8_t { kInHierarchy, kInfinite, kDegenerate, kPart };
  std::vector<uint8_t> place(n);
  iors_.resize(n);
  std::vector<uint32_t> finite, infinite, degenerate;
  {
    std::vector<uint8_t> transparent(static_cast<size_t>(workers.size()), 0);
    parallel_parts(workers, n, kPerThread, [&](uint32_t begin, uint32_t end, int part) {
      for (uint32_t k = begin; k < end; ++k) {
        const Primitive p = primitive(k);
        iors_[k] = ir::finish_of(scene, scene.objects[k]).ior;
        if (scene.objects[k].part) {
          place[k] = kPart;
          if (p.casts_shadow && !p.opaque) transparent[part] = 1;  // a node it belongs to may cast
          continue;
        }
        if (p.degenerate) {
          place[k] = kDegenerate;
          continue;
        }
        if (p.casts_shadow && !p.opaque) transparent[part] = 1;
        if (p.finite && scene.objects[k].finite) {
          place[k] = kInHierarchy;
        } else {
          place[k] = kInfinite;
        }
      }
    });
    transparent_casters_ = std::find(transparent.begin(), transparent.end(), 1) != transparent.end();
    for (uint32_t k = 0; k < n; ++k)
      (place[k] == kInHierarchy ? finite : place[k] == kInfinite ? infinite : degenerate).push_back(k);
    // The box is ours, not lower/'s copy, so the hierarchy always matches the intersection code.
    bvh_.build([&](uint32_t k) { return ir::world_bounds(scene, k); }, finite, workers);
  }

  // Second pass: the primitives in their final order, the finite ones in the hierarchy's item
  // order (a leaf's objects sit together), then the infinite ones, then the CSG parts and the
  // degenerate ones (never hit alone; kept so every object has one). Each thread makes its own
  // part in place.
  std::vector<uint32_t> object_at;  // the object behind each primitive
  object_at.reserve(n);
  for (uint32_t item : bvh_.order()) object_at.push_back(finite[item]);
  for (uint32_t k : infinite) {
    unbounded_.push_back(static_cast<uint32_t>(object_at.size()));
    object_at.push_back(k);
  }
  object_at.insert(object_at.end(), degenerate.begin(), degenerate.end());
  // Only now, with the hierarchy's build arrays freed: the process's allocator hands their pages
  // (and the scene text's) on to this one, so the primitives take little fresh memory.
  prims_.resize(n);
  // Smooth triangles' normals, per part, with the primitive each belongs to.
  std::vector<std::vector<std::pair<uint32_t, SmoothNormals>>> normals(static_cast<size_t>(workers.size()));
  parallel_parts(workers, n, kPerThread, [&](uint32_t begin, uint32_t end, int part) {
    for (uint32_t i = begin; i < end; ++i) {
      SmoothNormals sn;
      prims_[i] = primitive(object_at[i], &sn);
      if (prims_[i].kind == ShapeKind::SmoothTriangle) normals[part].emplace_back(i, sn);
    }
  });
  for (const auto& list : normals)
    for (const auto& [i, sn] : list) {
      prims_[i].smooth = static_cast<uint32_t>(smooth_.size());
      smooth_.push_back(sn);
    }
  link_csg(scene, object_at);
}

void World::link_csg(const ir::Scene& scene, const std::vector<uint32_t>& object_at) {
  const auto n = static_cast<uint32_t>(object_at.size());
  medium_.resize(n);
  for (uint32_t k = 0; k < n; ++k) medium_[k] = k;
  for (const auto& [object, medium] : scene.shared_media) medium_[object] = medium_[medium];
  size_t nodes = 0;
  for (const Primitive& p : prims_) nodes += p.kind == ShapeKind::Csg;
  if (nodes == 0) return;
  std::vector<uint32_t> prim_of(n);
  for (uint32_t i = 0; i < n; ++i) prim_of[object_at[i]] = i;
  csg_nodes_.reserve(nodes);
  for (uint32_t i = 0; i < n; ++i) {
    Primitive& p = prims_[i];
    if (p.kind != ShapeKind::Csg) continue;
    const auto& csg = std::get<ir::Csg>(scene.objects[p.object].shape);
    CsgNode& node = csg_nodes_.emplace_back();
    node.op = csg.op;
    node.prims = prims_.data();
    for (uint32_t c : csg.children) node.children.push_back(prim_of[c]);
    for (uint32_t c : csg.clips) node.clips.push_back(prim_of[c]);
    for (uint32_t c : csg.bounds) node.bounds.push_back(prim_of[c]);
    p.csg.node = &node;
  }
  // A node blocks light outright only if every child does; its children's medium is the
  // topmost node's. Both walk down from each top-level node.
  auto walk = [&](auto& self, uint32_t prim, uint32_t medium) -> bool {
    Primitive& p = prims_[prim];
    medium_[p.object] = medium;
    if (p.kind != ShapeKind::Csg) return p.opaque;
    bool opaque = true;
    for (uint32_t c : p.csg.node->children) opaque &= self(self, c, medium);
    for (uint32_t c : p.csg.node->clips) self(self, c, medium);
    for (uint32_t c : p.csg.node->bounds) self(self, c, medium);
    p.opaque = opaque;
    return opaque;
  };
  for (uint32_t i = 0; i < n; ++i)
    if (prims_[i].kind == ShapeKind::Csg && !scene.objects[prims_[i].object].part)
      walk(walk, i, medium_[prims_[i].object]);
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
  return {ray.at(hit.local.t), world_normal(p, ray, hit.local, smooth_.data()), p.object,
          medium_[p.object], hit.local.t};
}

InteriorStack World::containing(const Vec3& point) const {
  // Only the objects tested on every ray and those whose box in the hierarchy holds the point can
  // contain it (the box, with the tree's padding, covers every point the inside test accepts).
  std::vector<uint32_t> near(unbounded_);
  bvh_.items_around(point, [&](uint32_t k) { near.push_back(k); });
  // POV-Ray lists the infinite objects first, then the finite ones, each in scene order; the
  // order decides which object a ray leaves "into" when it crosses a surface.
  std::sort(near.begin(), near.end(),
            [&](uint32_t a, uint32_t b) { return prims_[a].object < prims_[b].object; });
  InteriorStack stack;
  for (bool infinite : {true, false})
    for (uint32_t k : near) {
      const Primitive& p = prims_[k];
      if (p.finite != infinite && inside(p, point)) stack.push(p.object);
    }
  return stack;
}

}  // namespace povc::trace
