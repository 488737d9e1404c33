// The local lighting model of docs/SEMANTICS.md ("Local lighting at a hit"), term by term, as POV-Ray's
// ComputeDiffuseColour, ComputePhongColour and ComputeSpecularColour compute them. Each function
// is one term, so the tests can check them one at a time.
//
// Conventions: D is the unit ray direction, N the unit normal facing the ray (N . D <= 0), L the
// unit vector to the light and `light` the light's colour after shadowing.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "trace/affine.h"
#include "trace/ir.h"

namespace povc::trace {

inline double max3(const Vec3& c) { return std::max({c.x, c.y, c.z}); }
// POV-Ray's greyscale weights, used for the transmission cut-off.
inline double grey(const Vec3& c) { return 0.297 * c.x + 0.589 * c.y + 0.114 * c.z; }

// att = 1 - f - t: how much of the surface's own colour shows.
inline double opacity(const ir::Pigment& p) { return 1.0 - p.filter - p.transmit; }
// filCol = P.rgb * f + t: what the surface lets through, per channel.
inline Vec3 filter_colour(const ir::Pigment& p) { return p.color * p.filter + Vec3(p.transmit); }

// R = D - 2 (D . N) N.
inline Vec3 mirror(const Vec3& d, const Vec3& n) { return d - 2.0 * glm::dot(d, n) * n; }

// ambient * P.rgb * ambient_light * att.
inline Vec3 ambient_term(const ir::Pigment& p, const ir::Finish& f, const Vec3& ambient_light) {
  return f.ambient * p.color * ambient_light * opacity(p);
}

// diffuse * att * (N . L)^brilliance * P.rgb * light.
inline Vec3 diffuse_term(const ir::Pigment& p, const ir::Finish& f, double n_dot_l, const Vec3& light) {
  if (f.diffuse <= 0) return Vec3(0.0);
  double intensity = std::abs(n_dot_l);
  if (f.brilliance != 1.0) intensity = std::pow(intensity, f.brilliance);
  return intensity * f.diffuse * opacity(p) * p.color * light;
}

// The colour M that tints highlights (docs/SEMANTICS.md, "the metallic factor").
inline Vec3 metallic_factor(const ir::Pigment& p, const ir::Finish& f, ir::Compat compat, double n_dot_l) {
  if (!(f.metallic > 0)) return Vec3(1.0);
  if (compat == ir::Compat::Assignment) return p.color;
  // POV-Ray's empirical Fresnel curve: F rises from 0 at normal incidence to 1 at grazing.
  const double x = std::abs(std::acos(std::clamp(n_dot_l, -1.0, 1.0))) / (std::numbers::pi / 2);
  const double fresnel = std::clamp(0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903, 0.0, 1.0);
  return Vec3(1.0) + f.metallic * (1.0 - fresnel) * (p.color - Vec3(1.0));
}

// phong * (R . L)^phong_size * M * light, where R . L > 0.
inline Vec3 phong_term(const ir::Pigment& p, const ir::Finish& f, ir::Compat compat, const Vec3& d,
                       const Vec3& n, const Vec3& l, const Vec3& light) {
  if (!(f.phong > 0)) return Vec3(0.0);
  const double r_dot_l = glm::dot(mirror(d, n), l);
  if (!(r_dot_l > 0)) return Vec3(0.0);
  // POV-Ray drops the tiny tail of a sharp highlight ("rgs").
  const double intensity =
      (f.phong_size < 60 || r_dot_l > 0.0008) ? f.phong * std::pow(r_dot_l, f.phong_size) : 0.0;
  return intensity * metallic_factor(p, f, compat, glm::dot(n, l)) * light;
}

// specular * (N . H)^(1 / roughness) * M * light, H = normalize(L - D), where N . H > 0.
inline Vec3 specular_term(const ir::Pigment& p, const ir::Finish& f, ir::Compat compat, const Vec3& d,
                          const Vec3& n, const Vec3& l, const Vec3& light) {
  if (!(f.specular > 0)) return Vec3(0.0);
  const Vec3 halfway = 0.5 * (l - d);
  const double len = glm::length(halfway);
  if (!(len > 0)) return Vec3(0.0);
  const double n_dot_h = glm::dot(halfway, n) / len;
  if (!(n_dot_h > 0)) return Vec3(0.0);
  return f.specular * std::pow(n_dot_h, 1.0 / f.roughness) * metallic_factor(p, f, compat, glm::dot(n, l)) *
         light;
}

// How much a surface reflects at one hit, as POV-Ray 3.7's ComputeReflectivity and its metallic
// tint: `colour` scales the mirror ray's colour, `weight` the ray's weight.
struct Reflectivity {
  Vec3 colour{0.0};
  double weight = 0;
};

// cos_angle = -D . N; relative_ior is the interior's ior over the one the ray is in (fresnel only).
inline Reflectivity reflectivity(const ir::Finish& f, double cos_angle, double relative_ior, const Vec3& pigment) {
  constexpr double kEps = 1e-10;  // POV-Ray's EPSILON
  Reflectivity r;
  if (!f.reflection_fresnel) {
    r.weight = std::max(max3(f.reflection), max3(f.reflection_min));
    const double frac =
        std::abs(f.reflection_falloff - 1.0) > kEps ? std::pow(1.0 - cos_angle, f.reflection_falloff) : 1.0 - cos_angle;
    if (std::abs(frac) < kEps) r.colour = f.reflection_min;
    else if (std::abs(frac - 1.0) < kEps) r.colour = f.reflection;
    else r.colour = frac * f.reflection + (1.0 - frac) * f.reflection_min;
  } else {
    // Fresnel's formula for unpolarised light; beyond the critical angle everything is reflected.
    const double c = cos_angle;
    const double sqx = relative_ior * relative_ior + c * c - 1.0;
    if (sqx > 0) {
      const double g = std::sqrt(sqx);
      double fr = 0.5 * ((g - c) * (g - c)) / ((g + c) * (g + c));
      fr *= 1.0 + ((c * (g + c) - 1.0) * (c * (g + c) - 1.0)) / ((c * (g - c) + 1.0) * (c * (g - c) + 1.0));
      fr = std::clamp(fr, 0.0, 1.0);
      r.colour = fr * f.reflection + (1.0 - fr) * f.reflection_min;
    } else {
      r.colour = f.reflection;
    }
    r.weight = max3(r.colour);
  }
  if (f.reflection_metallic != 0) {
    // The same empirical Fresnel curve as metallic highlights, by the angle to the viewer.
    const double x = std::abs(std::acos(std::clamp(cos_angle, -1.0, 1.0))) / (std::numbers::pi / 2);
    const double fc = std::clamp(0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903, 0.0, 1.0);
    r.colour *= Vec3(1.0) + f.reflection_metallic * (1.0 - fc) * (pigment - Vec3(1.0));
  }
  return r;
}

// The mirror ray's colour as it is added: raised to the finish's reflection exponent.
inline Vec3 reflected(const Reflectivity& r, const ir::Finish& f, const Vec3& c) {
  if (f.reflection_exponent == 1.0) return r.colour * c;
  const double e = f.reflection_exponent;
  return r.colour * Vec3(std::pow(c.x, e), std::pow(c.y, e), std::pow(c.z, e));
}

// POV-Ray's iridescence (ComputeIridColour): a film of the finish's thickness (varied by
// `noise`, its turbulence at the point, in 0..1) tints by the phase difference of each
// wavelength between the paths to the light (or the mirror ray) and to the eye.
inline Vec3 irid_factor(const ir::Finish& f, const Vec3& wavelength, const Vec3& n, const Vec3& to_light,
                        const Vec3& eye, double noise) {
  double thickness = f.irid_thickness;
  if (f.irid_turbulence != 0) thickness *= 1.0 + (2.0 * noise - 1.0) * f.irid_turbulence;
  const double phase =
      2.0 * std::numbers::pi * thickness * (std::abs(glm::dot(n, to_light)) + std::abs(glm::dot(n, eye)));
  return Vec3(1.0 + f.irid * std::cos(phase / wavelength.x), 1.0 + f.irid * std::cos(phase / wavelength.y),
              1.0 + f.irid * std::cos(phase / wavelength.z));
}

// conserve_energy: what the reflection leaves for the transmitted light, per channel.
inline Vec3 energy_left(const Reflectivity& r) {
  return Vec3(std::min(1.0, 1.0 - r.colour.x), std::min(1.0, 1.0 - r.colour.y), std::min(1.0, 1.0 - r.colour.z));
}

}  // namespace povc::trace
