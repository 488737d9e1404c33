#include "trace/tiling_penrose.h"

#include <algorithm>
#include <cmath>

namespace povc::trace {

namespace {

// The Penrose tilings' golden ratio and angles, as POV-Ray's literals round.
constexpr double kPhi = 1.6180339887498948482045868343656;
constexpr double kInvPhi = 0.61803398874989484820458683436564;
constexpr double kSqrPhi = 2.6180339887498948482045868343656;
constexpr double kInvSqrPhi = 0.38196601125010515179541316563436;
constexpr double kSin18 = 0.30901699437494742410229341718282;
constexpr double kSin36 = 0.58778525229247312916870595463907;
constexpr double kSin54 = 0.80901699437494742410229341718282;
constexpr double kSin72 = 0.95105651629515357211643933337938;
constexpr double kSin108 = kSin72, kSin144 = kSin36;
constexpr double kCos18 = kSin72, kCos36 = kSin54, kCos72 = kSin18;
constexpr double kCos108 = -kCos72, kCos144 = -kCos36;
constexpr double kTan72 = 3.0776835371752534025702905760369;
constexpr double kTan36 = 0.72654252800536088589546675748062;
constexpr double kTan18 = 0.32491969623290632615587141221513;
constexpr double kTan54 = 1.3763819204711735382072095819109;
constexpr double kTan126 = -kTan54, kTan162 = -kTan18;
constexpr double kSin162 = kSin18, kCos162 = -kCos18;
constexpr double kTan108 = -kTan72, kTan144 = -kTan36;
constexpr double kTilingEpsilon = 1e-6;
constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

double max3(double a, double b, double c) { return std::max(std::max(a, b), c); }

// Penrose's kite and dart (26) and rhombs (27): the point in a half kite or half dart is taken
// down `depth` levels of the tiles' deflation, each scaled by the golden ratio, to the tile it
// is in; kites (or wide rhombs) get the upper half of [0, 1], darts (narrow rhombs) the lower.
double penrose_halfdart(double x, double z, int depth, bool rhombs);

double penrose_halfkite(double x, double z, int depth, bool rhombs) {
  z = std::abs(z);
  if (depth > 0) {
    if (z < (x - kInvPhi) * kTan144) return penrose_halfdart(x * kPhi, z * kPhi, depth - 1, rhombs);
    x -= kCos36;
    z -= kSin36;
    const double rx = x * kCos108 - z * kSin108;
    const double rz = z * kCos108 + x * kSin108;
    return penrose_halfkite(rx * kPhi, rz * kPhi, depth - 1, rhombs);
  }
  if (rhombs) {
    if (z < (x - kInvPhi) * kTan72) {
      const double d1 = std::abs(kSin72 * (x - kInvPhi) - kCos72 * z) * 5.55;
      const double d2 = std::abs(kSin108 * (x - 1) - kCos108 * z) * 5.55;
      return max3(1.0 - d1 / 2, 1.0 - d2 / 2, 0.5 + kTilingEpsilon);
    }
    const double d1 = std::abs(z) * 5.55;
    const double d2 = std::abs(kSin72 * (x - kInvPhi) - kCos72 * z) * 5.55;
    return std::min(max3(0.5 - d1 / 2, 0.5 - d2 / 2, 0.0), 0.5 - kTilingEpsilon);
  }
  const double d1 = std::abs(kSin36 * x - kCos36 * z) * 4.46;
  const double d2 = std::abs(kSin108 * (x - 1) - kCos108 * z) * 4.46;
  return std::min(max3(0.5 - d1 / 2, 0.5 - d2 / 2, 0.0), 0.5 - kTilingEpsilon);
}

double penrose_halfdart(double x, double z, int depth, bool rhombs) {
  z = std::abs(z);
  if (depth > 0) {
    if (z < (x - kInvPhi) * kTan108) {
      const double rx = x * kCos36 + z * kSin36;
      const double rz = z * kCos36 - x * kSin36;
      return penrose_halfkite(rx * kPhi, rz * kPhi, depth - 1, rhombs);
    }
    x -= 1;
    const double rx = x * kCos144 + z * kSin144;
    const double rz = z * kCos144 - x * kSin144;
    return penrose_halfdart(rx * kPhi, rz * kPhi, depth - 1, rhombs);
  }
  if (rhombs) {
    const double d1 = std::abs(kSin36 * x - kCos36 * z) * 5.55;
    const double d2 = std::abs(kSin144 * (x - 1) - kCos144 * z) * 5.55;
    return std::min(max3(0.5 - d1 / 2, 0.5 - d2 / 2, 0.0), 0.5 - kTilingEpsilon);
  }
  const double d1 = std::abs(z) * 4.46;
  const double d2 = std::abs(kSin144 * (x - 1) - kCos144 * z) * 4.46;
  return max3(1.0 - d1 / 2, 1.0 - d2 / 2, 0.5 + kTilingEpsilon);
}

// The point turned into the tenth of the plane (a mirrored fifth) the deflation starts from.
void penrose_fold(double& x, double& z, double r) {
  z = std::abs(z);
  if (x < r * kCos36) {
    const bool far = x < r * kCos108;
    const double s = far ? kSin144 : kSin72;
    const double c = far ? kCos144 : kCos72;
    const double rx = x * c + z * s;
    const double rz = z * c - x * s;
    x = rx;
    z = std::abs(rz);
  }
}

}  // namespace

double penrose_p2_p3(double x, double z, bool rhombs) {
  const double r = std::sqrt(x * x + z * z);
  if (r <= kEpsilon) return 1.0;
  penrose_fold(x, z, r);
  if (rhombs) {
    x *= kInvPhi;
    z *= kInvPhi;
  }
  const double dist = std::abs(kSin108 * x - kCos108 * z) / kCos18;
  int depth = std::max(0, static_cast<int>(std::ceil(std::log(dist) / std::log(kSqrPhi))));
  x *= std::pow(kInvSqrPhi, depth);
  z *= std::pow(kInvSqrPhi, depth);
  if (depth % 2) {
    const double rx = x * kCos36 + z * kSin36;
    const double rz = z * kCos36 - x * kSin36;
    x = rx;
    z = std::abs(rz);
  }
  return penrose_halfkite(x, z, depth * 2, rhombs);
}


namespace {

// Penrose's first tiling (25), of pentagons (three kinds by their neighbours), stars, boats and
// diamonds, each sixth of [0, 1] one of them; its deflation steps through the tiles as POV-Ray's.
double p1_pentagon1(double x, double z, int depth);
double p1_pentagon2(double x, double z, int depth, bool inside_quad);
double p1_pentagon3(double x, double z, int depth, bool inside_wedge);
double p1_star(double x, double z, int depth);
double p1_boat(double x, double z, int depth, bool inside_wedge);
double p1_diamond(double x, double z, int depth, bool side_a);

void p1_fold(double& x, double& z) { penrose_fold(x, z, std::sqrt(x * x + z * z)); }

double p1_pentagon_distance(double x) { return std::abs(x - 0.5 / kTan36) * 5.55 * kInvPhi; }

// The value within a tile's sixth, `low` to `high`, from its edge distance.
double p1_value(double top, double dist, double low, double high) {
  return std::min(std::max(top - dist / 6, low), high);
}

double p1_pentagon1(double x, double z, int depth) {
  z = std::abs(z);
  p1_fold(x, z);
  if (depth <= 0) return p1_value(1.0 / 6, p1_pentagon_distance(x), 0.0, 1.0 / 6 - kTilingEpsilon);
  if (z < (x - 0.5 / kTan36) * kTan54 + 0.5) {
    const double rx = x - 0.5 / kTan36 - kInvPhi * 0.5 * kCos72 / kSin36;
    return p1_pentagon2(rx * kPhi, z * kPhi, depth - 1, false);
  }
  const double rx = x * kCos36 + z * kSin36;
  const double rz = z * kCos36 - x * kSin36;
  return p1_star(rx * kPhi, rz * kPhi, depth - 1);
}

double p1_pentagon2(double x, double z, int depth, bool inside_quad) {
  z = std::abs(z);
  if (depth <= 0) {
    p1_fold(x, z);
    return p1_value(2.0 / 6, p1_pentagon_distance(x), 1.0 / 6 + kTilingEpsilon, 2.0 / 6 - kTilingEpsilon);
  }
  if (inside_quad) {
    if (z < (x - kInvSqrPhi * 0.5 / kSin36) * kTan54)
      return p1_pentagon1((x - 0.5 / kSin36) * kPhi, z * kPhi, depth - 1);
    if (z < (x - kInvSqrPhi * 0.5 / kSin36) * kTan162) return p1_diamond(-x * kPhi, z * kPhi, depth - 1, true);
    const double rx = x * kCos108 - z * kSin108 + kInvPhi * 0.5 / kSin36;
    const double rz = z * kCos108 + x * kSin108;
    return p1_pentagon2(rx * kPhi, rz * kPhi, depth - 1, true);
  }
  if (z < (x + 0.5 / kSin36) * kTan18) {
    const double rx = x + 0.5 / kSin36 - kInvSqrPhi * 0.5 / kSin36;
    return p1_diamond(rx * kPhi, z * kPhi, depth - 1, false);
  }
  const double rx = -(x * kCos36 + z * kSin36) - kCos72 * 0.5 / kSin36;
  const double rz = (z * kCos36 - x * kSin36) - kSin72 * 0.5 / kSin36;
  return p1_pentagon3(rx * kPhi, rz * kPhi, depth - 1, false);
}

double p1_pentagon3(double x, double z, int depth, bool inside_wedge) {
  z = std::abs(z);
  if (depth <= 0) {
    p1_fold(x, z);
    return p1_value(3.0 / 6, p1_pentagon_distance(x), 2.0 / 6 + kTilingEpsilon, 3.0 / 6 - kTilingEpsilon);
  }
  if (inside_wedge && x > kInvSqrPhi * 0.5 * kCos72 / kSin36) {
    const double rx = -(x - kInvSqrPhi * 0.5 * kCos72 / kSin36 - kInvPhi * 0.5 / kTan36);
    return p1_pentagon2(rx * kPhi, z * kPhi, depth - 1, true);
  }
  if (!inside_wedge && x < 0.5 * kCos108 / kSin36) {
    const double rx = x * kCos144 + z * kSin144 - 0.5 / kSin36;
    const double rz = z * kCos144 - x * kSin144;
    return p1_pentagon2(rx * kPhi, rz * kPhi, depth - 1, false);
  }
  if (!inside_wedge && z > (x - kInvSqrPhi * 0.5 / kSin36) * kTan126) {
    const double rx = -(x * kCos36 - z * kSin36) - kCos72 * 0.5 / kSin36;
    const double rz = (z * kCos36 + x * kSin36) - kSin72 * 0.5 / kSin36;
    return p1_pentagon3(rx * kPhi, rz * kPhi, depth - 1, false);
  }
  return p1_boat(x * kPhi, z * kPhi, depth - 1, inside_wedge);
}

double p1_star_distance(double x, double z) {
  return std::abs(kSin162 * (x - kPhi * 0.5 / kSin36) - kCos162 * z) * 5.55 * kInvPhi;
}

double p1_star(double x, double z, int depth) {
  z = std::abs(z);
  if (depth <= 0)
    return p1_value(4.0 / 6, p1_star_distance(x, z), 3.0 / 6 + kTilingEpsilon, 4.0 / 6 - kTilingEpsilon);
  if (x < kInvPhi * 0.5 / kTan36) return p1_pentagon1(x * kPhi, z * kPhi, depth - 1);
  return p1_pentagon3(-(x - kInvPhi / kTan36) * kPhi, z * kPhi, depth - 1, true);
}

double p1_boat(double x, double z, int depth, bool inside_wedge) {
  z = std::abs(z);
  if (depth <= 0) {
    const double d1 = std::abs(x - kInvPhi * 0.5 * kCos72 / kSin36) * 5.55 * kInvPhi;
    x = -x;
    p1_fold(x, z);
    const double d2 = p1_star_distance(x, z);
    return std::min(max3(5.0 / 6 - d1 / 6, 5.0 / 6 - d2 / 6, 4.0 / 6 + kTilingEpsilon), 5.0 / 6 - kTilingEpsilon);
  }
  if (inside_wedge && x > kPhi * 0.5 * kCos108 / kSin36) return p1_pentagon1(-x * kPhi, z * kPhi, depth - 1);
  double rx = x, rz = z;
  if (!inside_wedge) {
    rx = x * kCos72 - z * kSin72;
    rz = z * kCos72 + x * kSin72;
  }
  rx += 0.5 / kSin36;
  return p1_pentagon3(rx * kPhi, rz * kPhi, depth - 1, true);
}

double p1_diamond(double x, double z, int depth, bool side_a) {
  z = std::abs(z);
  if (depth > 0)
    return side_a ? p1_pentagon1(x * kPhi, z * kPhi, depth - 1) : p1_pentagon3(x * kPhi, z * kPhi, depth - 1, true);
  const double dist = std::abs(kSin18 * (x + kInvPhi * 0.5 / kSin36) - kCos18 * z) * 5.55 * kInvPhi;
  return p1_value(6.0 / 6, dist, 5.0 / 6 + kTilingEpsilon, 6.0 / 6 - kTilingEpsilon);
}

}  // namespace

double penrose_p1(double x, double z) {
  const double r = std::sqrt(x * x + z * z);
  if (r <= kEpsilon) return 1.0;
  penrose_fold(x, z, r);
  const double dist = x * 2 * kTan36;
  int depth = std::max(0, static_cast<int>(std::ceil(std::log(dist) / std::log(kSqrPhi * kSqrPhi))));
  x *= std::pow(kInvSqrPhi * kInvSqrPhi, depth);
  z *= std::pow(kInvSqrPhi * kInvSqrPhi, depth);
  return p1_pentagon1(x, z, depth * 4);
}


}  // namespace povc::trace
