#include "trace/tracer.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "ast/stack_limit.h"
#include "trace/lighting.h"
#include "trace/pattern.h"
#include "trace/refraction.h"

namespace povc::trace {
namespace {

bool is_black(const Vec3& c) {
  return std::abs(c.x) <= kEpsilon && std::abs(c.y) <= kEpsilon && std::abs(c.z) <= kEpsilon;
}

// Below this many nested rays there is room on any stack the tracer runs on.
constexpr int kStackCheckNesting = 16;

// What a thread keeps free at the bottom of its stack below the last ray: the frames of a ray's
// leaf calls (the BVH walk takes 7 KB, the shadow walk 2 KB; several times that under the
// address sanitizer) and of a signal handler.
#if defined(__SANITIZE_ADDRESS__)
constexpr uintptr_t kStackReserve = uintptr_t{512} << 10;
#else
constexpr uintptr_t kStackReserve = uintptr_t{64} << 10;
#endif

}  // namespace

Tracer::Tracer(const ir::Scene& scene, const World& world, TraceWatch watch)
    : scene_(scene),
      world_(world),
      max_depth_(std::min(scene.settings.max_depth, kMaxTraceDepth)),
      stack_floor_(stack_floor(kStackReserve)),
      watch_(std::move(watch)),
      camera_media_(world.containing(scene.camera.location)),
      last_blocker_(scene.lights.size(), World::kNone) {}

bool Tracer::tick() {
  until_tick_ = TraceWatch::kTickRays;
  if (watch_.stop && watch_.stop->load(std::memory_order_relaxed)) {
    max_depth_ = 0;  // every ray from now on is black
    return false;
  }
  if (watch_.tick) watch_.tick();
  return true;
}

Vec3 Tracer::trace(const Ray& ray, const InteriorStack& media, int parent_level, bool continued,
                   double weight, RayKind kind, int nesting) {
  const ir::Settings& s = scene_.settings;
  if (parent_level >= max_depth_ || weight < s.min_weight) return Vec3(0.0);
  // The stack is looked at only once rays are nested a few deep: most never are.
  if (nesting >= kStackCheckNesting && (nesting >= kMaxRayNesting || stack_here() < stack_floor_))
    return Vec3(0.0);
  if (--until_tick_ == 0 && !tick()) return Vec3(0.0);
  switch (kind) {
    case RayKind::Camera: ++stats_.camera_rays; break;
    case RayKind::Reflected: ++stats_.reflected_rays; break;
    case RayKind::Refracted: ++stats_.refracted_rays; break;
  }
  SurfaceHit found;
  if (!world_.nearest(ray, kMinHitDistance, kMaxDistance, found, stats_)) {
    const Vec3 sky = scene_.sky.pigments.empty() ? s.background : sky_colour(scene_, ray.direction);
    if (scene_.fogs.empty()) return sky;
    return apply_fogs(scene_.fogs, ray.origin, ray.direction, kMaxDistance, sky);
  }
  const int level = continued ? parent_level : parent_level + 1;
  const Hit hit = world_.record(ray, found);
  const Vec3 colour = shade(ray, hit, media, level, weight, nesting);
  if (scene_.fogs.empty()) return colour;
  return apply_fogs(scene_.fogs, ray.origin, ray.direction, hit.distance, colour);
}

Vec3 Tracer::shade(const Ray& ray, const Hit& hit, const InteriorStack& media, int level, double weight,
                   int nesting) {
  const ir::Object& object = scene_.objects[hit.object];
  const ir::Finish& finish = ir::finish_of(scene_, object);
  const ir::Settings& s = scene_.settings;
  const Vec3& d = ray.direction;
  const Vec3& p = hit.point;
  ir::Pigment evaluated;
  const ir::Pigment& pigment = object.pigment.pattern == ir::kNoPattern
                                   ? object.pigment
                                   : (evaluated = evaluate_pigment(scene_, object.pigment, p));
  const Vec3 n = glm::dot(hit.normal, d) > 0 ? -hit.normal : hit.normal;

  Vec3 colour = ambient_term(pigment, finish, s.ambient_light);

  // Lights. POV-Ray skips them (and their shadow rays) when no term could use them.
  if (finish.diffuse != 0 || finish.phong != 0 || finish.specular != 0) {
    for (size_t k = 0; k < scene_.lights.size(); ++k) {
      const ir::Light& light = scene_.lights[k];
      if (is_black(light.color)) continue;
      const Vec3 to_light = light.position - p;
      const double distance = glm::length(to_light);
      const Vec3 l = to_light / distance;
      const double n_dot_l = glm::dot(n, l);
      // Behind the surface: nothing at all, highlights included. (Written so that a NaN, a light
      // or a point out of range, counts as behind.)
      if (!(n_dot_l >= kEpsilon)) continue;
      const Vec3 lc = light_arriving(k, p, l, distance);
      if (is_black(lc)) continue;
      colour += diffuse_term(pigment, finish, n_dot_l, lc) +
                phong_term(pigment, finish, s.compat, d, n, l, lc) +
                specular_term(pigment, finish, s.compat, d, n, l, lc);
    }
  }

  // Transmission: straight on, refracted, or totally reflected.
  const Vec3 fil = filter_colour(pigment);
  bool total_internal_reflection = false;
  if (std::min(1.0, std::abs(grey(fil))) > s.min_weight) {
    const double w = weight * max3(glm::abs(fil));
    InteriorStack inner = media;
    const double eta = inner.cross(hit.object, world_.iors());
    if (std::abs(eta - 1.0) < kEpsilon) {
      colour += fil * trace({p, d}, inner, level, true, w, RayKind::Refracted, nesting + 1);
    } else {
      Vec3 bent;
      if (refract(d, n, eta, bent)) {
        colour += fil * trace({p, bent}, inner, level, false, w, RayKind::Refracted, nesting + 1);
      } else {
        // The mirror ray stays in the medium it came from, and is added unfiltered.
        total_internal_reflection = true;
        colour +=
            trace({p, glm::normalize(mirror(d, n))}, media, level, false, w, RayKind::Reflected, nesting + 1);
      }
    }
  }

  // Reflection, unless total internal reflection already traced the mirror ray.
  if (!total_internal_reflection && finish.reflection != Vec3(0.0)) {
    colour += finish.reflection * trace({p, glm::normalize(mirror(d, n))}, media, level, false,
                                        weight * max3(finish.reflection), RayKind::Reflected, nesting + 1);
  }
  return colour;
}

Vec3 Tracer::filter_of(uint32_t prim, const Ray& ray, double t) const {
  const ir::Pigment& pigment = scene_.objects[world_.primitives()[prim].object].pigment;
  if (pigment.pattern == ir::kNoPattern) return filter_colour(pigment);
  return filter_colour(evaluate_pigment(scene_, pigment, ray.at(t)));
}

Vec3 Tracer::light_arriving(size_t light_index, const Vec3& point, const Vec3& to_light, double distance) {
  ++stats_.shadow_rays;
  Ray ray{point, to_light};
  uint32_t& hint = last_blocker_[light_index];
  const Vec3& colour = scene_.lights[light_index].color;
  // The hint is kept only while it keeps shadowing: after a ray that reaches the light, the
  // next is seldom stopped by the same object, and a missed try costs a whole object test.
  if (!world_.has_transparent_shadow_casters()) {
    if (world_.blocked(ray, kShadowTolerance, distance - kShadowTolerance, hint, hint, stats_))
      return Vec3(0.0);
    hint = World::kNone;
    return colour;
  }
  World::ShadowCandidates candidates;
  if (world_.blocked_collecting(ray, kShadowTolerance, distance - kShadowTolerance, hint, hint, candidates,
                                stats_))
    return Vec3(0.0);
  hint = World::kNone;
  // As POV-Ray: step from crossing to crossing towards the light, filtering at each, each step
  // searching beyond the last crossing plus the tolerance. Every crossing lies on the segment
  // just searched, so only the candidates can be met (the boxes' padding covers the rounding).
  const double end = distance - kShadowTolerance;
  Vec3 light = colour;
  if (candidates.overflow) {
    // Too many to keep: search the hierarchy again from each crossing.
    double remaining = distance;
    SurfaceHit found;
    while (world_.nearest_shadow_caster(ray, kShadowTolerance, remaining - kShadowTolerance, found, stats_)) {
      if (world_.primitives()[found.prim].opaque) return Vec3(0.0);
      light *= filter_of(found.prim, ray, found.local.t);
      // So far out that a step no longer moves the point, the walk would meet the same crossing
      // for ever: taken as blocked.
      const Vec3 next = ray.at(found.local.t);
      if (next == ray.origin) return Vec3(0.0);
      ray.origin = next;
      remaining -= found.local.t;
    }
    return light;
  }
  // Each candidate's next crossing along this ray, searched again only when the walk passes it
  // (a search per crossing and candidate would be quadratic in their number). A shape that
  // lists its crossings is intersected once; the list then gives what each search would.
  struct Candidate {  // no initialisers: the array is filled only as far as it is used
    double next;
    int listed;  // how many crossings `t` lists, or -1: search each time
    int taken;   // how many of them the walk has passed
    double t[kMaxListedCrossings];
  } cand[World::ShadowCandidates::kMax];
  auto next_after = [&](Candidate& c, uint32_t prim, double from) {
    if (c.listed < 0) return world_.first_crossing(prim, ray, from, end, stats_);
    while (c.taken < c.listed && !(c.t[c.taken] > from)) ++c.taken;
    return c.taken < c.listed && c.t[c.taken] < end ? c.t[c.taken] : kNoCrossing;
  };
  for (int k = 0; k < candidates.count; ++k) {
    Candidate& c = cand[k];
    ShapeHit listed[kMaxListedCrossings];
    c.listed = world_.listed_crossings(candidates.prim[k], ray, listed, stats_);
    for (int j = 0; j < c.listed; ++j) c.t[j] = listed[j].t;
    c.taken = 0;
    c.next = next_after(c, candidates.prim[k], kShadowTolerance);
  }
  for (;;) {
    int nearest = -1;
    for (int c = 0; c < candidates.count; ++c)
      if (cand[c].next < kNoCrossing && (nearest < 0 || cand[c].next < cand[nearest].next)) nearest = c;
    if (nearest < 0) break;
    const double at = cand[nearest].next;
    light *= filter_of(candidates.prim[nearest], ray, at);
    for (int c = 0; c < candidates.count; ++c)
      if (cand[c].next <= at + kShadowTolerance)
        cand[c].next = next_after(cand[c], candidates.prim[c], at + kShadowTolerance);
  }
  return light;
}

}  // namespace povc::trace
