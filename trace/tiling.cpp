#include "trace/tiling.h"

#include <algorithm>
#include <cmath>

namespace povc::trace {

namespace {

// POV-Ray's constants, as its literals round.
constexpr double kSqrt3 = 1.7320508075688772935274463415059;
constexpr double kSqrt3Half = 0.86602540378443864676372317075294;
constexpr double kSqrt2 = 1.4142135623730950488016887242097;
constexpr double kSqrt2Half = 0.70710678118654752440084436210485;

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

// v moved into [0, period).
double wrap(double v, double period) { return v - period * std::floor(v / period); }

// 0 at the middle of a unit span, 1 at its ends.
double from_middle(double v) { return 2.0 * std::abs(v - 0.5); }
// 0 within half a unit of the origin, rising to 1 a unit away (a tile two units long).
double from_long_middle(double v) { return 2.0 * (std::max(std::abs(v), 0.5) - 0.5); }

double square(double x, double z) {
  x = std::abs(x);
  z = std::abs(z);
  return std::max(from_middle(x - std::floor(x)), from_middle(z - std::floor(z)));
}

double hexagon(double x, double z) {
  x = wrap(x + 0.5, 3.0);
  z = wrap(z, kSqrt3);
  // Folded by the hexagons' symmetries into one corner.
  if (z > kSqrt3Half) z = kSqrt3 - z;
  if (x > 1.5) {
    x -= 1.5;
    z = kSqrt3Half - z;
  }
  if (kSqrt3 * x + z < kSqrt3Half) {
    x = 0.5 - x;
    z = kSqrt3Half - z;
  }
  if (x > 1.0) x = 2.0 - x;
  const double across = 1.0 - z / kSqrt3Half;
  const double slanted = 1.0 - (kSqrt3 * x + z - kSqrt3Half) / kSqrt3;
  return std::clamp(std::max(across, slanted), 0.0, 1.0);
}

double triangle(double x, double z) {
  x -= std::floor(x);
  z = wrap(z, kSqrt3);
  int kind = 0;  // the up and the down triangles
  if (z > kSqrt3Half) {
    z = kSqrt3 - z;
    kind = 1 - kind;
  }
  if (x > 0.5) x = 1.0 - x;
  if (x != 0.0) {
    if (z / x > kSqrt3) {
      z = kSqrt3Half - z;
      x = 0.5 - x;
      kind = 1 - kind;
    }
  } else {
    z = kSqrt3Half - z;
    x = 0.5;
  }
  const double d1 = 1.0 - z * 2.0 * kSqrt3;
  const double d2 = 1.0 - (kSqrt3 * x - z) * kSqrt3;
  return kind / 2.0 + 0.5 * std::max(d1, d2);
}

// A lozenge's distance in its folded corner (lozenge, and rhombus once rotated).
double lozenge_corner(double x, double z) {
  if (2.0 * z > kSqrt3Half) {
    z = kSqrt3Half - z;
    x = 1.5 - x;
  }
  if (x > 0.75) x -= 1.0;
  if (x != 0.0 && z / x > kSqrt3) {
    z = kSqrt3Half - z;
    x = 0.5 - x;
  }
  const double d1 = 1.0 - z * 4.0 * kSqrt3 / 3.0;
  const double d2 = 1.0 - std::abs(kSqrt3 * x - z) * kSqrt3 * 2.0 / 3.0;
  return std::max(d1, d2);
}

double lozenge(double x, double z) {
  x -= std::floor(x);
  z = wrap(z, kSqrt3);
  if (z > kSqrt3Half) {
    z -= kSqrt3Half;
    x += 0.5;
  }
  return lozenge_corner(x, z);
}

double rhombus(double x, double z) {
  x = wrap(x + 0.5, 3.0);
  z = wrap(z, kSqrt3);
  int kind = 0;  // the three orientations
  if (z > kSqrt3Half) {
    z = kSqrt3 - z;
    kind = 2 - kind;
  }
  if (x > 1.5) {
    x -= 1.5;
    z = kSqrt3Half - z;
    kind = 2 - kind;
  }
  if (x < 0.5) {
    x = 1.0 - x;
    kind = 2 - kind;
  }
  x -= 0.5;
  if (x == 0.0 || z / x > kSqrt3) {
    // The upright rhombus turned onto the horizontal one at its right.
    const double rx = x / 2.0 + z * kSqrt3Half;
    const double rz = z / 2.0 - x * kSqrt3Half;
    x = rx;
    z = rz;
    kind = 1;
  }
  const double v = lozenge_corner(x, z) / 3.0 + kind / 3.0;
  return std::clamp(v, 0.0, 1.0);
}

// The offsets that take each unit cell of a block to its tile's corner, and the tile's kind.
struct Cell {
  double dx, dz, kind;
};

double rectangle(double x, double z) {
  x = wrap(x, 4.0);
  z = wrap(z, 4.0);
  // Horizontal (kind 1) and vertical (kind 0) 2x1 rectangles in a 4x4 block.
  static constexpr Cell kCells[16] = {
      {0, 1, 1}, {2, 0, 0}, {2, 0, 0}, {3, 0, 1}, {0, 1, 1}, {1, 2, 1}, {3, 1, 0}, {3, 1, 0},
      {0, 2, 0}, {1, 2, 1}, {2, 3, 1}, {4, 2, 0}, {1, 3, 0}, {1, 3, 0}, {2, 3, 1}, {3, 4, 1}};
  const int index = static_cast<int>(x) + static_cast<int>(z) * 4;
  // A point rounded onto the block's far edge is in no cell: POV-Ray leaves it as it is.
  const Cell c = index >= 0 && index < 16 ? kCells[index] : Cell{0, 0, 1};
  x -= c.dx;
  z -= c.dz;
  if (c.kind == 1.0) {
    x = from_middle(x);
    z = from_long_middle(z);
  } else {
    x = from_long_middle(x);
    z = from_middle(z);
  }
  return std::abs(std::max(x, z) / 2.0 + c.kind / 2.0);
}

double octa_square(double x, double z) {
  const double period = kSqrt2 + 1.0;
  z = std::abs(wrap(z, period) - (kSqrt2Half + 0.5));
  x = std::abs(wrap(x, period) - (kSqrt2Half + 0.5));
  if (z > x) std::swap(x, z);
  if (x + z < kSqrt2Half) return (x + z) / kSqrt2;  // the square
  const double d1 = 1.0 - z;
  const double d2 = (kSqrt2 + kSqrt2Half - (x + z)) / kSqrt2;
  return std::max(0.500000000001, std::max(d1, d2));
}

double square_triangle(double x, double z) {
  x -= std::floor(x);
  z = wrap(z, kSqrt3 + 2.0);
  if (z > kSqrt3Half + 1.0) {
    z -= kSqrt3Half + 1.0;
    x += x > 0.5 ? -0.5 : 0.5;
  }
  if (x > 0.5) x = 1.0 - x;
  z -= 1.0;
  if (z > 0.0) {  // a triangle
    int kind = 0;
    if (x != 0.0) {
      if (z / x > kSqrt3) {
        z = kSqrt3Half - z;
        x = 0.5 - x;
        kind = 1;
      }
    } else {
      z = kSqrt3Half - z;
      x = 0.5;
      kind = 1;
    }
    const double d1 = 1.0 - 2.0 * z * kSqrt3;
    const double d2 = 1.0 - (kSqrt3 * x - z) * kSqrt3;
    return (kind + std::max(d1, d2)) / 3.0;
  }
  if (z < -0.5) z = -1.0 - z;  // a square
  if (x > 0.5) x = 1.0 - x;
  const double d1 = std::min(2.0 + 2.0 * kSqrt3 * std::abs(x), 3.0);
  const double d2 = std::min(2.0 + 2.0 * kSqrt3 * std::abs(z), 3.0);
  return (5.0000001 - std::min(d1, d2)) / 3.0;
}

double hexa_triangle(double x, double z) {
  x = wrap(x + 0.5, 2.0);
  z = wrap(z, 2.0 * kSqrt3);
  int kind = 0;
  if (z > kSqrt3) {
    z -= kSqrt3;
    x += x < 1.0 ? 1.0 : -1.0;
  }
  if (z > kSqrt3Half) {
    z = kSqrt3 - z;
    kind = 1;
  }
  if (x > 1.0) x = 2.0 - x;
  if (kSqrt3 * x + z < kSqrt3Half) {  // a triangle
    const double d1 = 1.0 - z * 2.0 * kSqrt3;
    const double d2 = 1.0 + (kSqrt3 * x + z - kSqrt3Half) * kSqrt3;
    return (kind + std::max(d1, d2)) / 3.0;
  }
  const double d1 = 2.0 + 2.0 * (z * kSqrt3);  // the hexagon
  const double d2 = 2.0 + 2.0 * (kSqrt3 * x + z - kSqrt3Half) * kSqrt3Half;
  return std::max(5.0 - std::min(d1, d2), 2.0000001) / 3.0;
}

double square_offset(double x, double z) {
  z = wrap(z, 2.0);
  if (z > 1.0) {
    x += 0.5;
    z -= 1.0;
  }
  x -= std::floor(x);
  return std::max(from_middle(x), from_middle(z));
}

// A central square (kind 0) and 2x1 rectangles around it in a 3x3 block, after x and z are in it.
double square_rectangle_block(double x, double z) {
  static constexpr Cell kCells[9] = {{0, 1, 2}, {2, 0, 1}, {2, 0, 1}, {0, 1, 2}, {1, 1, 0},
                                     {2, 2, 2}, {1, 2, 1}, {1, 2, 1}, {2, 2, 2}};
  const int index = static_cast<int>(x) + static_cast<int>(z) * 3;
  double kind = 2.0;
  if (index >= 0 && index < 9) {
    x -= kCells[index].dx;
    z -= kCells[index].dz;
    kind = kCells[index].kind;
  }
  if (kind == 1.0) {
    x = from_long_middle(x);
    z = from_middle(z);
  } else if (kind == 2.0) {
    x = from_middle(x);
    z = from_long_middle(z);
  } else {
    x = from_middle(x);
    z = from_middle(z);
  }
  return (std::max(x, z) + kind) / 3.0;
}

double square_rectangle(double x, double z) { return square_rectangle_block(wrap(x, 3.0), wrap(z, 3.0)); }

// The same block mirrored about its corners, so the rectangles turn both ways.
double rectangle_square(double x, double z) {
  return square_rectangle_block(std::abs(wrap(x, 6.0) - 3.0), std::abs(wrap(z, 6.0) - 3.0));
}

// A square with four squares inside, turned 45 degrees: the point folded into a quarter.
struct Quarter {
  double x, z;
  int cell;
  bool x_negative, z_negative;
};
Quarter quarter(double x, double z) {
  x = wrap(x * kSqrt2, 4.0) - 2.0;
  z = wrap(z * kSqrt2, 4.0) - 2.0;
  Quarter q{std::abs(x), std::abs(z), 0, x < 0, z < 0};
  q.cell = static_cast<int>(q.x) + static_cast<int>(q.z) * 2;
  return q;
}

double square_internal(double x, double z) {
  const Quarter q = quarter(x, z);
  switch (q.cell) {
    case 0:
      return std::max(2.0 * std::max(q.x - 0.5, 0.0), 2.0 * std::max(q.z - 0.5, 0.0)) / 3.0;
    case 1: {
      double v = (2.0 + std::abs(1.5 - q.x) * 2.0) / 3.0;
      if (q.z > 0.5) v = std::max(v, (3.0 - kSqrt2 * std::abs(q.x - q.z)) / 3.0);
      return v;
    }
    case 2: {
      double v = (1.0 + std::abs(1.5 - q.z) * 2.0) / 3.0;
      if (q.x > 0.5) v = std::max(v, (2.0 - kSqrt2 * std::abs(q.x - q.z)) / 3.0);
      return v;
    }
    case 3:
      if (q.x > q.z)
        return std::max((2.0 + std::abs(1.5 - q.x) * 2.0) / 3.0, (3.0 - kSqrt2 * std::abs(q.z - q.x)) / 3.0);
      return std::max((1.0 + std::abs(1.5 - q.z) * 2.0) / 3.0, (2.0 - kSqrt2 * std::abs(q.x - q.z)) / 3.0);
    default: return 0.0;
  }
}

double square_internal_5(double x, double z) {
  const Quarter q = quarter(x, z);
  const double mir_x = q.x_negative ? 1.0 : 0.0;
  const double mir_z = q.z_negative ? 2.0 : 3.0;
  switch (q.cell) {
    case 0:
      return (4.000001 + std::max(2.0 * std::max(q.x - 0.5, 0.0), 2.0 * std::max(q.z - 0.5, 0.0))) / 5.0;
    case 1: {
      double v = std::abs(1.5 - q.x) * 2.0;
      if (q.z > 0.5) v = std::max(v, 1.0 - kSqrt2 * std::abs(q.x - q.z));
      return (v + mir_x) / 5.0;
    }
    case 2: {
      double v = std::abs(1.5 - q.z) * 2.0;
      if (q.x > 0.5) v = std::max(v, 1.0 - kSqrt2 * std::abs(q.x - q.z));
      return (v + mir_z) / 5.0;
    }
    case 3:
      if (q.x > q.z)
        return (std::max(std::abs(1.5 - q.x) * 2.0, 1.0 - kSqrt2 * std::abs(q.z - q.x)) + mir_x) / 5.0;
      return (std::max(std::abs(1.5 - q.z) * 2.0, 1.0 - kSqrt2 * std::abs(q.x - q.z)) + mir_z) / 5.0;
    default: return 0.0;
  }
}

double square_double(double x, double z) {
  x = wrap(x, 5.0);
  z = wrap(z, 5.0);
  // 1x1 squares (kind 0) and 2x2 squares in a 5x5 block.
  constexpr double kBig = 0.50000001;
  static constexpr Cell kCells[25] = {
      {0, 0, 0},    {2, 0, kBig}, {2, 0, kBig}, {4, 1, kBig}, {4, 1, kBig}, {1, 2, kBig}, {1, 2, kBig},
      {2, 1, 0},    {4, 1, kBig}, {4, 1, kBig}, {1, 2, kBig}, {1, 2, kBig}, {3, 3, kBig}, {3, 3, kBig},
      {4, 2, 0},    {0, 4, kBig}, {1, 3, 0},    {3, 3, kBig}, {3, 3, kBig}, {5, 4, kBig}, {0, 4, kBig},
      {2, 5, kBig}, {2, 5, kBig}, {3, 4, 0},    {5, 4, kBig}};
  const int index = static_cast<int>(x) + static_cast<int>(z) * 5;
  double kind = kBig;
  if (index >= 0 && index < 25) {
    x -= kCells[index].dx;
    z -= kCells[index].dz;
    kind = kCells[index].kind;
  }
  if (kind != 0.0) {
    x = from_long_middle(x);
    z = from_long_middle(z);
  } else {
    x = from_middle(x);
    z = from_middle(z);
  }
  return std::abs(std::max(x, z) / 2.0 + kind);
}


// Tilings 16 and 17 fold the plane into one corner of a hexagon with squares and triangles
// around it; `turned`, `mirror_x` and `mirror_z` record the folds (17 colours by them).
struct HexaSquareFold {
  double x, z;
  int mirror_x = 0, mirror_z = 0, turned = 0;
};
HexaSquareFold hexa_square_fold(double x, double z) {
  x = wrap(x + 0.5, 3.0 + kSqrt3);
  z -= 2.0 * (1.0 + kSqrt3) * std::floor(z / ((kSqrt3 + 1.0) * 2.0));
  HexaSquareFold f{x, z};
  if (f.x > kSqrt3Half + 1.5) {
    f.x -= kSqrt3Half + 1.5;
    f.z += f.z < kSqrt3 + 1.0 ? kSqrt3Half + 0.5 : -1 * (kSqrt3Half + 0.5);
  }
  if (f.z > kSqrt3 + 1.0) f.z -= kSqrt3 + 1.0;
  if (f.z > 0.5 + kSqrt3Half) {
    f.z = kSqrt3 + 1.0 - f.z;
    f.mirror_z = 1 - f.mirror_z;
  }
  if (f.x > 1.0 + kSqrt3Half) {
    f.x = kSqrt3 + 2.0 - f.x;
    f.mirror_x = 1 - f.mirror_x;
  }
  if (kSqrt3 * f.x + f.z < kSqrt3Half + 2.0 && f.x < 0.5 + kSqrt3Half) {
    // A triangle or a square: turned about the corner into the lower part.
    const double cz = f.z - (0.5 + kSqrt3Half);
    const double cx = f.x - (1.0 + kSqrt3Half);
    f.x = (cx / 2.0) - (cz * kSqrt3Half) + (1.0 + kSqrt3Half);
    f.z = (cz / 2.0) + (cx * kSqrt3Half) + (0.5 + kSqrt3Half);
    f.turned = 1;
    if (f.z < 0) f.z *= -1;
    if (f.x > 1.0 + kSqrt3Half) {
      f.x = kSqrt3 + 2.0 - f.x;
      f.mirror_x = 1 - f.mirror_x;
      f.mirror_z = 1 - f.mirror_z;
    }
  }
  return f;
}

// Which of the fold's tiles the point is in, and its distance there.
enum class HexaSquareTile { Hexagon, Square, Triangle, None };
HexaSquareTile hexa_square_tile(double& x, double& z, double& distance) {
  if (!(kSqrt3 * x + z < kSqrt3Half + 2.0) && !(z < 0.5)) {
    z = std::abs(z - 0.5);
    x = std::abs(x - kSqrt3Half);
    const double d1 = 2 * z * kSqrt3;
    const double d2 = (kSqrt3 * x + z) * kSqrt3 - 1.5;
    distance = std::min(d1, d2);
    return HexaSquareTile::Hexagon;
  }
  if (!(z < 0.5)) return HexaSquareTile::None;
  if (x > kSqrt3Half + 0.5) {
    x -= kSqrt3Half + 0.5;
    z -= 0.5;
    const double d1 = std::max(1.0 + z * 2 * kSqrt3, 0.0);
    const double d2 = std::max(1.0 - x * 2 * kSqrt3, 0.0);
    distance = std::max(d1, d2);
    return HexaSquareTile::Square;
  }
  x = std::abs(x - (kSqrt3Half + 0.5));
  const double d2 = (kSqrt3 * z + x) * kSqrt3 + 0.5;
  const double d1 = 2.0 - (x * 2.0 * kSqrt3);
  distance = std::max(d1, d2);
  return HexaSquareTile::Triangle;
}

double hexa_square_triangle(double x, double z) {
  HexaSquareFold f = hexa_square_fold(x, z);
  double d = 0;
  switch (hexa_square_tile(f.x, f.z, d)) {
    case HexaSquareTile::Hexagon: return std::max(3.0 - d, 2.0000001) / 3.0;
    case HexaSquareTile::Square:
    case HexaSquareTile::Triangle: return d / 3.0;
    case HexaSquareTile::None: break;
  }
  return 0.0;
}

double hexa_square_triangle_6(double x, double z) {
  HexaSquareFold f = hexa_square_fold(x, z);
  double d = 0;
  switch (hexa_square_tile(f.x, f.z, d)) {
    case HexaSquareTile::Hexagon: return std::max(6.0 - d, 5.000001) / 6.0;
    case HexaSquareTile::Square:
      return (d + f.turned * (1.000001 + ((f.mirror_x + f.mirror_z) % 2))) / 6.0;
    case HexaSquareTile::Triangle: return (((f.turned + f.mirror_x) % 2 ? 2.0 : 3.0) + d) / 6.0;
    case HexaSquareTile::None: break;
  }
  return 0.0;
}

double rectangle_pair(double x, double z) {
  x = wrap(x, 4.0);
  z = wrap(z, 4.0);
  // Pairs of 2x1 rectangles, horizontal (kind 1) and vertical (kind 0), in a 4x4 block.
  static constexpr Cell kCells[16] = {
      {0, 1, 1}, {1, 1, 1}, {3, 0, 0}, {3, 0, 0}, {0, 1, 1}, {1, 1, 1}, {3, 1, 0}, {3, 1, 0},
      {1, 2, 0}, {1, 2, 0}, {2, 3, 1}, {3, 3, 1}, {1, 3, 0}, {1, 3, 0}, {2, 3, 1}, {3, 3, 1}};
  const int index = static_cast<int>(x) + static_cast<int>(z) * 4;
  const Cell c = index >= 0 && index < 16 ? kCells[index] : Cell{0, 0, 1};
  x -= c.dx;
  z -= c.dz;
  if (c.kind == 1.0) {
    x = from_middle(x);
    z = from_long_middle(z);
  } else {
    x = from_long_middle(x);
    z = from_middle(z);
  }
  return std::abs((std::max(x, z) + c.kind) / 2.0);
}

// A triangle's value in tilings 19 and 20, `kind` counting its folds.
double hexa_tri_triangle(double x, double z, int kind) {
  x -= 1.0 * std::floor(x / 1.0);
  z = wrap(z, kSqrt3);
  if (z > kSqrt3Half) {
    z = kSqrt3 - z;
    kind = 1 - kind;
  }
  if (x > 0.5) x = 1.0 - x;
  if (x != 0.0) {
    if (z / x > kSqrt3) {
      z = kSqrt3Half - z;
      x = 0.5 - x;
      kind = 1 - kind;
    }
  } else {
    z = kSqrt3Half - z;
    x = 0.5;
    kind = 1 - kind;
  }
  const double d1 = 1.0 - (z * 2 * kSqrt3);
  const double d2 = 1.0 - ((kSqrt3 * x - z) * kSqrt3);
  return (kind + std::max(d1, d2)) / 3.0;
}

// Hexagons among triangles, each row shifted by half a triangle to the right (19) or left (20).
double hexa_tri(double x, double z, bool right) {
  int row = static_cast<int>(z / kSqrt3Half);
  row /= 3;
  if (z < 0) row -= 1;
  x += (right ? 1 : -1) * (row / 2.0);
  z -= 3 * kSqrt3Half * std::floor(z / (3 * kSqrt3Half));
  x += 7.0;
  x -= 7.0 * std::floor(x / 7.0);
  if (right) {
    if (x > 4.5 && z > kSqrt3) {
      x -= 4.5;
      z -= kSqrt3Half;
    }
    if (x > 5.0 && z < kSqrt3Half) {
      x -= 5;
      z += kSqrt3;
    }
    if (x > 2.5 && z < kSqrt3) {
      x -= 2.5;
      z += kSqrt3Half;
    }
  } else {
    if (x > 2.0 && z < kSqrt3Half) {
      x -= 2.0;
      z += kSqrt3;
    }
    if (x > 4.5 && z < kSqrt3) {
      x -= 4.5;
      z += kSqrt3Half;
    }
    if (x > 2.5 && z > kSqrt3) {
      x -= 2.5;
      z -= kSqrt3Half;
    }
  }
  int kind = 0;
  int band = static_cast<int>(z / kSqrt3Half);
  if (band == 2) {
    band = 1;
    z = 2 * kSqrt3 - z;
    kind = 1;
  }
  if (!band || x > 2.0 || (z + kSqrt3 * x < kSqrt3) || (kSqrt3 * x - z > kSqrt3))
    return hexa_tri_triangle(x, z, kind);
  z -= kSqrt3Half;  // the hexagon
  if (x > 1.0) x = 2.0 - x;
  const double d1 = 2 + 2 * (z * kSqrt3);
  const double d2 = 2 + 2 * (kSqrt3 * x + z - kSqrt3Half) * kSqrt3Half;
  return std::max(5.0 - std::min(d1, d2), 2.000001) / 3.0;
}

double square_tri(double x, double z) {
  int kind = 0, turn = 0, beta = 0;
  x = wrap(x, 1.0 + kSqrt3);
  z = wrap(z, 1.0 + kSqrt3);
  if (z > 0.5 + kSqrt3Half) {
    z = 1.0 + kSqrt3 - z;
    kind = 1 - kind;
  }
  if (x > 0.5 + kSqrt3Half) {
    x = 1.0 + kSqrt3 - x;
    kind = 1 - kind;
    beta = 1;
  }
  const int xflop = (2.0 * x + (kSqrt3 - 1.0) * 2.0 * z / (kSqrt3 + 1.0) > kSqrt3) ? 1 : 0;
  const int zflop = (2.0 * z * kSqrt3 + (kSqrt3 - 3.0) * 2.0 * x / (kSqrt3 + 1.0) > kSqrt3) ? 1 : 0;
  switch (xflop + 2 * zflop) {
    case 0: turn = 2 * beta; break;
    case 1: {  // turned clockwise
      turn = beta ? 1 + 2 * kind : 3 - 2 * kind;
      const double t = x;
      x = z;
      z = kSqrt3Half + 0.5 - t;
      break;
    }
    case 2: {  // turned the other way
      turn = beta ? 3 - 2 * kind : 1 + 2 * kind;
      const double t = z;
      z = x;
      x = kSqrt3Half + 0.5 - t;
      break;
    }
    default:  // mirrored
      turn = beta ? 0 : 2;
      x = kSqrt3Half + 0.5 - x;
      z = kSqrt3Half + 0.5 - z;
      break;
  }
  if (x == 0.0) z = x = 0.0;
  double slope = (z * 2 * kSqrt3) - kSqrt3 + x * 2;
  if (slope < 0) {  // a triangle
    const double d1 = -1.5 / kSqrt3 * slope;
    const double d2 = 2.0 * x * kSqrt3;
    return (turn + 1.0 - std::min(d1, d2)) / 6.0;
  }
  slope = std::min(slope * (1.5 / kSqrt3), 1.0);  // a square
  if (kind) return std::min(std::max((-slope + 6.0) / 6.0, 5.000001 / 6.0), 1.0);
  return std::max(std::min((-slope + 5.0) / 6.0, 5.0 / 6.0), 4.000001 / 6.0);
}

double dodeca_tri(double x, double z) {
  int toggle = 0;  // flipped with each triangle folded over
  x = wrap(x, 2.0 + kSqrt3);
  z = wrap(z, 3.0 + 2.0 * kSqrt3);
  if (z > kSqrt3 + 1.5) {
    z -= kSqrt3 + 1.5;
    x += (x < (1.0 + kSqrt3Half) ? 1.0 : -1.0) * (1.0 + kSqrt3Half);
  }
  if (x > 1.0 + kSqrt3Half) x = 2.0 + kSqrt3 - x;
  if (z > 1.0 + kSqrt3Half) {
    z = 2.0 + kSqrt3 - z;
    toggle = 1 - toggle;
  }
  double d2 = x - kSqrt3Half - 0.5 + z * kSqrt3;
  if (d2 < 0.0) {
    const double tx = x, tz = z;
    x = (1.0 + kSqrt3) / 4.0 + 0.5 * tx - kSqrt3Half * tz;
    z = (3.0 + kSqrt3) / 4.0 - kSqrt3Half * tx - 0.5 * tz;
    d2 *= -1.0;
  }
  const double d1 = z * 3.0;
  double d3 = z - kSqrt3Half - 0.5 + x * kSqrt3;
  d3 *= kSqrt3;
  d2 *= kSqrt3;
  const double d4 = x * 3.0;
  if (d3 < 0.0) return (std::max(d3, -1.0) + (1 + toggle)) / 3.0;
  const double d = std::min(std::min(std::min(std::min(d1, d2), d3), d4), 1.0);  // the dodecagon
  return (3.0000001 - d) / 3.0;
}

// Dodecagons among hexagons and squares (23); `five` (24) gives the squares two colours by the
// folds' mirrors and the dodecagons their own fifth.
double dodeca_hex(double x, double z, bool five) {
  int mirror_x = 0, mirror_z = 0;
  x = wrap(x, 3.0 + kSqrt3);
  z = wrap(z, 3.0 + 3.0 * kSqrt3);
  if (z > 1.5 * kSqrt3 + 1.5) {
    z -= 1.5 * kSqrt3 + 1.5;
    x += (x < (1.5 + kSqrt3Half) ? 1.0 : -1.0) * (1.5 + kSqrt3Half);
  }
  if (x > 1.5 + kSqrt3Half) {
    x = 3.0 + kSqrt3 - x;
    mirror_x = 1;
  }
  if (z > 1.0 + kSqrt3) {
    z = 2.0 + 2.0 * kSqrt3 - z;
    mirror_z = 1;
  }
  if (x - kSqrt3Half - 1.5 + z * kSqrt3 < 0.0) {
    const double tx = x, tz = z;
    x = (3.0 + kSqrt3) / 4.0 + 0.5 * tx - kSqrt3Half * tz;
    z = (3.0 + 3.0 * kSqrt3) / 4.0 - kSqrt3Half * tx - 0.5 * tz;
  }
  const double d2 = x - kSqrt3Half - 2.5 + z * kSqrt3;
  const double d1 = (z * 2.0) - kSqrt3;
  const double d3 = z - 1.5 * kSqrt3 - 0.5 + x * kSqrt3;
  const double d4 = (x - 0.5) * 2.0;
  double v;
  if (d2 >= 0.0 && d1 >= 0.0 && d3 >= 0.0 && d4 >= 0.0) {
    const double d = std::min(std::min(std::min(std::min(d1, d2), d3), d4), 1.0);  // the dodecagon
    v = (five ? 5.000001 : 3.000001) - d;
  } else {
    const double d5 = 2 * z - 2 * kSqrt3 - 1.0;
    if (d5 >= 0) {
      v = 2.0 - std::min(d5, -d4);
    } else {
      const double d6 = kSqrt3 * x - z - kSqrt3Half + 0.5;
      const double d7 = d6 - 2.0;
      switch ((d6 >= 0 ? 0 : 1) + (d7 >= 0.0 ? 2 : 0)) {
        case 1:  // the left hexagon
          v = 1.0 - std::min(std::min(std::min(-d6, -d3), -d5), 1.0);
          break;
        case 2:  // the bottom hexagon
          v = 1.0 - std::min(std::min(d7, -d1), 1.0);
          break;
        default: {  // a slanted square
          const double d = std::min(std::min(d6, -d2), -d7);
          v = five ? (mirror_z + mirror_x) % 2 + 3.0 - d : 2.0 - d;
          break;
        }
      }
    }
  }
  return v / (five ? 5.0 : 3.0);
}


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

double penrose(double x, double z, bool rhombs) {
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

double penrose1(double x, double z) {
  const double r = std::sqrt(x * x + z * z);
  if (r <= kEpsilon) return 1.0;
  penrose_fold(x, z, r);
  const double dist = x * 2 * kTan36;
  int depth = std::max(0, static_cast<int>(std::ceil(std::log(dist) / std::log(kSqrPhi * kSqrPhi))));
  x *= std::pow(kInvSqrPhi * kInvSqrPhi, depth);
  z *= std::pow(kInvSqrPhi * kInvSqrPhi, depth);
  return p1_pentagon1(x, z, depth * 4);
}

}  // namespace

double tiling(int number, const ir::Vec3& q) {
  const double x = q.x, z = q.z;
  switch (number) {
    case 2: return hexagon(x, z);
    case 3: return triangle(x, z);
    case 4: return lozenge(x, z);
    case 5: return rhombus(x, z);
    case 6: return rectangle(x, z);
    case 7: return octa_square(x, z);
    case 8: return square_triangle(x, z);
    case 9: return hexa_triangle(x, z);
    case 10: return square_offset(x, z);
    case 11: return square_rectangle(x, z);
    case 12: return rectangle_square(x, z);
    case 13: return square_internal(x, z);
    case 14: return square_internal_5(x, z);
    case 15: return square_double(x, z);
    case 16: return hexa_square_triangle(x, z);
    case 17: return hexa_square_triangle_6(x, z);
    case 18: return rectangle_pair(x, z);
    case 19: return hexa_tri(x, z, true);
    case 20: return hexa_tri(x, z, false);
    case 21: return square_tri(x, z);
    case 22: return dodeca_tri(x, z);
    case 23: return dodeca_hex(x, z, false);
    case 24: return dodeca_hex(x, z, true);
    case 25: return penrose1(x, z);
    case 26: return penrose(x, z, false);
    case 27: return penrose(x, z, true);
    default: return square(x, z);  // 1, and the numbers POV-Ray has no tiling for
  }
}

}  // namespace povc::trace
