// The rays and attenuation of POV-Ray 3.7's light sources (docs/SEMANTICS.md, Lights), as its
// ComputeOneWhiteLightRay and Attenuate_Light compute them: pure functions, for the tracer and
// the unit tests.
#pragma once

#include <cmath>

#include "trace/affine.h"
#include "trace/ir.h"

namespace povc::trace {

// The ray from a point to a light: unit direction towards the light, and the distance to it (for
// a parallel or cylinder light, to the plane through the light across its direction; negative
// beyond it).
struct LightRay {
  Vec3 dir;
  double depth;
};

// `offset` moves the light's centre (an area light's sample point).
inline LightRay light_ray(const ir::Light& light, const Vec3& point, const Vec3& offset = Vec3(0.0)) {
  const Vec3 centre = light.position + offset;
  LightRay r;
  if (light.kind == ir::LightKind::Cylinder) {
    r.dir = centre - light.point_at;
    const double along = glm::length(r.dir);
    r.depth = glm::dot(centre - point, r.dir) / along;
    r.dir /= along;
  } else {
    r.dir = centre - point;
    r.depth = glm::length(r.dir);
    r.dir /= r.depth;
  }
  if (light.parallel) {
    if (light.area) {
      const Vec3 v = glm::normalize(centre - light.point_at);
      r.depth *= glm::dot(v, r.dir);
      r.dir = v;
    } else {
      r.depth *= -glm::dot(light.direction, r.dir);
      r.dir = -light.direction;
    }
  }
  return r;
}

// 0 below low, 1 from high on, a smooth cubic between.
inline double cubic_spline(double low, double high, double pos) {
  if (pos < low) return 0.0;
  if (pos >= high) return 1.0;
  pos = (pos - low) / (high - low);
  return (3 - 2 * pos) * pos * pos;
}

// How much of the light's colour reaches `point` along `r`: the spotlight's cone or the cylinder's
// tube, then fade_distance and fade_power (2 / (1 + (d / fade_distance)^fade_power)).
inline double light_attenuation(const ir::Light& light, const Vec3& point, const LightRay& r) {
  double a = 1.0;
  if (light.kind == ir::LightKind::Spot) {
    double cos_theta = glm::dot(r.dir, light.direction);
    if (r.depth > 0.0) cos_theta = -cos_theta;
    if (!(cos_theta > 0.0)) return 0.0;
    a = std::pow(cos_theta, light.tightness);
    if (light.radius > 0.0 && cos_theta < light.radius)
      a *= cubic_spline(light.falloff, light.radius, cos_theta);
  } else if (light.kind == ir::LightKind::Cylinder) {
    const Vec3 v = point - light.position;
    const double k = glm::dot(v, light.direction);
    if (!(k > 0.0)) return 0.0;
    const double len = glm::length(v - k * light.direction);
    if (!(len < light.falloff)) return 0.0;
    const double dist = 1.0 - len / light.falloff;
    a = std::pow(dist, light.tightness);
    if (light.radius > 0.0 && len > light.radius)
      a *= cubic_spline(0.0, 1.0 - light.radius / light.falloff, dist);
  }
  if (a > 0.0 && light.fade_power > 0.0 && std::abs(light.fade_distance) > 1e-10)
    a *= 2.0 / (1.0 + std::pow(r.depth / light.fade_distance, light.fade_power));
  return a;
}

// Where sample (u, v) of an area light sits relative to its centre, along axes a1 and a2.
inline Vec3 area_offset(const ir::Light& light, const Vec3& a1, const Vec3& a2, int u, int v) {
  double ju = u, jv = v;
  if (light.circular) {
    ju = ju / (light.size1 - 1) - 0.5 + 0.001;
    jv = jv / (light.size2 - 1) - 0.5 + 0.001;
    const double scale = std::max(std::abs(ju), std::abs(jv)) / std::sqrt(ju * ju + jv * jv);
    return a1 * (ju * scale) + a2 * (jv * scale);
  }
  Vec3 o(0.0);
  if (light.size1 > 1) o += a1 * (ju / (light.size1 - 1) - 0.5);
  if (light.size2 > 1) o += a2 * (jv / (light.size2 - 1) - 0.5);
  return o;
}

}  // namespace povc::trace
