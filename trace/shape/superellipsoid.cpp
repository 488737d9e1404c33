// The superellipsoid as POV-Ray 3.7 traces it. There is no closed form: the ray's stretch inside
// the cube [-1.01, 1.01]^3 is cut where it crosses the nine planes x = +-y, x = +-z, y = +-z,
// x = 0, y = 0, z = 0 (within each piece the surface is simple), and each piece is searched: a
// change of sign of the implicit function between its ends is closed in on by secant and
// bisection steps together, and a piece without one is walked by Newton-like steps in case the
// ray dips into the surface and out again. Its constants are POV-Ray's, so that the same rays
// hit and miss.
#include "trace/shape/superellipsoid.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "trace/ray.h"
#include "trace/shape/shape_hit.h"

namespace povc::trace {
namespace {

constexpr double kDepthTolerance = 1e-4;  // nearer hits are the ray's own start
constexpr double kZero = 1e-10;           // a value this small is on the surface
constexpr double kEps = 1e-10;            // POV-Ray's EPSILON
constexpr double kCubeLo = -1.01, kCubeHi = 1.01;
constexpr int kMaxIterations = 20;
constexpr double kFar = 1e7;  // POV-Ray's MAX_DISTANCE
constexpr double kHuge = 2e10;

// The nine cutting planes through the origin, by their normals.
constexpr double kPlanes[9][3] = {{1, 1, 0},  {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1},
                                  {0, 1, -1}, {1, 0, 0},  {0, 1, 0}, {0, 0, 1}};

// x^e, with the small integer powers by multiplication as POV-Ray does (the last bits matter
// where a ray grazes the surface).
double power(double x, double e) {
  const int i = static_cast<int>(e);
  if (e != static_cast<double>(i)) return std::pow(x, e);
  double b = x;
  switch (i) {
    case 0: return 1.0;
    case 1: return b;
    case 2: return b * b;
    case 3: return b * b * b;
    case 4: b *= b; return b * b;
    case 5: b *= b; return b * b * x;
    case 6: b *= b; return b * b * b;
    default: return std::pow(x, e);
  }
}

// (x^e + y^e)^(1/e) for x, y >= 0, from the larger one so that nothing overflows.
double norm(double x, double y, double e) {
  const double big = x > y ? x : y, small = x > y ? y : x;
  if (!(x > y) && y == 0) return 0;
  double g = 1 + power(small / big, e);
  if (g != 1) g = power(g, 1 / e);
  return g * big;
}

class Superellipsoid final : public ir::ShapeModel {
 public:
  Superellipsoid(double e, double n) : e_(e), n_(n), ex_(2.0 / e), ez_(2.0 / n) {}

  std::string_view keyword() const override { return "superellipsoid"; }

  ir::Aabb bounds() const override { return {Vec3(-1.0001), Vec3(1.0001)}; }

  bool intersect(const Vec3& origin, const Vec3& direction, double tmin, double tmax,
                 ShapeHit& hit) const override {
    const double len = glm::length(direction);
    if (!(len > 0)) return false;
    const Vec3 d = direction / len;
    const Vec3& p = origin;
    double t1, t2;
    if (!cube_span(p, d, t1, t2) || t2 < kDepthTolerance) return false;
    t1 = std::max(t1, kDepthTolerance);
    double dists[11];
    int count = 0;
    dists[count++] = t1;
    dists[count++] = t2;
    const double widen = kEps * (t2 - t1);
    for (const auto& plane : kPlanes) {
      const double dn = d.x * plane[0] + d.y * plane[1] + d.z * plane[2];
      if (std::fabs(dn) < kEps) continue;
      const double t = -(p.x * plane[0] + p.y * plane[1] + p.z * plane[2]) / dn;
      if (t >= t1 - widen && t <= t2 + widen) dists[count++] = t;
    }
    std::sort(dists, dists + count);
    // Each hit in turn, nearest first; the first within (tmin, tmax) is the one.
    auto take = [&](double depth) {
      const double t = depth / len;
      if (!(t > kDepthTolerance && t < kFar)) return false;  // not a hit at all, for POV-Ray
      if (t > tmin && t < tmax) {
        hit.t = t;
        return true;
      }
      return false;
    };
    bool valid = false;  // whether the last candidate was a hit for POV-Ray (inside its limits)
    auto offer = [&](double depth) {
      const double t = depth / len;
      valid = t > kDepthTolerance && t < kFar;
      return take(depth);
    };
    Vec3 p0 = p + dists[0] * d;
    double v0 = value(p0);
    if (std::fabs(v0) < kZero && offer(dists[0])) return true;
    for (int i = 1; i < count; ++i) {
      const Vec3 p1 = p + dists[i] * d;
      const double v1 = value(p1);
      if (std::fabs(v1) < kZero) {
        if (offer(dists[i])) return true;
      } else if (v0 * v1 < 0.0) {
        if (offer(glm::length(close_in(v0, p0, v1, p1) - p))) return true;
      } else {
        double depth;
        if (walk(p, d, dists[i - 1], p0, v0, dists[i], depth)) {
          if (offer(depth)) return true;
          if (!valid) break;  // POV-Ray gives up on the ray here
        }
      }
      v0 = v1;
      p0 = p1;
    }
    return false;
  }

  // The gradient's direction, from the point's powers (POV-Ray's closed form).
  Vec3 normal(const Vec3& point, const ShapeHit&) const override {
    Vec3 q = point;
    double r = 0, z2n = 0;
    if (q.z != 0) {
      z2n = power(std::fabs(q.z), ez_);
      q.z = z2n / q.z;
    }
    if (std::fabs(q.x) > std::fabs(q.y)) {
      r = power(std::fabs(q.y / q.x), ex_);
      q.x = (1 - z2n) / q.x;
      q.y = q.y != 0 ? (1 - z2n) * r / q.y : 0;
    } else if (q.y != 0) {
      r = power(std::fabs(q.x / q.y), ex_);
      q.x = q.x != 0 ? (1 - z2n) * r / q.x : 0;
      q.y = (1 - z2n) / q.y;
    }
    if (q.z != 0) q.z *= 1 + r;
    return q;
  }

  bool inside(const Vec3& p) const override { return value(p) < kEps; }

  std::string describe() const override { return fmt::format("superellipsoid e {:g} n {:g}", e_, n_); }
  std::string sdl() const override { return fmt::format("superellipsoid {{ <{}, {}>", e_, n_); }
  std::vector<double> values() const override { return {e_, n_}; }

 private:
  double value(const Vec3& p) const {
    return norm(norm(std::fabs(p.x), std::fabs(p.y), ex_), std::fabs(p.z), ez_) - 1;
  }

  // Where the ray is inside the cube: [t1, t2], false if nowhere ahead.
  static bool cube_span(const Vec3& p, const Vec3& d, double& t1, double& t2) {
    t1 = -kHuge;
    t2 = kHuge;
    for (int axis = 0; axis < 3; ++axis) {
      if (std::fabs(d[axis]) > kEps) {
        double lo = (kCubeLo - p[axis]) / d[axis], hi = (kCubeHi - p[axis]) / d[axis];
        if (d[axis] < 0) std::swap(lo, hi);
        t1 = std::max(t1, lo);
        t2 = std::min(t2, hi);
        if (t2 < kEps || t1 > t2) return false;
      } else if (p[axis] < kCubeLo || p[axis] > kCubeHi) {
        return false;
      }
    }
    return true;
  }

  // The surface point between p0 and p1, whose values differ in sign: each step takes the
  // chord's point and the midpoint and keeps the pair (or the better one) around the root.
  Vec3 close_in(double v0, Vec3 p0, double v1, Vec3 p1) const {
    for (int i = 0; i < kMaxIterations; ++i) {
      if (std::fabs(v0) < kZero) return p0;
      if (std::fabs(v1) < kZero) return p1;
      const Vec3 chord = p0 + (std::fabs(v0) / std::fabs(v1 - v0)) * (p1 - p0);
      const double vc = value(chord);
      const Vec3 mid = p0 + 0.5 * (p1 - p0);
      const double vm = value(mid);
      if (vc * vm < 0.0) {
        v0 = vc, p0 = chord;
        v1 = vm, p1 = mid;
      } else {
        const bool chord_better = std::fabs(vc) < std::fabs(vm);
        const double v = chord_better ? vc : vm;
        const Vec3& at = chord_better ? chord : mid;
        if (v0 * v < 0) {
          v1 = v, p1 = at;
        } else {
          v0 = v, p0 = at;
        }
      }
    }
    return std::fabs(v0) < std::fabs(v1) ? p0 : p1;
  }

  // A piece [t0, t1] without a change of sign: Newton-like steps from t0 that find a crossing
  // the ends missed; its depth into `depth`.
  // As in POV-Ray a crossing is closed in on from the piece's start p0 with the last step's
  // value v0.
  bool walk(const Vec3& p, const Vec3& d, double t0, const Vec3& p0, double v0, double t1,
            double& depth) const {
    double at0 = t0, at1 = t0 + 0.0001 * (t1 - t0);
    const double max_step = t1 - t0;
    for (int i = 0; at0 < t1 && i < kMaxIterations; ++i) {
      const Vec3 p1 = p + at1 * d;
      const double v1 = value(p1);
      if (v0 * v1 < 0) {
        depth = glm::length(close_in(v0, p0, v1, p1) - p);
        return true;
      }
      if (std::fabs(v1) < kZero) {
        depth = at1;
        return true;
      }
      if ((v0 > 0.0 && v1 > v0) || (v0 < 0.0 && v1 < v0) || v1 == v0) return false;  // moving away
      const double step = v1 * (at1 - at0) / (v1 - v0);
      if (std::fabs(step) > max_step) return false;
      v0 = v1;
      at0 = at1;
      at1 -= step;
    }
    return false;
  }

  double e_, n_;    // as written
  double ex_, ez_;  // the exponents 2 / e and 2 / n
};

}  // namespace

ir::ModelRef make_superellipsoid(double e, double n) { return std::make_shared<Superellipsoid>(e, n); }

}  // namespace povc::trace
