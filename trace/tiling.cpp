#include "trace/tiling.h"

#include "trace/tiling_penrose.h"

#include <algorithm>
#include <cmath>

namespace povc::trace {

namespace {

// POV-Ray's constants, as its literals round.
constexpr double kSqrt3 = 1.7320508075688772935274463415059;
constexpr double kSqrt3Half = 0.86602540378443864676372317075294;
constexpr double kSqrt2 = 1.4142135623730950488016887242097;
constexpr double kSqrt2Half = 0.70710678118654752440084436210485;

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
    case 25: return penrose_p1(x, z);
    case 26: return penrose_p2_p3(x, z, false);
    case 27: return penrose_p2_p3(x, z, true);
    default: return square(x, z);  // 1, and the numbers POV-Ray has no tiling for
  }
}

}  // namespace povc::trace
