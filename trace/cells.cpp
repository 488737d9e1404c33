#include "trace/cells.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "trace/noise.h"

namespace povc::trace {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

// POV-Ray fills its table from a default-seeded 32-bit Mersenne twister through a uniform real
// distribution on [0, 1), which for a 32-bit engine is the draw divided by 2^32.
const std::vector<double>& random_table() {
  static const std::vector<double> table = [] {
    std::mt19937 engine;  // seed 5489, as boost's default
    std::vector<double> t(32768);
    for (double& v : t) v = static_cast<double>(engine()) / 4294967296.0;
    return t;
  }();
  return table;
}

// The cubes crackle looks in around the point's own: offsets -2..2 on each axis with at most
// one of them +-2 (the nearest point can be no farther), in POV-Ray's order.
using Offset = std::array<int, 3>;
const std::array<Offset, 81>& neighbour_cubes() {
  static const std::array<Offset, 81> cubes = [] {
    std::array<Offset, 81> out{};
    size_t n = 0;
    for (int x = -2; x <= 2; ++x)
      for (int y = -2; y <= 2; ++y)
        for (int z = -2; z <= 2; ++z)
          if ((std::abs(x) == 2) + (std::abs(y) == 2) + (std::abs(z) == 2) <= 1) out[n++] = {x, y, z};
    return out;
  }();
  return cubes;
}

// The random point of the unit cube at (x, y, z).
ir::Vec3 cube_point(int x, int y, int z) {
  const size_t seed = static_cast<size_t>(lattice_hash(x & 0xFFF, y & 0xFFF, z & 0xFFF));
  return {x + pattern_random(seed), y + pattern_random(seed + 1), z + pattern_random(seed + 2)};
}

// The 81 candidate points around a cube, by axis (so their distances are computed in a
// vectorised loop), in POV-Ray's order.
struct CubePoints {
  int x = 0, y = 0, z = 0;
  bool valid = false;
  alignas(64) std::array<double, 81> px, py, pz;
};

// Each thread keeps the points of the cubes it asked about last, 64 of them by a hash of the
// cube (POV-Ray caches them per thread too): a normal's samples and the next rows' hits mostly
// fall in cubes met just before.
const CubePoints& points_around(int x, int y, int z) {
  constexpr size_t kSlots = 64;
  thread_local std::vector<CubePoints> cache(kSlots);
  const uint32_t h = (static_cast<uint32_t>(x) * 73856093u) ^ (static_cast<uint32_t>(y) * 19349663u) ^
                     (static_cast<uint32_t>(z) * 83492791u);
  CubePoints& e = cache[(h ^ (h >> 13)) % kSlots];
  if (!e.valid || e.x != x || e.y != y || e.z != z) {
    const auto& cubes = neighbour_cubes();
    for (size_t i = 0; i < cubes.size(); ++i) {
      const ir::Vec3 p = cube_point(x + cubes[i][0], y + cubes[i][1], z + cubes[i][2]);
      e.px[i] = p.x, e.py[i] = p.y, e.pz[i] = p.z;
    }
    e.x = x, e.y = y, e.z = z;
    e.valid = true;
  }
  return e;
}

// The cube a coordinate falls in, held within +-1e9 (and NaN taken there) so that the
// neighbours' numbers cannot overflow.
int cube_of(double v) {
  const double f = std::floor(v);
  if (!(f > -1e9)) return -1000000000;
  return f < 1e9 ? static_cast<int>(f) : 1000000000;
}

// A distance in the metric before its root: squared for 2, the sum of |d| for 1.
double metric_sum(const ir::Vec3& d, double metric) {
  if (metric == 2) return glm::dot(d, d);
  if (metric == 1) return std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
  return std::pow(std::abs(d.x), metric) + std::pow(std::abs(d.y), metric) + std::pow(std::abs(d.z), metric);
}

double metric_root(double sum, double metric) {
  if (metric == 2) return std::sqrt(sum);
  if (metric == 1) return sum;
  return std::pow(sum, 1.0 / metric);
}

}  // namespace

double pattern_random(size_t index) {
  const std::vector<double>& t = random_table();
  return t[index % t.size()];
}

double crackle(const ir::Crackle& c, const ir::Vec3& q, int noise_generator) {
  const int x = cube_of(q.x - kEpsilon), y = cube_of(q.y - kEpsilon), z = cube_of(q.z - kEpsilon);
  const CubePoints& pts = points_around(x, y, z);
  std::array<double, 81> dist;
  if (c.metric == 2) {
    for (size_t i = 0; i < 81; ++i) {
      const double dx = pts.px[i] - q.x, dy = pts.py[i] - q.y, dz = pts.pz[i] - q.z;
      dist[i] = dx * dx + dy * dy + dz * dz;
    }
  } else {
    for (size_t i = 0; i < 81; ++i)
      dist[i] = metric_sum(ir::Vec3(pts.px[i], pts.py[i], pts.pz[i]) - q, c.metric);
  }
  // The three smallest distances, the first three sorted as POV-Ray does, then the rest.
  double d1 = dist[0], d2 = dist[1], d3 = dist[2];
  size_t nearest = 0;
  if (d2 < d1) std::swap(d1, d2), nearest = 1;
  if (d3 < d1) std::swap(d1, d3), nearest = 2;
  if (d3 < d2) std::swap(d2, d3);
  for (size_t i = 3; i < 81; ++i) {
    const double d = dist[i];
    if (d >= d3) continue;
    if (d < d1) {
      d3 = d2, d2 = d1, d1 = d;
      nearest = i;
    } else if (d < d2) {
      d3 = d2, d2 = d;
    } else {
      d3 = d;
    }
  }
  if (c.offset != 0) {
    const double o = c.metric == 2 ? c.offset * c.offset : c.metric == 1 ? c.offset : std::pow(c.offset, c.metric);
    d1 += o, d2 += o, d3 += o;
  }
  double v;
  if (c.solid) {
    v = noise(ir::Vec3(pts.px[nearest], pts.py[nearest], pts.pz[nearest]), noise_generator);
  } else {
    v = c.form.x * metric_root(d1, c.metric) + c.form.y * metric_root(d2, c.metric) +
        c.form.z * metric_root(d3, c.metric);
  }
  return std::max(std::min(v, 1.0), 0.0);
}

double cells(const ir::Vec3& q) {
  const int x = cube_of(q.x + kEpsilon), y = cube_of(q.y + kEpsilon), z = cube_of(q.z + kEpsilon);
  return std::min(pattern_random(static_cast<size_t>(lattice_hash(x, y, z))), 1.0);
}

}  // namespace povc::trace
