#include "lower/transform.h"

#include <fmt/format.h>

#include <cmath>
#include <cstring>

namespace povc::lower {

namespace {

constexpr double kPi = 3.1415926535897932384626;
constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON, for the zero-column test of a matrix

// Rotation by `deg` degrees about axis `axis` (0 x, 1 y, 2 z), as a column-vector matrix.
// Multiples of 90 degrees get exact zeros and ones.
Mat4 axis_rotation(int axis, double deg) {
  double c, s;
  const double quarter = deg / 90.0;
  if (quarter == std::floor(quarter) && std::fabs(quarter) < 1e9) {
    const long q = ((static_cast<long>(quarter) % 4) + 4) % 4;
    static constexpr double kCos[] = {1, 0, -1, 0}, kSin[] = {0, 1, 0, -1};
    c = kCos[q];
    s = kSin[q];
  } else {
    const double rad = deg * kPi / 180.0;
    c = std::cos(rad);
    s = std::sin(rad);
  }
  Mat4 m(1.0);
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;  // the plane rotated: x: (y, z), y: (z, x), z: (x, y)
  // m[col][row]: column i maps to (c, s) in (i, j); column j to (-s, c).
  m[i][i] = c;
  m[i][j] = s;
  m[j][i] = -s;
  m[j][j] = c;
  return m;
}

}  // namespace

Xform translation(const Vec3& t) {
  Xform x;
  x.to_world[3] = glm::dvec4(t, 1.0);
  x.to_local[3] = glm::dvec4(-t, 1.0);
  return x;
}

Xform rotation(const Vec3& degrees) {
  Xform x;
  for (int axis = 0; axis < 3; ++axis) {
    if (degrees[axis] == 0) continue;
    const Mat4 r = axis_rotation(axis, degrees[axis]);
    x.to_world = r * x.to_world;
    x.to_local = x.to_local * glm::transpose(r);
  }
  return x;
}

Xform scaling(const Vec3& s) {
  Xform x;
  for (int i = 0; i < 3; ++i) {
    x.to_world[i][i] = s[i];
    x.to_local[i][i] = 1.0 / s[i];
  }
  return x;
}

std::optional<Xform> from_matrix(const std::array<double, 12>& m) {
  Xform x;
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 3; ++col) {
      // POV-Ray's row-vector m[row][col] is GLM's column-vector m[row][col] (GLM indexes [col][row]
      // of the column-vector matrix, which is the transpose).
      x.to_world[row][col] = m[static_cast<size_t>(row * 3 + col)];
    }
  }
  const double det = glm::determinant(x.to_world);
  if (det == 0 || !std::isfinite(det)) return std::nullopt;
  x.to_local = glm::inverse(x.to_world);
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(x.to_local[c][r])) return std::nullopt;
    }
  }
  return x;
}

Xform then(const Xform& first, const Xform& second) {
  return {second.to_world * first.to_world, first.to_local * second.to_local};
}

ir::Transform to_ir(const Xform& x) {
  ir::Transform out;
  out.to_world = x.to_world;
  out.to_local = x.to_local;
  // Bitwise identity is the common case (no transform at all); else compare as numbers (-0 == 0).
  static const Mat4 kIdentity(1.0);
  const bool bitwise = std::memcmp(&x.to_world, &kIdentity, sizeof kIdentity) == 0 &&
                       std::memcmp(&x.to_local, &kIdentity, sizeof kIdentity) == 0;
  out.identity = bitwise || (x.to_world == kIdentity && x.to_local == kIdentity);
  return out;
}

Vec3 transform_point(const Mat4& m, const Vec3& p) { return Vec3(m * glm::dvec4(p, 1.0)); }

Vec3 transform_direction(const Mat4& m, const Vec3& d) { return Vec3(m * glm::dvec4(d, 0.0)); }

}  // namespace povc::lower
