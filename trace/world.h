// The scene as the tracer sees it: the primitives, the BVH over the finite ones and the list of
// infinite ones (tested on every ray). Read-only once built, shared by all threads.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "trace/bvh.h"
#include "trace/csg.h"
#include "trace/hit.h"
#include "trace/interior_stack.h"
#include "trace/ir.h"
#include "trace/primitive.h"
#include "trace/render.h"
#include "trace/uninitialised.h"

namespace povc::trace {

inline constexpr double kNoCrossing = std::numeric_limits<double>::infinity();

// The nearest crossing found: which primitive, and the shape's own report.
struct SurfaceHit {
  uint32_t prim = 0;  // index into World::primitives()
  ShapeHit local;
};

class World {
 public:
  // Built on up to `threads` threads (0: one per core).
  explicit World(const ir::Scene& scene, int threads = 0);
  // Built on the threads of `workers`.
  World(const ir::Scene& scene, Workers& workers);
  // CSG nodes point into the primitives: a World stays where it was built.
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  std::span<const Primitive> primitives() const { return prims_; }
  const std::vector<double>& iors() const { return iors_; }
  const Bvh& bvh() const { return bvh_; }
  // Whether any object lets light through (then shadow rays must collect filter colours).
  bool has_transparent_shadow_casters() const { return transparent_casters_; }

  // The nearest crossing with tmin < t < tmax, over all objects but those hidden from the ray
  // (`ray_is`: ir::kNoImage for an image ray, ir::kNoReflection for a reflected one).
  bool nearest(const Ray& ray, double tmin, double tmax, SurfaceHit& hit, RenderStats& stats,
               uint8_t ray_is = 0) const {
    return nearest_if<false>(ray, tmin, tmax, hit, stats, ray_is);
  }
  // The same over the objects that cast shadows.
  bool nearest_shadow_caster(const Ray& ray, double tmin, double tmax, SurfaceHit& hit,
                             RenderStats& stats) const {
    return nearest_if<true>(ray, tmin, tmax, hit, stats);
  }
  // Whether an opaque shadow caster crosses the ray within (tmin, tmax); if so, `blocker` says
  // which. A hint (a blocker found before, or kNone) is tried first: neighbouring shadow rays are
  // mostly blocked by the same object (POV-Ray's shadow cache).
  static constexpr uint32_t kNone = 0xFFFFFFFF;
  bool blocked(const Ray& ray, double tmin, double tmax, uint32_t hint, uint32_t& blocker,
               RenderStats& stats) const;

  // The transparent shadow casters whose boxes a shadow ray enters: the only objects its walk
  // from crossing to crossing can meet, so the walk tests these instead of traversing the BVH
  // again at every crossing. Too many, and the walk traverses as before.
  struct ShadowCandidates {
    static constexpr int kMax = 48;
    uint32_t prim[kMax];
    int count = 0;
    bool overflow = false;
  };
  // As blocked(), and fills `candidates` in the same traversal.
  bool blocked_collecting(const Ray& ray, double tmin, double tmax, uint32_t hint, uint32_t& blocker,
                          ShadowCandidates& candidates, RenderStats& stats) const;
  // The distance of primitive k's nearest crossing with tmin < t < tmax, or kNoCrossing; `leaf`
  // is the primitive crossed (k, or a CSG node's child).
  double first_crossing(uint32_t k, const Ray& ray, double tmin, double tmax, uint32_t& leaf,
                        RenderStats& stats) const {
    ++stats.object_tests;
    ShapeHit h;
    if (!intersect(prims_[k], ray, tmin, tmax, h)) return kNoCrossing;
    leaf = leaf_of(k, h);
    return h.t;
  }

  // Every crossing of primitive k along the ray, nearest first, if its shape lists them all at
  // once (then one test serves a whole shadow walk); else -1, and first_crossing() it is.
  int listed_crossings(uint32_t k, const Ray& ray, ShapeHit out[kMaxListedCrossings],
                       RenderStats& stats) const {
    const int n = crossings(prims_[k], ray, out);
    if (n >= 0) ++stats.object_tests;
    return n;
  }

  Hit record(const Ray& ray, const SurfaceHit& hit) const;

  // The objects whose inside contains p: a camera ray's starting media, bottom to top.
  InteriorStack containing(const Vec3& p) const;

 private:
  void build(const ir::Scene& scene, Workers& workers);
  // The CSG nodes linked to their children's primitives, their opacity and the objects' media.
  void link_csg(const ir::Scene& scene, const std::vector<uint32_t>& object_at);
  uint32_t leaf_of(uint32_t k, const ShapeHit& h) const {
    return prims_[k].kind == ShapeKind::Csg ? h.leaf : k;
  }
  template <bool kShadow>
  bool nearest_if(const Ray& ray, double tmin, double tmax, SurfaceHit& hit, RenderStats& stats,
                  uint8_t ray_is = 0) const;
  // The any-hit search both blocked() forms share: the hint first, then the infinite objects,
  // then the hierarchy; test(k, limit) says whether primitive k blocks the ray.
  template <class Test>
  bool any_blocker(const Ray& ray, double tmin, double tmax, uint32_t hint, RenderStats& stats,
                   Test&& test) const;

  // The finite primitives first, in the BVH's item order (a leaf's objects sit together), then
  // the infinite ones.
  std::vector<Primitive, UninitialisedAllocator<Primitive>> prims_;
  std::vector<SmoothNormals> smooth_;  // smooth triangles' normals (Primitive::smooth)
  std::vector<double> iors_;           // per object, for the interior stack
  // Per object, the object whose medium a ray crossing it enters or leaves: a CSG node's
  // children's is the topmost node's (the whole node is one interior), any other's its own.
  std::vector<uint32_t> medium_;
  std::vector<CsgNode> csg_nodes_;  // sized once: primitives point at them
  std::vector<uint32_t> unbounded_;    // infinite primitives
  Bvh bvh_;
  bool transparent_casters_ = false;
};

template <bool kShadow>
bool World::nearest_if(const Ray& ray, double tmin, double tmax, SurfaceHit& hit, RenderStats& stats,
                       uint8_t ray_is) const {
  bool found = false;
  ShapeHit h;
  auto test = [&](uint32_t k, double& best) {
    const Primitive& p = prims_[k];
    if (kShadow && !p.casts_shadow) return false;
    if (p.hidden & ray_is) return false;
    ++stats.object_tests;
    if (intersect(p, ray, tmin, best, h)) {
      best = h.t;
      hit = {leaf_of(k, h), h};
      found = true;
    }
    return false;
  };
  double best = tmax;
  for (uint32_t k : unbounded_) test(k, best);
  bvh_.traverse(ray, tmin, best, stats.box_tests, test);
  return found;
}

}  // namespace povc::trace
