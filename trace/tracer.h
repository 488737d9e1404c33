// Recursive ray tracing: the colour seen along a ray (docs/SEMANTICS.md: local lighting, shadows,
// reflection, transmission, recursion). One Tracer per thread; it owns only its statistics.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "trace/hit.h"
#include "trace/interior_stack.h"
#include "trace/ir.h"
#include "trace/light.h"
#include "trace/ray.h"
#include "trace/render.h"
#include "trace/world.h"

namespace povc::trace {

enum class RayKind { Camera, Reflected, Refracted };

// What a ray has been, as POV-Ray's ray flags: a refracted ray stays a reflected one after a
// reflection and the other way round (which objects it sees depends on both).
struct RayPath {
  bool primary = true;
  bool reflected = false;
  bool refracted = false;
};

// The deepest a ray tree goes, whatever ir::Settings::max_depth says: POV-Ray's own limit on
// max_trace_level.
inline constexpr int kMaxTraceDepth = 256;
// The most rays the tracer follows one inside the other. It recurses once a ray, and a ray
// straight through a surface (eta = 1) keeps its generation, so the depth alone does not bound
// the recursion: a ray through 20,000 nested glass spheres of ior 1 is 40,000 rays deep. This
// bounds the tracer's stack (trace_tracer.cpp measures what it takes); a thread with a smaller
// stack stops short of its end instead.
inline constexpr int kMaxRayNesting = 1024;

// What a render hears from a tracer as it goes.
struct TraceWatch {
  static constexpr uint32_t kTickRays = 1u << 16;
  const std::atomic<bool>* stop = nullptr;  // once set, every ray is black (seen within a tick)
  std::function<void()> tick;               // called every kTickRays rays, on the tracing thread
};

class Tracer {
 public:
  Tracer(const ir::Scene& scene, const World& world, TraceWatch watch = {});

  // A camera ray: generation 1, weight 1, starting inside every object containing the camera.
  // A ray of direction 0 (a camera's point outside its picture) is black.
  Vec3 camera_ray(const Ray& ray) {
    if (ray.direction == Vec3(0.0)) return Vec3(0.0);
    return trace(ray, camera_media_, 0, false, 1.0, RayKind::Camera, 0);
  }

  // A ray spawned from a ray of generation parent_level. A `continued` ray (straight through a
  // surface with eta = 1) keeps its parent's generation, but like POV-Ray it is still not traced
  // once the parent is at the maximum depth. Rays below the weight threshold are not traced
  // either, nor a ray kMaxRayNesting deep or without room on the stack, nor any ray once
  // TraceWatch::stop is seen (looked at every kTickRays rays); all give black. A ray with a NaN
  // (an overflow upstream) meets nothing: it sees the background.
  // `nesting`: how many rays this one is inside of (0 for a camera ray).
  Vec3 trace(const Ray& ray, const InteriorStack& media, int parent_level, bool continued, double weight,
             RayKind kind, int nesting);

  // The colour at a hit: local lighting plus whatever is transmitted and reflected.
  Vec3 shade(const Ray& ray, const Hit& hit, const InteriorStack& media, int level, double weight,
             int nesting);

  // The colour of light number `light` as it arrives at `point` from `to_light` (unit) at
  // `distance`: black if an opaque object is in the way, else filtered by every transparent
  // surface crossed.
  // `colour`: the light's colour as it leaves the light towards the point (after a spotlight's
  // cone and fading).
  Vec3 light_arriving(size_t light, const Vec3& point, const Vec3& to_light, double distance,
                      const Vec3& colour);
  Vec3 light_arriving(size_t light, const Vec3& point, const Vec3& to_light, double distance) {
    return light_arriving(light, point, to_light, distance, scene_.lights[light].color);
  }
  // The same for an area light: the average of its samples, as POV-Ray subdivides its grid.
  // `centre`: the ray to the light's centre.
  Vec3 area_light_arriving(size_t light, const Vec3& point, const LightRay& centre, const Vec3& colour);

  const InteriorStack& camera_media() const { return camera_media_; }
  RenderStats& stats() { return stats_; }

 private:
  // Every TraceWatch::kTickRays rays: false once the render is to stop.
  bool tick();
  // What a primitive's surface lets through (its object's pigment's filter colour).
  Vec3 filter_of(uint32_t prim, const Ray& ray, double t) const;

  // An object with a layered or patterned texture (ir::Texture), shaded as POV-Ray 3.7's
  // ComputeOneTextureColour and ComputeLightedTexture do (trace/texture_shade.cpp).
  struct TextureShading;
  Vec3 shade_texture(const Ray& ray, const Hit& hit, const InteriorStack& media, int level, double weight,
                     int nesting);
  // Texture number `index` at the point `q` of the space it is evaluated in.
  Vec3 texture_colour(TextureShading& ts, uint32_t index, const Vec3& q);
  // A texture's layers, lit one by one, then what they let through and reflect.
  Vec3 layers_colour(TextureShading& ts, const ir::Texture& texture, const Vec3& q);
  // The normal of a layer whose normal pattern is normals[index], through the texture patterns
  // the point went through.
  Vec3 layer_normal(const TextureShading& ts, uint32_t index, const Vec3& q) const;
  // Light number k as it arrives at the point, shadows included, computed once per point.
  Vec3 light_at(TextureShading& ts, size_t k, const LightRay& r, const Vec3& colour);
  Vec3 area_subset(size_t light, const Vec3& point, const Vec3& colour, const Vec3& a1, const Vec3& a2,
                   int u1, int v1, int u2, int v2, int level);

  const ir::Scene& scene_;
  const World& world_;
  int max_depth_;  // the scene's, at most kMaxTraceDepth; 0 once stopped
  // No ray is traced with the stack below this address: kMaxRayNesting rays take some 1 MiB,
  // more than a thread has under a small stack limit (ulimit -s).
  uintptr_t stack_floor_ = 0;
  TraceWatch watch_;
  uint32_t until_tick_ = TraceWatch::kTickRays;
  InteriorStack camera_media_;
  std::vector<uint32_t> last_blocker_;  // per light: the object that last shadowed it (a hint only)
  RenderStats stats_;
  RayPath path_;
  // The turbulence that varies an irid film's thickness at p (0 without one).
  double irid_noise(const ir::Finish& finish, const Vec3& p) const;  // the ray being shaded: its children's paths start from it
  std::vector<Vec3> area_grid_;  // an area light's samples at the point being shaded
  std::vector<char> area_done_;
};

}  // namespace povc::trace
