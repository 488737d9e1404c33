#include "trace/pattern.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "trace/function.h"
#include "trace/image_map.h"
#include "trace/cells.h"
#include "trace/fractal.h"
#include "trace/noise.h"
#include "trace/tiling.h"

namespace povc::trace {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// 1 at the centre, falling to 0 at distance 1 and beyond (POV-Ray's CLIP_DENSITY).
double clip_density(double r) {
  if (r < 0.0) return 1.0;
  if (r > 1.0) return 0.0;
  return 1.0 - r;
}

TurbulenceParams turbulence_params(const ir::Pattern& p) { return {p.lambda, p.omega, p.octaves}; }

// Marble and wood use the turbulence in their own way rather than displacing the point.
bool turbulence_in_pattern(ir::PatternKind k) {
  return k == ir::PatternKind::Marble || k == ir::PatternKind::Wood;
}

double checker(const Vec3& q) {
  const int v =
      static_cast<int>(std::floor(q.x + kEpsilon) + std::floor(q.y + kEpsilon) + std::floor(q.z + kEpsilon));
  return (v & 1) ? 1.0 : 0.0;
}

// Three colours of hexagons in the x-z plane, as POV-Ray's grid of 6 x 6 blocks finds them.
double hexagon(const Vec3& q) {
  constexpr double kX = 0.5;          // each triangle split in half for the grid
  constexpr double kZ = 0.866025404;  // sqrt(3)/2
  double x = std::abs(q.x);
  double z = q.z < 0.0 ? 5.196152424 - std::abs(q.z) : q.z;
  double xs = x / kX;
  double zs = z / kZ;
  xs -= std::floor(xs / 6.0) * 6.0;
  zs -= std::floor(zs / 6.0) * 6.0;
  const int xm = static_cast<int>(std::floor(xs)) % 6;
  const int zm = static_cast<int>(std::floor(zs)) % 6;
  double value = 0;
  switch (xm) {
    case 0:
    case 5: value = (zm == 0 || zm == 5) ? 0 : (zm == 1 || zm == 2) ? 1 : 2; break;
    case 2:
    case 3: value = (zm == 0 || zm == 1) ? 2 : (zm == 2 || zm == 3) ? 0 : 1; break;
    default: {  // 1 and 4: blocks cut diagonally by the hexagons' slanted edges
      double xl = xs - xm;
      const double zl = zs - zm;
      if (((xm + zm) % 2) == 1) xl = 1.0 - xl;
      if (xl == 0.0) xl = 0.0001;
      const bool below = (zl / xl) < 1.0;
      const int m = zm % 3;  // 0/3, 1/4, 2/5
      if (below)
        value = m == 0 ? 0 : m == 2 ? 1 : 2;
      else
        value = m == 0 ? 2 : m == 2 ? 0 : 1;
      break;
    }
  }
  return std::fmod(value, 3.0);
}

// The fractional part as a C cast leaves it (towards zero), moved into [0, 1).
double brick_fraction(double v) {
  v -= static_cast<double>(static_cast<long long>(v));
  return v < 0.0 ? v + 1.0 : v;
}

double brick(const ir::Pattern& p, const Vec3& q) {
  const double fudge = kEpsilon + p.mortar;
  const double x = q.x + fudge, y = q.y + fudge, z = q.z + fudge;
  const Vec3& s = p.brick_size;
  const double mw = p.mortar / s.x, mh = p.mortar / s.y, md = p.mortar / s.z;
  if (brick_fraction(y / s.y) <= mh) return 0.0;
  const double by = brick_fraction((y / s.y) * 0.5);
  if (brick_fraction(x / s.x) <= mw && by <= 0.5) return 0.0;
  if (brick_fraction(x / s.x + 0.5) <= mw && by > 0.5) return 0.0;
  if (brick_fraction(z / s.z) <= md && by > 0.5) return 0.0;
  if (brick_fraction(z / s.z + 0.5) <= md && by <= 0.5) return 0.0;
  return 1.0;
}

double granite(const Vec3& q, int generator) {
  double sum = 0.0, freq = 1.0;
  const Vec3 base = q * 4.0;
  for (int i = 0; i < 6; freq *= 2.0, ++i) {
    double t;
    if (generator <= 1) {
      t = std::abs(0.5 - noise(base * freq, generator));
    } else {
      t = std::abs(1.0 - 2.0 * noise(base * freq, generator));
      if (t > 0.5) t = 0.5;
    }
    sum += t / freq;
  }
  return sum;
}

double wrinkles(const Vec3& q, int generator) {
  auto octave = [&](const Vec3& at) {
    const double n = noise(at, generator);
    return generator <= 1 ? n : std::clamp(n * 2.0 - 0.5, 0.0, 1.0);
  };
  double lambda = 2.0, omega = 0.5;
  double value = octave(q);
  for (int i = 1; i < 10; ++i) {
    value += omega * octave(q * lambda);
    lambda *= 2.0;
    omega *= 0.5;
  }
  return value / 2.0;
}

// The spirals' angle about the z axis, 0 to 2 pi, as POV-Ray finds it from asin.
double spiral_angle(double x, double y, double rad) {
  if (rad == 0.0) return 0.0;
  const double half_pi = std::numbers::pi / 2;
  return x < 0.0 ? 3.0 * half_pi - std::asin(y / rad) : half_pi + std::asin(y / rad);
}

// spiral1's ramp before its wave: height, distance from the z axis and the arms' turn, plus the
// classic turbulence's value (as marble, on top of the displaced point).
double spiral_ramp(const ir::Pattern& p, const Vec3& q, double rad) {
  const double t =
      p.has_turbulence ? p.turbulence.x * turbulence(q, turbulence_params(p), p.noise_generator) : 0.0;
  return q.z + rad + static_cast<double>(p.arms) * spiral_angle(q.x, q.y, rad) / kTwoPi + t;
}

}  // namespace

double cycloidal(double v) {
  if (v >= 0.0) return std::sin((v - std::floor(v)) * kTwoPi);
  return -std::sin((-(v + std::floor(-v))) * kTwoPi);
}

double triangle_wave(double v) {
  const double offset = v >= 0.0 ? v - std::floor(v) : v + 1.0 + std::floor(std::abs(v));
  return offset >= 0.5 ? 2.0 * (1.0 - offset) : 2.0 * offset;
}

double pattern_raw(const ir::Pattern& p, const Vec3& q) {
  using K = ir::PatternKind;
  switch (p.kind) {
    case K::Checker: return checker(q);
    case K::Hexagon: return hexagon(q);
    case K::Brick: return brick(p, q);
    case K::Gradient: {
      const double r = glm::dot(q, p.gradient);
      return r > 1.0 ? std::fmod(r, 1.0) : r;
    }
    case K::Marble: {
      const double t =
          p.has_turbulence ? p.turbulence.x * turbulence(q, turbulence_params(p), p.noise_generator) : 0.0;
      return q.x + t;
    }
    case K::Wood: {
      Vec3 w(q.x, q.y, 0.0);
      if (p.has_turbulence) {
        const Vec3 d = dturbulence(q, turbulence_params(p));
        w.x += cycloidal((q.x + d.x) * p.turbulence.x);
        w.y += cycloidal((q.y + d.y) * p.turbulence.y);
      }
      return glm::length(w);
    }
    case K::Onion: return std::fmod(glm::length(q), 1.0);
    case K::Spherical: return clip_density(glm::length(q));
    case K::Cylindrical: return clip_density(std::sqrt(q.x * q.x + q.z * q.z));
    case K::Planar: return clip_density(std::abs(q.y));
    case K::Boxed: return clip_density(std::max({std::abs(q.x), std::abs(q.y), std::abs(q.z)}));
    case K::Radial:
      if (std::abs(q.x) < 0.001 && std::abs(q.z) < 0.001) return 0.25;
      return 0.25 + (std::atan2(q.x, q.z) + std::numbers::pi) / kTwoPi;
    case K::Agate: {
      const double t = p.agate_turb * turbulence(q, turbulence_params(p), p.noise_generator);
      double n = 0.5 * (cycloidal(1.3 * t + 1.1 * q.z) + 1.0);
      if (n < 0.0) return 0.0;
      return std::pow(std::min(1.0, n), 0.77);
    }
    case K::Bozo: return noise(q, p.noise_generator);
    case K::Granite: return granite(q, p.noise_generator);
    case K::Leopard: {
      const double s = (std::sin(q.x) + std::sin(q.y) + std::sin(q.z)) / 3.0;
      return s * s;
    }
    case K::Dents: {
      const double n = noise(q, p.noise_generator);
      return n * n * n;
    }
    case K::Wrinkles: return wrinkles(q, p.noise_generator);
    case K::Average: return 0.0;  // no value: its pigments are averaged (evaluate_pigment)
    case K::Function: {
      if (!p.function) return 0.0;
      const double args[3] = {q.x, q.y, q.z};
      // POV-Ray keeps a function's value below 1 so: 1.5 gives 0.5, 1 stays 1.
      const double v = ir::evaluate(*p.function, args);
      return v > 1.0 ? std::fmod(v, 1.0) : v;
    }
    case K::ImageMap: return 0.0;  // no value: the image's colour is the pigment (evaluate_pigment)
    case K::ImagePattern: return p.image ? image_pattern_value(*p.image, q) : 0.0;
    case K::Crackle: return crackle(p.crackle, q, p.noise_generator);
    case K::Cells: return cells(q);
    case K::Spiral1: return spiral_ramp(p, q, std::sqrt(q.x * q.x + q.y * q.y));
    case K::Spiral2: {
      const double rad = std::sqrt(q.x * q.x + q.y * q.y);
      return triangle_wave(rad) + triangle_wave(spiral_ramp(p, q, rad));
    }
    case K::Fractal: return fractal(p.fractal, q);
    case K::Tiling: return tiling(p.tiling, q);
  }
  return 0.0;
}

double pattern_value(const ir::Pattern& p, const Vec3& q) {
  using K = ir::PatternKind;
  double v = pattern_raw(p, q);
  if (p.kind == K::Checker || p.kind == K::Hexagon || p.kind == K::Brick) return v;
  if (p.frequency != 0.0) v = std::fmod(v * p.frequency + p.phase, 1.00001);
  if (v < 0.0) v -= std::floor(v);
  switch (p.wave) {
    case ir::Wave::Ramp: break;
    case ir::Wave::Sine: v = (1.0 + cycloidal(v)) * 0.5; break;
    case ir::Wave::Triangle: v = triangle_wave(v); break;
    case ir::Wave::Scallop: v = std::abs(cycloidal(v * 0.5)); break;
    case ir::Wave::Cubic: v = v * v * (-2.0 * v + 3.0); break;
    case ir::Wave::Poly: v = std::pow(v, p.exponent); break;
  }
  return v;
}

namespace {

// POV-Ray's repeat warp. The copy's number is a float there, which shows for large ones.
Vec3 repeat_warp(const ir::Warp& w, const Vec3& q) {
  const int a = w.axis;
  const float block = static_cast<float>(std::floor(q[a] / w.width));
  Vec3 r = q;
  r[a] = q[a] - block * w.width;
  if (static_cast<int>(block) & 1) {
    r *= w.flip;
    if (w.flip[a] < 0) r[a] = w.width + r[a];
  }
  return r + static_cast<double>(block) * w.offset;
}

// POV-Ray's black_hole warp (its `turbulence`, the uncertain centre, is not read: lower/).
Vec3 black_hole_warp(const ir::Warp& w, const Vec3& q) {
  Vec3 center = w.center;
  if (w.repeat) {
    for (int k = 0; k < 3; ++k)
      if (w.repeat_vector[k] >= kEpsilon)
        center[k] += w.repeat_vector[k] * std::floor(q[k] / w.repeat_vector[k]);
  }
  const Vec3 delta = q - center;
  const double length = glm::length(delta);
  if (length >= w.radius || w.type != 0) return q;
  const double strength = std::min(std::pow((w.radius - length) / w.radius, w.power) * w.strength, 1.0);
  return q + delta * (w.inverted ? -strength : strength);
}

Vec3 apply_warp(const ir::Warp& w, const Vec3& q) {
  switch (w.kind) {
    case ir::WarpKind::Transform: return Vec3(w.to_local * glm::dvec4(q, 1.0));
    case ir::WarpKind::Turbulence: return q + dturbulence(q, {w.lambda, w.omega, w.octaves}) * w.turbulence;
    case ir::WarpKind::Repeat: return repeat_warp(w, q);
    case ir::WarpKind::BlackHole: return black_hole_warp(w, q);
  }
  return q;
}

}  // namespace

Vec3 pattern_point(const ir::Pattern& p, const Vec3& world) {
  Vec3 q = p.identity ? world : Vec3(p.to_pattern * glm::dvec4(world, 1.0));
  for (const ir::Warp& w : p.warps) q = apply_warp(w, q);
  if (p.has_turbulence && !turbulence_in_pattern(p.kind) && p.turbulence != Vec3(0.0))
    q += dturbulence(q, turbulence_params(p)) * p.turbulence;
  // POV-Ray holds the point within +-1e17.
  return glm::clamp(q, Vec3(-1e17), Vec3(1e17));
}

namespace {

// POV-Ray's average pigment: each entry's pigment at q, weighted by the entry's value.
ir::Pigment average_pigment(const ir::Scene& scene, const ir::Pattern& p, const Vec3& q) {
  ir::Pigment out;
  double total = 0;
  for (const ir::PatternMapEntry& e : p.map) {
    const ir::Pigment c = evaluate_pigment(scene, e.pigment, q);
    out.color += c.color * e.value;
    out.filter += c.filter * e.value;
    out.transmit += c.transmit * e.value;
    total += e.value;
  }
  out.color /= total;
  out.filter /= total;
  out.transmit /= total;
  return out;
}

}  // namespace

ir::Pigment evaluate_pigment(const ir::Scene& scene, const ir::Pigment& pigment, const Vec3& point) {
  if (pigment.pattern == ir::kNoPattern || pigment.pattern >= scene.patterns.size()) return pigment;
  const ir::Pattern& p = scene.patterns[pigment.pattern];
  const Vec3 q = pattern_point(p, point);
  if (p.kind == ir::PatternKind::Average && !p.map.empty()) return average_pigment(scene, p, q);
  if (p.kind == ir::PatternKind::ImageMap) return p.image ? image_map_pigment(*p.image, q) : ir::Pigment{};
  const double v = pattern_value(p, q);
  const std::vector<ir::PatternMapEntry>& map = p.map;
  if (map.empty()) return {};
  // As POV-Ray's blend map search: at or past the last entry the last; at or before the first
  // the first; on an entry that entry; else the two around the value, weighted.
  if (v >= map.back().value) return evaluate_pigment(scene, map.back().pigment, q);
  size_t next = 0;
  while (v > map[next].value) ++next;
  if (next == 0 || v == map[next].value) return evaluate_pigment(scene, map[next].pigment, q);
  const ir::PatternMapEntry& a = map[next - 1];
  const ir::PatternMapEntry& b = map[next];
  const double wa = (b.value - v) / (b.value - a.value);
  const double wb = 1.0 - wa;
  const ir::Pigment ca = evaluate_pigment(scene, a.pigment, q);
  const ir::Pigment cb = evaluate_pigment(scene, b.pigment, q);
  ir::Pigment out;
  out.color = ca.color * wa + cb.color * wb;
  out.filter = ca.filter * wa + cb.filter * wb;
  out.transmit = ca.transmit * wa + cb.transmit * wb;
  return out;
}

bool may_transmit(const ir::Scene& scene, const ir::Pigment& pigment) {
  if (pigment.pattern == ir::kNoPattern || pigment.pattern >= scene.patterns.size())
    return pigment.filter != 0 || pigment.transmit != 0;
  // An image map may be clear off the image, or have alpha: not worth telling apart.
  if (scene.patterns[pigment.pattern].kind == ir::PatternKind::ImageMap) return true;
  for (const ir::PatternMapEntry& e : scene.patterns[pigment.pattern].map)
    if (may_transmit(scene, e.pigment)) return true;
  return false;
}

Vec3 sky_colour(const ir::Scene& scene, const Vec3& direction) {
  const ir::SkySphere& sky = scene.sky;
  if (sky.pigments.empty()) return scene.settings.background;
  // As POV-Ray: the direction goes through the inverse transform as a point, not normalised.
  const Vec3 d(sky.to_local * glm::dvec4(direction, 1.0));
  // From the top layer down, each weighted by what the layers above let through.
  Vec3 colour(0.0), filter_rgb(1.0);
  double filter = 1, transmit = 1, through = 1;
  for (size_t i = sky.pigments.size(); i-- > 0;) {
    const ir::Pigment c = evaluate_pigment(scene, sky.pigments[i], d);
    colour += through * (1.0 - c.filter - c.transmit) * c.color;
    filter_rgb *= c.color;
    filter *= c.filter;
    transmit *= c.transmit;
    through = std::abs(filter) + std::abs(transmit);
  }
  return colour + scene.settings.background * (filter_rgb * filter + Vec3(transmit));
}

namespace {

// The fog's thickness along a ray `depth` long, thinned by its turbulence at `middle`: the
// nearer the fog, the more (POV-Ray's constant and ground fogs alike).
double turbulent_width(const ir::Fog& f, const Vec3& middle, double depth) {
  const double k = std::exp(-depth / f.distance);
  const double t = turbulence(middle * f.turbulence, {f.lambda, f.omega, f.octaves}, f.noise_generator);
  return depth * (1.0 - k * std::min(1.0, t * f.turb_depth));
}

}  // namespace

Vec3 apply_fogs(const std::vector<ir::Fog>& fogs, const Vec3& origin, const Vec3& direction, double depth,
                const Vec3& colour) {
  Vec3 sum_att(1.0), sum_col(0.0);
  for (const ir::Fog& f : fogs) {
    if (std::abs(f.distance) <= kEpsilon) continue;
    const double width = f.turbulent ? turbulent_width(f, origin + 0.5 * depth * direction, depth) : depth;
    double att;
    if (f.type == 2) {
      // Ground fog: density 1 below the offset, 1 / (1 + h^2) above it (h in units of alt);
      // the mean density along the ray from the integral atan(h).
      const double y1 = glm::dot(origin, f.up);
      const double y2 = glm::dot(origin + depth * direction, f.up);
      const double start = (y1 - f.offset) / f.alt;
      const double end = (y2 - f.offset) / f.alt;
      double density;
      if (start <= 0.0) {
        density = end <= 0.0 ? 1.0 : (std::atan(end) - start) / (end - start);
      } else if (end <= 0.0) {
        density = (std::atan(start) - end) / (start - end);
      } else {
        const double delta = start - end;
        density = std::abs(delta) > kEpsilon ? (std::atan(start) - std::atan(end)) / delta
                                             : 1.0 / (start * start + 1.0);
      }
      att = std::exp(-width * density / f.distance);
    } else {
      att = std::exp(-width / f.distance);
    }
    att = std::max(att, f.transmit);
    sum_att *= att * ((1.0 - f.filter) + f.filter * f.color);
    sum_col += (1.0 - att) * f.color;
  }
  return sum_col + sum_att * colour;
}

}  // namespace povc::trace
