// POV-Ray 3.7's noise. The lattice noise (generators 1 and 2, and dnoise) looks its gradients up
// in a fixed table of 267 numbers through a 4096-entry permutation; Perlin's noise (generator 3)
// uses 2048 random unit gradients. Both permutations and the gradients come from the same 32-bit
// LCG as rand(), so they are rebuilt here rather than stored.
#include "trace/noise.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>

namespace povc::trace {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

// A C cast to int on x86-64: truncation, INT_MIN for NaN and out of range values.
int to_int(double x) {
  if (!(x > -2147483649.0 && x < 2147483648.0)) return INT_MIN;
  return static_cast<int>(x);
}

// POV-Ray's table generator: the rand() LCG, of which bits 16..30 are used.
class TableRandom {
 public:
  explicit TableRandom(std::uint32_t seed) : state_(seed) {}
  int next15() {
    state_ = state_ * 1812433253u + 12345u;
    return static_cast<int>(state_ >> 16) & 0x7FFF;
  }

 private:
  std::uint32_t state_;
};

// ---- lattice noise --------------------------------------------------------------------------

// The lattice noise's numbers, each stored beside its half (the half is the constant term of a
// corner, the next three whole numbers its gradient).
constexpr std::array<double, 267> kLatticeNumbers = {
    -1,        0.604974,   -0.937102, 0.414115,   0.576226,  -0.0161593, 0.432334,  0.103685,   0.590539,
    0.0286412, 0.46981,    -0.84622,  -0.0734112, -0.304097, -0.40206,   -0.210132, -0.919127,  0.652033,
    -0.83151,  -0.183948,  -0.671107, 0.852476,   0.043595,  -0.404532,  0.75494,   -0.335653,  0.618433,
    0.605707,  0.708583,   -0.477195, 0.899474,   0.490623,  0.221729,   -0.400381, -0.853727,  -0.932586,
    0.659113,  0.961303,   0.325948,  -0.750851,  0.842466,  0.734401,   -0.649866, 0.394491,   -0.466056,
    -0.434073, 0.109026,   0.0847028, -0.738857,  0.241505,  0.16228,    -0.71426,  -0.883665,  -0.150408,
    -0.90396,  -0.686549,  -0.785214, 0.488548,   0.0246433, 0.142473,   -0.602136, 0.375845,   -0.00779736,
    0.498955,  -0.268147,  0.856382,  -0.386007,  -0.596094, -0.867735,  -0.570977, -0.914366,  0.28896,
    0.672206,  -0.233783,  0.94815,   0.895262,   0.343252,  -0.173388,  -0.767971, -0.314748,  0.824308,
    -0.342092, 0.721431,   -0.24004,  -0.63653,   0.553277,  0.376272,   0.158984,  -0.452659,  0.396323,
    -0.420676, -0.454154,  0.122179,  0.295857,   0.0664225, -0.202075,  -0.724788, 0.453513,   0.224567,
    -0.908812, 0.176349,   -0.320516, -0.697139,  0.742702,  -0.900786,  0.471489,  -0.133532,  0.119127,
    -0.889769, -0.23183,   -0.669673, -0.046891,  -0.803433, -0.966735,  0.475578,  -0.652644,  0.0112459,
    -0.730007, 0.128283,   0.145647,  -0.619318,  0.272023,  0.392966,   0.646418,  -0.0207675, -0.315908,
    0.480797,  0.535668,   -0.250172, -0.83093,   -0.653773, -0.443809,  0.119982,  -0.897642,  0.89453,
    0.165789,  0.633875,   -0.886839, 0.930877,   -0.537194, 0.587732,   0.722011,  -0.209461,  -0.0424659,
    -0.814267, -0.919432,  0.280262,  -0.66302,   -0.558099, -0.537469,  -0.598779, 0.929656,   -0.170794,
    -0.537163, 0.312581,   0.959442,  0.722652,   0.499931,  0.175616,   -0.534874, -0.685115,  0.444999,
    0.17171,   0.108202,   -0.768704, -0.463828,  0.254231,  0.546014,   0.869474,  0.875212,   -0.944427,
    0.130724,  -0.110185,  0.312184,  -0.33138,   -0.629206, 0.0606546,  0.722866,  -0.0979477, 0.821561,
    0.0931258, -0.972808,  0.0318151, -0.867033,  -0.387228, 0.280995,   -0.218189, -0.539178,  -0.427359,
    -0.602075, 0.311971,   0.277974,  0.773159,   0.592493,  -0.0331884, -0.630854, -0.269947,  0.339132,
    0.581079,  0.209461,   -0.317433, -0.284993,  0.181323,  0.341634,   0.804959,  -0.229572,  -0.758907,
    -0.336721, 0.605463,   -0.991272, -0.0188754, -0.300191, 0.368307,   -0.176135, -0.3832,    -0.749569,
    0.62356,   -0.573938,  0.278309,  -0.971313,  0.839994,  -0.830686,  0.439078,  0.66128,    0.694514,
    0.0565042, 0.54342,    -0.438804, -0.0228428, -0.687068, 0.857267,   0.301991,  -0.494255,  -0.941039,
    0.775509,  0.410575,   -0.362081, -0.671534,  -0.348379, 0.932433,   0.886442,  0.868681,   -0.225666,
    -0.062211, -0.0976425, -0.641444, -0.848112,  0.724697,  0.473503,   0.998749,  0.174701,   0.559625,
    -0.029099, -0.337392,  -0.958129, -0.659785,  0.236042,  -0.246937,  0.659449,  -0.027512,  0.821897,
    -0.226215, 0.0181735,  0.500481,  -0.420127,  -0.427878, 0.566186,
};

struct LatticeTables {
  std::array<double, 267 * 2> numbers{};    // n0, n0 / 2, n1, n1 / 2, ...
  std::array<unsigned short, 8192> hash{};  // a permutation of 0..4095, twice

  LatticeTables() {
    for (size_t i = 0; i < kLatticeNumbers.size(); ++i) {
      numbers[2 * i] = kLatticeNumbers[i];
      numbers[2 * i + 1] = kLatticeNumbers[i] * 0.5;
    }
    for (int i = 0; i < 4096; ++i) hash[i] = static_cast<unsigned short>(i);
    TableRandom random(0);
    for (int i = 4095; i >= 0; --i) std::swap(hash[i], hash[random.next15() % 4096]);
    std::copy(hash.begin(), hash.begin() + 4096, hash.begin() + 4096);
  }
};

const LatticeTables& lattice_tables() {
  static const LatticeTables tables;
  return tables;
}

// One coordinate on the lattice: the cell's index into the hash table and the offset within it.
struct LatticeAxis {
  int cell;
  double offset;
};

LatticeAxis lattice_axis(double x) {
  // Below zero POV-Ray steps one cell down, less an epsilon, before truncating.
  const int cell = x >= 0 ? to_int(x) : to_int(x - (1 - kEpsilon));
  const std::int64_t shifted = static_cast<std::int64_t>(cell) + 10000;  // POV-Ray's MINX is -10000
  return {static_cast<int>(shifted & 0xFFF), x - cell};
}

double s_curve(double a) { return a * a * (3.0 - 2.0 * a); }

// The eight corners of a lattice cell, their weights and the offsets from each.
struct LatticeCell {
  int hash_00, hash_10, hash_01, hash_11;  // hash of (x, y) column, 1 meaning the next cell
  int z;
  double x0, x1, y0, y1, z0, z1;  // offsets from the lower and upper corner on each axis
  double w00, w10, w01, w11;      // xy weights of the four columns
  double sz, tz;                  // z weights of the upper and lower corners

  explicit LatticeCell(const glm::dvec3& p) {
    const LatticeTables& t = lattice_tables();
    const LatticeAxis ax = lattice_axis(p.x), ay = lattice_axis(p.y), az = lattice_axis(p.z);
    x0 = ax.offset, y0 = ay.offset, z0 = az.offset;
    x1 = x0 - 1, y1 = y0 - 1, z1 = z0 - 1;
    z = az.cell;
    const double sx = s_curve(x0), sy = s_curve(y0);
    sz = s_curve(z0);
    const double tx = 1 - sx, ty = 1 - sy;
    tz = 1 - sz;
    w00 = tx * ty, w10 = sx * ty, w01 = tx * sy, w11 = sx * sy;
    const auto column = [&](int x, int y) { return t.hash[t.hash[x] ^ y]; };
    hash_00 = column(ax.cell, ay.cell);
    hash_10 = column(ax.cell + 1, ay.cell);
    hash_01 = column(ax.cell, ay.cell + 1);
    hash_11 = column(ax.cell + 1, ay.cell + 1);
  }

  // Where a corner's numbers start in the table.
  static const double* corner_numbers(int column_hash, int z) {
    const LatticeTables& t = lattice_tables();
    return &t.numbers[(t.hash[column_hash ^ z] & 0xFF) * 2];
  }
};

// One corner's contribution: its weight times its linear function of the offsets.
double corner_term(const double* n, double weight, double x, double y, double z) {
  return weight * (n[1] + n[2] * x + n[4] * y + n[6] * z);
}

// A corner as Noise() and DNoise() visit them: the column, whether it is the upper z, and the
// offsets to use.
struct Corner {
  int column;  // 0: 00, 1: 10, 2: 01, 3: 11
  bool upper_z;
};

// Noise() and DNoise() add the corners up in different orders, which round differently.
constexpr std::array<Corner, 8> kNoiseOrder = {
    {{0, false}, {1, false}, {2, false}, {3, false}, {0, true}, {1, true}, {2, true}, {3, true}}};
constexpr std::array<Corner, 8> kDNoiseOrder = {
    {{0, false}, {1, false}, {3, false}, {2, false}, {2, true}, {3, true}, {1, true}, {0, true}}};

struct CornerView {
  const double* numbers;
  double weight, x, y, z;
};

CornerView view(const LatticeCell& c, Corner corner) {
  const int hashes[4] = {c.hash_00, c.hash_10, c.hash_01, c.hash_11};
  const double weights[4] = {c.w00, c.w10, c.w01, c.w11};
  const bool upper_x = corner.column & 1, upper_y = corner.column & 2;
  return {LatticeCell::corner_numbers(hashes[corner.column], c.z + (corner.upper_z ? 1 : 0)),
          weights[corner.column] * (corner.upper_z ? c.sz : c.tz), upper_x ? c.x1 : c.x0,
          upper_y ? c.y1 : c.y0, corner.upper_z ? c.z1 : c.z0};
}

double lattice_noise(const glm::dvec3& p) {
  const LatticeCell cell(p);
  double sum = 0.0;
  for (const Corner corner : kNoiseOrder) {
    const CornerView v = view(cell, corner);
    sum += corner_term(v.numbers, v.weight, v.x, v.y, v.z);
  }
  return sum;
}

// ---- Perlin's gradient noise (generator 3) --------------------------------------------------

constexpr int kGradients = 2048;
constexpr double kRollover = 10000000.023157213;  // shifts every coordinate positive

struct PerlinTables {
  std::array<int, 2 * (kGradients + 1)> permutation{};
  std::array<glm::dvec3, 2 * (kGradients + 1)> gradients{};

  PerlinTables() {
    TableRandom random(1);
    for (int i = 0; i < kGradients; ++i) gradients[i] = random_unit_vector(random);
    for (int i = 0; i < kGradients; ++i) permutation[i] = i;
    // POV-Ray's shuffle runs from index 2048 (still 0) down, two at a time.
    for (int i = kGradients; i > 0; i -= 2)
      std::swap(permutation[i], permutation[random.next15() % kGradients]);
    for (int i = 0; i < kGradients + 2; ++i) {
      permutation[kGradients + i] = permutation[i];
      gradients[kGradients + i] = gradients[i];
    }
  }

  // Components in [-1, 1) on a 1/2048 grid, redrawn until the length is in [sqrt(1e-5), 1].
  static glm::dvec3 random_unit_vector(TableRandom& random) {
    for (;;) {
      glm::dvec3 v;
      for (int j = 0; j < 3; ++j)
        v[j] = static_cast<double>(random.next15() % (kGradients << 1) - kGradients) /
               static_cast<double>(kGradients);
      const double length_squared = v.x * v.x + v.y * v.y + v.z * v.z;
      if (length_squared > 1.0 || length_squared < 1.0e-5) continue;
      const double reciprocal = 1.0 / std::sqrt(length_squared);
      return {v.x * reciprocal, v.y * reciprocal, v.z * reciprocal};
    }
  }
};

const PerlinTables& perlin_tables() {
  static const PerlinTables tables;
  return tables;
}

struct PerlinAxis {
  int b0, b1;     // the two gradient cells along this axis
  double r0, r1;  // offsets from them
};

PerlinAxis perlin_axis(double x) {
  const double t = x + kRollover;
  const int it = static_cast<int>(std::floor(t));
  const int b0 = it & (kGradients - 1);
  const double r0 = t - it;
  return {b0, (b0 + 1) & (kGradients - 1), r0, r0 - 1.0};
}

double lerp(double t, double a, double b) { return a + t * (b - a); }

double gradient_dot(const glm::dvec3& g, double x, double y, double z) { return x * g.x + y * g.y + z * g.z; }

double perlin_noise(const glm::dvec3& p) {
  const PerlinTables& t = perlin_tables();
  const PerlinAxis ax = perlin_axis(p.x), ay = perlin_axis(p.y), az = perlin_axis(p.z);
  const int i = t.permutation[ax.b0], j = t.permutation[ax.b1];
  const int b00 = t.permutation[i + ay.b0], b10 = t.permutation[j + ay.b0];
  const int b01 = t.permutation[i + ay.b1], b11 = t.permutation[j + ay.b1];
  const double sx = s_curve(ax.r0), sy = s_curve(ay.r0), sz = s_curve(az.r0);
  // One z layer: bilinear in x then y.
  const auto layer = [&](int bz, double rz) {
    const double a = lerp(sx, gradient_dot(t.gradients[b00 + bz], ax.r0, ay.r0, rz),
                          gradient_dot(t.gradients[b10 + bz], ax.r1, ay.r0, rz));
    const double b = lerp(sx, gradient_dot(t.gradients[b01 + bz], ax.r0, ay.r1, rz),
                          gradient_dot(t.gradients[b11 + bz], ax.r1, ay.r1, rz));
    return lerp(sy, a, b);
  };
  const double c = layer(az.b0, az.r0);
  const double d = layer(az.b1, az.r1);
  return lerp(sz, c, d);
}

double clamp01(double x) {
  if (x < 0.0) x = 0.0;
  if (x > 1.0) x = 1.0;
  return x;
}

}  // namespace

int lattice_hash(int x, int y, int z) {
  const auto& h = lattice_tables().hash;
  return h[h[h[x & 0xFFF] ^ (y & 0xFFF)] ^ (z & 0xFFF)];
}

double noise(const glm::dvec3& p, int generator) {
  // The constants are POV-Ray's corrections for the ranges the tables actually produce.
  if (generator == 3) return clamp01(0.5 * (1.59 * perlin_noise(p) + 0.985));
  double sum = lattice_noise(p);
  if (generator == 2) {
    sum += 1.05242;
    sum *= 0.48985582;
  } else {
    sum = sum + 0.5;
  }
  return clamp01(sum);
}

glm::dvec3 dnoise(const glm::dvec3& p) {
  const LatticeCell cell(p);
  glm::dvec3 result(0.0);
  bool first = true;
  for (const Corner corner : kDNoiseOrder) {
    const CornerView v = view(cell, corner);
    // x, y and z read the corner's numbers at 0, 8 and 16 further on.
    for (int axis = 0; axis < 3; ++axis) {
      const double term = corner_term(v.numbers + 8 * axis, v.weight, v.x, v.y, v.z);
      result[axis] = first ? term : result[axis] + term;
    }
    first = false;
  }
  return result;
}

double turbulence(const glm::dvec3& p, const TurbulenceParams& params, int generator) {
  const bool remapped = generator > 1;
  const auto octave = [&](const glm::dvec3& q) {
    return remapped ? 2.0 * noise(q, generator) - 0.5 : noise(q, generator);
  };
  double value = octave(p);
  if (remapped) value = std::min(std::max(value, 0.0), 1.0);
  double l = params.lambda, o = params.omega;  // widened once; the products are in double
  for (int i = 2; i <= params.octaves; ++i) {
    value += o * octave(p * l);
    if (i < params.octaves) {
      l *= params.lambda;
      o *= params.omega;
    }
  }
  return value;
}

glm::dvec3 dturbulence(const glm::dvec3& p, const TurbulenceParams& params) {
  glm::dvec3 result = dnoise(p);
  double l = params.lambda, o = params.omega;
  for (int i = 2; i <= params.octaves; ++i) {
    const glm::dvec3 value = dnoise(p * l);
    result.x += o * value.x;
    result.y += o * value.y;
    result.z += o * value.z;
    if (i < params.octaves) {
      l *= params.lambda;
      o *= params.omega;
    }
  }
  return result;
}

}  // namespace povc::trace
