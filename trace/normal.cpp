#include "trace/normal.h"

#include <array>
#include <cmath>
#include <vector>

#include "trace/image_map.h"
#include "trace/noise.h"
#include "trace/pattern.h"

namespace povc::trace {

namespace {

// The four corners of a regular tetrahedron around the point, where a slope pattern is sampled.
constexpr std::array<Vec3, 4> kPyramid = {
    Vec3(0.942809041, -0.333333333, 0.0), Vec3(-0.471404521, -0.333333333, 0.816496581),
    Vec3(-0.471404521, -0.333333333, -0.816496581), Vec3(0.0, 1.0, 0.0)};

// quilt_cubic's scale, 1 / (sqrt(3) / 2): a cell's corner is sqrt(3) / 2 from its centre.
constexpr double kInvSqrtThreeQuarters = 1.154700538;

// POV-Ray's ripples and waves sum waves from `count` sources, each with its own frequency: unit
// vectors of the lattice noise at <i, 0, 0>, frequencies from POV-Ray's own generator.
struct WaveSource {
  Vec3 centre;
  double frequency;
};

std::vector<WaveSource> make_waves(int count) {
  std::vector<WaveSource> out;
  int32_t next = -560851967;
  for (int i = 0; i < count; ++i) {
    const Vec3 d = dnoise(Vec3(static_cast<double>(i), 0.0, 0.0));
    // The generator wraps at 32 bits, as POV-Ray's int does.
    next = static_cast<int32_t>(static_cast<uint32_t>(next) * 1812433253u + 12345u);
    const double f = static_cast<double>((next >> 16) & 0x7fff) * 0.000030518509476 + 0.01;
    out.push_back({glm::normalize(d), f});
  }
  return out;
}

// The scene's wave sources: POV-Ray's ten unless global_settings says otherwise.
const std::vector<WaveSource>& waves(int count) {
  static const std::vector<WaveSource> kDefault = make_waves(10);
  if (count == 10) return kDefault;
  thread_local int cached_count = -1;
  thread_local std::vector<WaveSource> cached;
  if (cached_count != count) {
    cached = make_waves(count);
    cached_count = count;
  }
  return cached;
}

Vec3 bumps(const ir::Normal& nm, const Vec3& q) { return nm.amount * dnoise(q); }

// Bumps scaled by the cube of the noise: dents where the noise is high.
Vec3 dents(const ir::Normal& nm, const Vec3& q) {
  const double v = noise(q, nm.pattern.noise_generator);
  return v * v * v * nm.amount * dnoise(q);
}

// Ten octaves of vector noise, each component's magnitude summed.
Vec3 wrinkles(const ir::Normal& nm, const Vec3& q) {
  Vec3 sum(0.0);
  double scale = 1.0;
  for (int i = 0; i < 10; ++i, scale *= 2.0) sum += glm::abs(dnoise(q * scale) / scale);
  return nm.amount * sum;
}

// Concentric waves around each source; `waves` gives each source its own frequency and height.
Vec3 ripples(const ir::Normal& nm, const Vec3& q, int count, bool own_frequencies) {
  Vec3 sum(0.0);
  for (const WaveSource& w : waves(count)) {
    const Vec3 from = q - w.centre;
    double len = glm::length(from);
    if (len == 0.0) len = 1.0;
    const double f = own_frequencies ? w.frequency : 1.0;
    const double index = len * nm.pattern.frequency * f + nm.pattern.phase;
    const double scalar = cycloidal(index) * nm.amount / f;
    sum += (scalar / (len * static_cast<double>(count))) * from;
  }
  return sum;
}

// A cushion in each unit cube: the offset from the cube's centre, scaled by the quilt profile.
Vec3 quilted(const ir::Normal& nm, const Vec3& q) {
  const Vec3 v = q - glm::floor(q) - Vec3(0.5);
  const double t = quilt_cubic(glm::length(v), nm.control0, nm.control1);
  return nm.amount * (v * t);
}

// A pigment pattern's slope: its value (through the slope_map) at the tetrahedron's corners,
// each pulling the normal towards its corner.
Vec3 slope(const ir::Normal& nm, const Vec3& q) {
  const double amount = nm.amount * -5.0 * (0.02 / nm.accuracy);
  Vec3 sum(0.0);
  for (const Vec3& corner : kPyramid) {
    double v = pattern_value(nm.pattern, q + nm.accuracy * corner);
    if (!nm.slope_map.empty()) v = slope_map_value(nm.slope_map, v);
    sum += (v * amount) * corner;
  }
  return sum;
}

Vec3 tilt(const ir::Normal& nm, const Vec3& q, int number_of_waves) {
  using K = ir::NormalKind;
  switch (nm.kind) {
    case K::Bumps: return bumps(nm, q);
    case K::Dents: return dents(nm, q);
    case K::Wrinkles: return wrinkles(nm, q);
    case K::Ripples: return ripples(nm, q, number_of_waves, false);
    case K::Waves: return ripples(nm, q, number_of_waves, true);
    case K::Quilted: return quilted(nm, q);
    case K::Slope: return slope(nm, q);
    case K::BumpMap: return Vec3(0.0);  // replaces the normal rather than tilting it (perturb_normal)
  }
  return Vec3(0.0);
}

Vec3 normalised(const Vec3& v) {
  const double len = glm::length(v);
  return len > 0.0 ? v / len : v;
}

// A normal_map's normals at the pattern point q, the normal `local` in pattern space: the entry
// the pattern's value picks, or the two around it blended by it, as POV-Ray's blend map search.
Vec3 from_map(const std::vector<ir::Normal>& normals, const ir::Normal& nm, const Vec3& q, const Vec3& local,
              int number_of_waves) {
  const std::vector<ir::NormalMapEntry>& map = nm.normal_map;
  const double v = pattern_value(nm.pattern, q);
  auto entry = [&](const ir::NormalMapEntry& e) {
    return e.normal < normals.size() ? perturb_normal(normals, e.normal, q, local, number_of_waves) : local;
  };
  if (v >= map.back().value) return entry(map.back());
  size_t next = 0;
  while (v > map[next].value) ++next;
  if (next == 0 || v == map[next].value) return entry(map[next]);
  const ir::NormalMapEntry& a = map[next - 1];
  const ir::NormalMapEntry& b = map[next];
  const double wb = (v - a.value) / (b.value - a.value);
  return (1.0 - wb) * entry(a) + wb * entry(b);
}

}  // namespace

double quilt_cubic(double t, double control0, double control1) {
  const double it = 1.0 - t;
  return (t * t * t + 3.0 * t * it * it * control0 + 3.0 * t * t * it * control1) * kInvSqrtThreeQuarters;
}

double slope_map_value(const std::vector<ir::SlopeMapEntry>& map, double v) {
  if (map.empty()) return v;
  // As POV-Ray's blend map search: the last entry at or past it, the first at or before it.
  if (v >= map.back().value) return map.back().height;
  size_t next = 0;
  while (v > map[next].value) ++next;
  if (next == 0 || v == map[next].value) return map[next].height;
  const ir::SlopeMapEntry& a = map[next - 1];
  const ir::SlopeMapEntry& b = map[next];
  const double t = (v - a.value) / (b.value - a.value);
  // Hermite's cubic through both heights with both slopes.
  const double t2 = t * t, t3 = t2 * t;
  return t3 * (a.slope + b.slope + 2.0 * (a.height - b.height)) -
         t2 * (2.0 * a.slope + b.slope + 3.0 * (a.height - b.height)) + t * a.slope + a.height;
}

Vec3 perturb_normal(const std::vector<ir::Normal>& normals, uint32_t index, const Vec3& point, const Vec3& n,
                    int number_of_waves) {
  const ir::Normal& nm = normals[index];
  // Into pattern space (POV-Ray's Warp_Normal), tilted there, and back (UnWarp_Normal); both
  // ways normalised unless no_bump_scale keeps the transforms' stretch on the bumps.
  Vec3 local = nm.normal_to_pattern * n;
  if (!nm.no_bump_scale) local = normalised(local);
  const Vec3 q = pattern_point(nm.pattern, point);
  if (nm.kind == ir::NormalKind::BumpMap) {
    if (nm.pattern.image) local = bump_map_normal(*nm.pattern.image, nm.amount, q, local);
  } else if (nm.normal_map.empty()) {
    local += tilt(nm, q, number_of_waves);
  } else {
    local = from_map(normals, nm, q, local, number_of_waves);
  }
  if (!nm.no_bump_scale) local = normalised(local);
  return normalised(nm.normal_to_world * local);
}

Vec3 reflect_tilted(const Vec3& d, const Vec3& n, const Vec3& raw) {
  Vec3 r = d - 2.0 * glm::dot(d, n) * n;
  const double behind = glm::dot(r, raw);
  if (behind < 0.0) {
    if (glm::dot(r, n) < 0.0) {
      r = d - 2.0 * glm::dot(d, raw) * raw;  // reflected inside the tilted surface: off the real one
    } else {
      r -= 2.0 * behind * raw;  // mirrored back out of the surface
    }
  }
  return glm::normalize(r);
}

}  // namespace povc::trace
