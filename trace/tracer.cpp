#include "trace/tracer.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "ast/stack_limit.h"
#include "trace/light.h"
#include "trace/lighting.h"
#include "trace/noise.h"
#include "trace/normal.h"
#include "trace/pattern.h"
#include "trace/refraction.h"
#include "trace/texture.h"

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
  // This ray's path, from its parent's (restored when it is done).
  const RayPath parent = path_;
  RayPath here;
  here.primary = kind == RayKind::Camera;
  here.reflected = kind == RayKind::Reflected || (kind == RayKind::Refracted && parent.reflected);
  here.refracted = kind == RayKind::Refracted || (kind == RayKind::Reflected && parent.refracted);
  if (kind == RayKind::Camera) here.reflected = here.refracted = false;
  const bool image = here.primary || (here.refracted && !here.reflected);
  const uint8_t ray_is = (image ? ir::kNoImage : 0) | (here.reflected ? ir::kNoReflection : 0);
  SurfaceHit found;
  if (!world_.nearest(ray, kMinHitDistance, kMaxDistance, found, stats_, ray_is)) {
    const Vec3 sky = scene_.sky.pigments.empty() ? s.background : sky_colour(scene_, ray.direction);
    if (scene_.fogs.empty()) return sky;
    return apply_fogs(scene_.fogs, ray.origin, ray.direction, kMaxDistance, sky);
  }
  const int level = continued ? parent_level : parent_level + 1;
  const Hit hit = world_.record(ray, found);
  path_ = here;
  const Vec3 colour = shade(ray, hit, media, level, weight, nesting);
  path_ = parent;
  if (scene_.fogs.empty()) return colour;
  return apply_fogs(scene_.fogs, ray.origin, ray.direction, hit.distance, colour);
}

Vec3 Tracer::shade(const Ray& ray, const Hit& hit, const InteriorStack& media, int level, double weight,
                   int nesting) {
  const ir::Object& object = scene_.objects[hit.object];
  if (object.texture != ir::kNoTexture) return shade_texture(ray, hit, media, level, weight, nesting);
  const ir::Finish& finish = ir::finish_of(scene_, object);
  const ir::Settings& s = scene_.settings;
  const Vec3& d = ray.direction;
  const Vec3& p = hit.point;
  ir::Pigment evaluated;
  const ir::Pigment& pigment = object.pigment.pattern == ir::kNoPattern
                                   ? object.pigment
                                   : (evaluated = evaluate_pigment(scene_, object.pigment, p));
  const Vec3 raw = glm::dot(hit.normal, d) > 0 ? -hit.normal : hit.normal;
  // A normal pattern tilts the normal everything below is shaded with; the surface's own one
  // still keeps reflected rays out of it.
  const bool tilted = object.normal < scene_.normals.size();
  const Vec3 n = tilted ? perturb_normal(scene_.normals, object.normal, p, raw, s.number_of_waves) : raw;
  auto mirror_ray = [&](const Vec3& normal) {
    return tilted ? reflect_tilted(d, normal, raw) : glm::normalize(mirror(d, normal));
  };

  Vec3 colour = ambient_term(pigment, finish, s.ambient_light);
  const bool double_lit = object.flags & ir::kDoubleIlluminate;

  // Lights. POV-Ray skips them (and their shadow rays) when no term could use them.
  if (finish.diffuse != 0 || finish.phong != 0 || finish.specular != 0) {
    for (size_t k = 0; k < scene_.lights.size(); ++k) {
      const ir::Light& light = scene_.lights[k];
      if (is_black(light.color)) continue;
      const LightRay r = light_ray(light, p);
      // Outside a spotlight's cone or a cylinder's tube: nothing, and no shadow ray.
      Vec3 lc = light.color;
      if (light.kind != ir::LightKind::Point || light.fade_power > 0) {
        lc *= light_attenuation(light, p, r);
        if (is_black(lc)) continue;
      }
      const double n_dot_l = glm::dot(n, r.dir);
      // Behind the surface: nothing at all, highlights included, unless double_illuminate.
      // (Written so that a NaN, a light or a point out of range, counts as behind.)
      if (!(n_dot_l >= kEpsilon) && !(double_lit && !std::isnan(n_dot_l))) continue;
      if (!light.shadowless) {
        lc = light.area ? area_light_arriving(k, p, r, lc) : light_arriving(k, p, r.dir, r.depth, lc);
        if (is_black(lc)) continue;
      }
      Vec3 lit = diffuse_term(pigment, finish, n_dot_l, lc);
      // A shadowless light is POV-Ray's fill light: it makes no highlights.
      if (!light.shadowless)
        lit += phong_term(pigment, finish, s.compat, d, n, r.dir, lc) +
               specular_term(pigment, finish, s.compat, d, n, r.dir, lc);
      if (finish.irid > 0) lit *= irid_factor(finish, s.irid_wavelength, n, r.dir, d, irid_noise(finish, p));
      colour += lit;
    }
  }

  // The reflection, by the angle (and the ior, with fresnel).
  Reflectivity refl;
  if (finish.reflection != Vec3(0.0) || finish.reflection_min != Vec3(0.0))
    refl = reflectivity(finish, -glm::dot(d, n), media.relative_ior(hit.medium, world_.iors()), pigment.color);
  refl.weight *= weight;

  // Transmission: straight on, refracted, or totally reflected.
  Vec3 fil = filter_colour(pigment);
  if (finish.conserve_energy) fil *= energy_left(refl);
  bool total_internal_reflection = false;
  if (std::min(1.0, std::abs(grey(fil))) > s.min_weight) {
    const double w = weight * max3(glm::abs(fil));
    InteriorStack inner = media;
    const double eta = inner.cross(hit.medium, world_.iors());
    if (std::abs(eta - 1.0) < kEpsilon) {
      colour += fil * trace({p, d}, inner, level, true, w, RayKind::Refracted, nesting + 1);
    } else {
      Vec3 bent;
      // A tilted normal may face away from the ray: POV-Ray refracts through its ray-facing side.
      const Vec3 facing = tilted && glm::dot(d, n) > 0 ? -n : n;
      if (refract(d, facing, eta, bent)) {
        colour += fil * trace({p, bent}, inner, level, false, w, RayKind::Refracted, nesting + 1);
      } else {
        // The mirror ray stays in the medium it came from, and is added unfiltered.
        total_internal_reflection = true;
        const Vec3 m = mirror_ray(n);
        Vec3 c = trace({p, m}, media, level, false, w, RayKind::Reflected, nesting + 1);
        if (finish.irid > 0) c *= irid_factor(finish, s.irid_wavelength, n, m, d, irid_noise(finish, p));
        colour += c;
      }
    }
  }

  // Reflection, unless total internal reflection already traced the mirror ray.
  if (!total_internal_reflection && refl.colour != Vec3(0.0)) {
    const Vec3 m = mirror_ray(n);
    Vec3 c = trace({p, m}, media, level, false, refl.weight, RayKind::Reflected, nesting + 1);
    if (finish.irid > 0) c *= irid_factor(finish, s.irid_wavelength, n, m, d, irid_noise(finish, p));
    colour += reflected(refl, finish, c);
  }
  return colour;
}

double Tracer::irid_noise(const ir::Finish& finish, const Vec3& p) const {
  if (finish.irid_turbulence == 0) return 0;
  // POV-Ray's fixed octaves, lambda and omega for the film's turbulence.
  return turbulence(p, TurbulenceParams{2.0f, 0.5f, 5}, scene_.settings.noise_generator);
}

Vec3 Tracer::filter_of(uint32_t prim, const Ray& ray, double t) const {
  const ir::Object& object = scene_.objects[world_.primitives()[prim].object];
  if (object.texture != ir::kNoTexture) return texture_filter(scene_, object.texture, ray.at(t));
  const ir::Pigment& pigment = object.pigment;
  if (pigment.pattern == ir::kNoPattern) return filter_colour(pigment);
  return filter_colour(evaluate_pigment(scene_, pigment, ray.at(t)));
}

Vec3 Tracer::area_light_arriving(size_t light_index, const Vec3& point, const LightRay& centre,
                                 const Vec3& colour) {
  const ir::Light& light = scene_.lights[light_index];
  Vec3 a1 = light.axis1, a2 = light.axis2;
  if (light.orient) {
    // Turned to face the point, both axes as long as the first.
    const double len = glm::length(a1);
    const Vec3 up = std::abs(std::abs(centre.dir.z) - 1.0) < 0.01 ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
    a1 = glm::normalize(glm::cross(centre.dir, up));
    a2 = glm::normalize(glm::cross(centre.dir, a1)) * len;
    a1 *= len;
  }
  const size_t n = static_cast<size_t>(light.size1) * static_cast<size_t>(light.size2);
  area_grid_.assign(n, Vec3(0.0));
  area_done_.assign(n, 0);
  return area_subset(light_index, point, colour, a1, a2, 0, 0, light.size1 - 1, light.size2 - 1, 0);
}

// POV-Ray's TraceAreaLightSubsetShadowRay: the four corners of the region, then its quarters while
// the level is below `adaptive` or two neighbouring corners differ by more than 0.1.
Vec3 Tracer::area_subset(size_t light_index, const Vec3& point, const Vec3& colour, const Vec3& a1,
                         const Vec3& a2, int u1, int v1, int u2, int v2, int level) {
  const ir::Light& light = scene_.lights[light_index];
  Vec3 sample[4];
  for (int i = 0; i < 4; ++i) {
    const int u = (i & 1) ? u2 : u1;
    const int v = (i & 2) ? v2 : v1;
    const size_t at = static_cast<size_t>(u) * light.size2 + v;
    if (!area_done_[at]) {
      const LightRay r = light_ray(light, point, area_offset(light, a1, a2, u, v));
      area_grid_[at] = light_arriving(light_index, point, r.dir, r.depth, colour);
      area_done_[at] = 1;
    }
    sample[i] = area_grid_[at];
  }
  if (u2 - u1 > 1 || v2 - v1 > 1) {
    auto differ = [](const Vec3& a, const Vec3& b) {
      return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z) > 0.1;
    };
    if (level < light.adaptive || differ(sample[0], sample[1]) || differ(sample[1], sample[3]) ||
        differ(sample[3], sample[2]) || differ(sample[2], sample[0])) {
      const int ul = static_cast<int>(std::floor((u1 + u2) / 2.0)),
                uh = static_cast<int>(std::ceil((u1 + u2) / 2.0));
      const int vl = static_cast<int>(std::floor((v1 + v2) / 2.0)),
                vh = static_cast<int>(std::ceil((v1 + v2) / 2.0));
      sample[0] = area_subset(light_index, point, colour, a1, a2, u1, v1, ul, vl, level + 1);
      sample[1] = area_subset(light_index, point, colour, a1, a2, uh, v1, u2, vl, level + 1);
      sample[2] = area_subset(light_index, point, colour, a1, a2, u1, vh, ul, v2, level + 1);
      sample[3] = area_subset(light_index, point, colour, a1, a2, uh, vh, u2, v2, level + 1);
    }
  }
  return (sample[0] + sample[1] + sample[2] + sample[3]) * 0.25;
}

Vec3 Tracer::light_arriving(size_t light_index, const Vec3& point, const Vec3& to_light, double distance,
                            const Vec3& colour) {
  ++stats_.shadow_rays;
  // Shadow rays count towards the tick too: a large area light makes many for each pixel.
  if (--until_tick_ == 0 && !tick()) return Vec3(0.0);
  // A point beyond a parallel light's plane: nothing lies between it and the light.
  if (!(distance - kShadowTolerance > kShadowTolerance)) return colour;
  Ray ray{point, to_light};
  uint32_t& hint = last_blocker_[light_index];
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
    uint32_t leaf;  // the primitive of the next crossing (a CSG node's child, or the candidate)
    double t[kMaxListedCrossings];
  } cand[World::ShadowCandidates::kMax];
  auto next_after = [&](Candidate& c, uint32_t prim, double from) {
    if (c.listed < 0) return world_.first_crossing(prim, ray, from, end, c.leaf, stats_);
    while (c.taken < c.listed && !(c.t[c.taken] > from)) ++c.taken;
    return c.taken < c.listed && c.t[c.taken] < end ? c.t[c.taken] : kNoCrossing;
  };
  for (int k = 0; k < candidates.count; ++k) {
    Candidate& c = cand[k];
    ShapeHit listed[kMaxListedCrossings];
    c.listed = world_.listed_crossings(candidates.prim[k], ray, listed, stats_);
    for (int j = 0; j < c.listed; ++j) c.t[j] = listed[j].t;
    c.taken = 0;
    c.leaf = candidates.prim[k];
    c.next = next_after(c, candidates.prim[k], kShadowTolerance);
  }
  for (;;) {
    int nearest = -1;
    for (int c = 0; c < candidates.count; ++c)
      if (cand[c].next < kNoCrossing && (nearest < 0 || cand[c].next < cand[nearest].next)) nearest = c;
    if (nearest < 0) break;
    const double at = cand[nearest].next;
    light *= filter_of(cand[nearest].leaf, ray, at);
    for (int c = 0; c < candidates.count; ++c)
      if (cand[c].next <= at + kShadowTolerance)
        cand[c].next = next_after(cand[c], candidates.prim[c], at + kShadowTolerance);
  }
  return light;
}

}  // namespace povc::trace
