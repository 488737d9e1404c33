// Recursive ray tracing: the colour seen along a ray (docs/SEMANTICS.md: local lighting, shadows,
// reflection, transmission, recursion). One Tracer per thread; it owns only its statistics.
#pragma once

#include <vector>

#include "trace/hit.h"
#include "trace/interior_stack.h"
#include "trace/ir.h"
#include "trace/ray.h"
#include "trace/render.h"
#include "trace/world.h"

namespace povc::trace {

enum class RayKind { Camera, Reflected, Refracted };

class Tracer {
 public:
  Tracer(const ir::Scene& scene, const World& world);

  // A camera ray: generation 1, weight 1, starting inside every object containing the camera.
  Vec3 camera_ray(const Ray& ray) { return trace(ray, camera_media_, 0, false, 1.0, RayKind::Camera); }

  // A ray spawned from a ray of generation parent_level. A `continued` ray (straight through a
  // surface with eta = 1) keeps its parent's generation, but like POV-Ray it is still not traced
  // once the parent is at the maximum depth. Rays below the weight threshold are not traced
  // either; both give black.
  Vec3 trace(const Ray& ray, const InteriorStack& media, int parent_level, bool continued, double weight,
             RayKind kind);

  // The colour at a hit: local lighting plus whatever is transmitted and reflected.
  Vec3 shade(const Ray& ray, const Hit& hit, const InteriorStack& media, int level, double weight);

  // The colour of light number `light` as it arrives at `point` from `to_light` (unit) at
  // `distance`: black if an opaque object is in the way, else filtered by every transparent
  // surface crossed.
  Vec3 light_arriving(size_t light, const Vec3& point, const Vec3& to_light, double distance);

  const InteriorStack& camera_media() const { return camera_media_; }
  RenderStats& stats() { return stats_; }

 private:
  // What a primitive's surface lets through (its object's pigment's filter colour).
  Vec3 filter_of(uint32_t prim) const;

  const ir::Scene& scene_;
  const World& world_;
  InteriorStack camera_media_;
  std::vector<uint32_t> last_blocker_;  // per light: the object that last shadowed it (a hint only)
  RenderStats stats_;
};

}  // namespace povc::trace
