#include "trace/image_map.h"

#include <cmath>
#include <numbers>

namespace povc::trace {
namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The angle of (x, z) from +x, towards +z, 0 to 2 pi, as POV-Ray computes it (acos, not atan2).
double longitude(double x, double z, double len) {
  if (z == 0.0) return x > 0 ? 0.0 : std::numbers::pi;
  const double theta = std::acos(x / len);
  return z < 0.0 ? kTwoPi - theta : theta;
}

// The unit square's (u, v) scaled to pixels; false where the map type places nothing.
bool map_uv(const ir::ImageMap& map, const Vec3& q, double& u, double& v) {
  const double w = map.width, h = map.height;
  double x = q.x, y = q.y, z = q.z;
  switch (map.map_type) {
    case ir::ImageMapType::Planar:
      if (map.once && (x < 0.0 || x > 1.0 || y < 0.0 || y > 1.0)) return false;
      u = std::fmod(x * w, w);
      v = std::fmod(y * h, h);
      return true;
    case ir::ImageMapType::Spherical: {
      double len = std::sqrt(x * x + y * y + z * z);
      if (len == 0.0) return false;
      x /= len;
      y /= len;
      z /= len;
      const double phi = 0.5 + std::asin(y) / std::numbers::pi;
      len = std::sqrt(x * x + z * z);
      const double theta = len == 0.0 ? 0.0 : longitude(x, z, len) / kTwoPi;
      u = theta * w;
      v = phi * h;
      return true;
    }
    case ir::ImageMapType::Cylindrical: {
      if (map.once && (y < 0.0 || y > 1.0)) return false;
      v = std::fmod(y * h, h);
      double len = std::sqrt(x * x + y * y + z * z);
      if (len == 0.0) return false;
      x /= len;
      z /= len;
      len = std::sqrt(x * x + z * z);
      if (len == 0.0) return false;
      u = longitude(x, z, len) / kTwoPi * w;
      return true;
    }
    case ir::ImageMapType::Torus: {
      double len = std::sqrt(x * x + z * z);
      if (len == 0.0) return false;
      const double theta = -longitude(x, z, len);
      x = len - 1.0;  // the ring's radius: POV-Ray's default gradient's x
      len = std::sqrt(x * x + y * y);
      double phi = std::acos(-x / len);
      if (y > 0.0) phi = kTwoPi - phi;
      u = -theta / kTwoPi * w;
      v = phi / kTwoPi * h;
      return true;
    }
  }
  return false;
}

// One pixel, no interpolation: a repeated image wraps (x, y) round, a `once` image clamps them
// to its edge. filter all and transmit all add to an image without a palette.
ir::ImagePixel pixel_at(const ir::ImageMap& map, double x, double y, int& index) {
  const ir::ImageData& image = *map.data;
  const double w = image.width, h = image.height;
  int ix, iy;
  if (map.once) {
    ix = x < 0.0 ? 0 : x >= w ? image.width - 1 : static_cast<int>(x);
    iy = y < 0.0 ? 0 : y >= h ? image.height - 1 : static_cast<int>(y);
  } else {
    x -= std::floor(x / w) * w;
    y -= std::floor(y / h) * h;
    ix = std::min(static_cast<int>(x), image.width - 1);
    iy = std::min(static_cast<int>(y), image.height - 1);
  }
  const size_t at = static_cast<size_t>(iy) * image.width + ix;
  ir::ImagePixel p = image.pixels[at];
  if (image.indices.empty()) {
    index = -1;
    p.transmit += map.transmit_all;
    p.filter += map.filter_all;
  } else {
    index = image.indices[at];
  }
  return p;
}

// Corner weights of POV-Ray's bilinear and normalised-distance interpolation.
void bilinear(double f[4], double p, double q) {
  f[0] = p * q;
  f[1] = (1 - p) * q;
  f[2] = p * (1 - q);
  f[3] = (1 - p) * (1 - q);
}
void normalised_distance(double f[4], double p, double q) {
  const double w[4] = {1.0 / ((1 - p) * (1 - p) + (1 - q) * (1 - q)), 1.0 / (p * p + (1 - q) * (1 - q)),
                       1.0 / ((1 - p) * (1 - p) + q * q), 1.0 / (p * p + q * q)};
  const double sum = w[0] + w[1] + w[2] + w[3];
  for (int i = 0; i < 4; ++i) f[i] = w[i] / sum;
}
void cubic(double f[4], double x) {
  const double p = x - static_cast<int>(x), q = 1 - p;
  f[0] = -0.5 * p * q * q;
  f[1] = 0.5 * q * (q * (3 * p + 1) + 1);
  f[2] = 0.5 * p * (p * (3 * q + 1) + 1);
  f[3] = -0.5 * q * p * p;
}

struct Sum {
  double r = 0, g = 0, b = 0, f = 0, t = 0, index = 0;
  void add(const ir::ImagePixel& p, int i, double k) {
    r += p.r * k;
    g += p.g * k;
    b += p.b * k;
    f += p.filter * k;
    t += p.transmit * k;
    index += i * k;
  }
  ir::ImagePixel pixel() const {
    return {static_cast<float>(r), static_cast<float>(g), static_cast<float>(b), static_cast<float>(f),
            static_cast<float>(t)};
  }
};

double grey(const ir::ImagePixel& p) {
  // POV-Ray's greyscale, in its single precision.
  return p.r * 0.297f + p.g * 0.589f + p.b * 0.114f;
}

}  // namespace

bool image_position(const ir::ImageMap& map, const Vec3& q, double& x, double& y) {
  const ir::ImageData& image = *map.data;
  double u = 0, v = 0;
  if (!map_uv(map, q, u, v)) return false;
  const double w = image.width, h = image.height;
  u += map.offset_x + kEpsilon;
  v += map.offset_y + kEpsilon;
  const double uu = u / w, vv = v / h;
  if (map.once && (uu > 1.0 || vv > 1.0 || uu < 0.0 || vv < 0.0)) return false;
  u -= static_cast<int>(uu) * w;
  v -= static_cast<int>(vv) * h;
  v = h - v;  // the square's y grows upwards, the image's rows downwards
  if (u < 0.0)
    u += w;
  else if (u >= w)
    u -= w;
  if (v < 0.0)
    v += h;
  else if (v >= h)
    v -= h;
  // POV-Ray stops with "Picture index out of range" here; a NaN point is off the image.
  if (!(u >= 0.0 && u < w && v >= 0.0 && v < h)) return false;
  x = u;
  y = v;
  return true;
}

ir::ImagePixel image_colour_at(const ir::ImageMap& map, double x, double y, int& index) {
  if (map.interpolate != 2 && map.interpolate != 3 && map.interpolate != 4) return pixel_at(map, x, y, index);
  x += 0.5;
  y += 0.5;
  const int ix = static_cast<int>(x), iy = static_cast<int>(y);
  Sum sum;
  int i = 0;
  if (map.interpolate == 3) {
    double fx[4], fy[4];
    cubic(fx, x);
    cubic(fy, y);
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const ir::ImagePixel p = pixel_at(map, ix + a - 2.0, iy + b - 2.0, i);
        sum.add(p, i, fx[a] * fy[b]);
      }
  } else {
    double f[4];
    const double p = x - ix, q = y - iy;
    if (map.interpolate == 2)
      bilinear(f, p, q);
    else
      normalised_distance(f, p, q);
    const double cx[4] = {0, -1, 0, -1}, cy[4] = {0, 0, -1, -1};
    for (int k = 0; k < 4; ++k) {
      const ir::ImagePixel c = pixel_at(map, ix + cx[k], iy + cy[k], i);
      sum.add(c, i, f[k]);
    }
  }
  index = static_cast<int>(sum.index);
  return sum.pixel();
}

ir::Pigment image_map_pigment(const ir::ImageMap& map, const Vec3& q) {
  ir::Pigment out;
  double x, y;
  if (!image_position(map, q, x, y)) {
    out.color = Vec3(1.0);
    out.transmit = 1;
    return out;
  }
  int index;
  const ir::ImagePixel p = image_colour_at(map, x, y, index);
  out.color = Vec3(p.r, p.g, p.b);
  out.filter = p.filter;
  out.transmit = p.transmit;
  return out;
}

double image_pattern_value(const ir::ImageMap& map, const Vec3& q) {
  double x, y;
  if (!image_position(map, q, x, y)) return 0.0;
  int index;
  const ir::ImagePixel p = image_colour_at(map, x, y, index);
  double v;
  if (map.use == ir::ImageUse::Alpha)
    v = map.data->has_alpha ? p.transmit : p.r;
  else
    v = grey(p);  // POV-Ray 3.7.0 takes the grey for use_index too
  return v < 0 ? 0.0 : v > 1.0 ? 1.0 : v;
}

Vec3 bump_map_normal(const ir::ImageMap& map, double amount, const Vec3& q, const Vec3& n) {
  const ir::ImageData& image = *map.data;
  double x, y;
  if (!image_position(map, q, x, y)) return n;
  const double w = image.width, h = image.height;
  int i1, i2, i3;
  const ir::ImagePixel c1 = image_colour_at(map, x, y, i1);
  // The pixels below-left and below-right of it, wrapped round the image.
  x -= 1.0;
  y += 1.0;
  if (x < 0.0)
    x += w;
  else if (x >= w)
    x -= w;
  if (y < 0.0)
    y += h;
  else if (y >= h)
    y -= h;
  const ir::ImagePixel c2 = image_colour_at(map, x, y, i2);
  x += 2.0;
  if (x < 0.0)
    x += w;
  else if (x >= w)
    x -= w;
  const ir::ImagePixel c3 = image_colour_at(map, x, y, i3);
  const bool by_colour = map.use != ir::ImageUse::Index || i1 == -1 || i2 == -1 || i3 == -1;
  const Vec3 p1(0.0, amount * (by_colour ? grey(c1) : i1), 0.0);
  const Vec3 p2(-1.0, amount * (by_colour ? grey(c2) : i2), 1.0);
  const Vec3 p3(1.0, amount * (by_colour ? grey(c3) : i3), 1.0);
  const Vec3 bump = glm::normalize(glm::cross(p3 - p2, p1 - p2));
  // The bump's normal turned from the y axis onto n, about the axis n x y.
  Vec3 yp = n;
  Vec3 xp = glm::cross(yp, Vec3(0.0, 1.0, 0.0));
  double len = glm::length(xp);
  if (len < kEpsilon) {
    yp = std::abs(n.y - 1.0) < kEpsilon ? Vec3(0.0, 1.0, 0.0) : Vec3(0.0, -1.0, 0.0);
    xp = Vec3(1.0, 0.0, 0.0);
    len = 1.0;
  }
  xp /= len;
  const Vec3 zp = glm::normalize(glm::cross(xp, yp));
  return xp * bump.x + yp * bump.y - zp * bump.z;
}

}  // namespace povc::trace
