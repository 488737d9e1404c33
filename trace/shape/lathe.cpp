// The lathe as POV-Ray 3.7 traces it (Dieter Bayer's method): on a segment (x(w), y(w)) the
// ray's height fixes its distance, k = (y(w) - Py) / Dy, and its distance from the axis must
// then be x(w): one polynomial in w of twice the segment's degree. A ray level with the base
// (Dy ~ 0) meets the segment where y(w) = Py, at the distances where its radius is x(w).
#include "trace/shape/lathe.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace povc::trace {
namespace {

// Coefficients highest power first, degree 3 (a cubic segment's coordinate) or 6 (products).
using Cubic = std::array<double, 4>;
using Sextic = std::array<double, 7>;

Sextic times(const Cubic& p, const Cubic& q) {
  Sextic out{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out[i + j] += p[i] * q[j];
  return out;
}

int segment_count(const LatheForm& f) {
  const int n = static_cast<int>(f.points.size());
  switch (f.spline) {
    case SplineKind::Linear: return std::max(0, n - 1);
    case SplineKind::Quadratic: return std::max(0, n - 2);
    case SplineKind::Cubic: return std::max(0, n - 3);
    case SplineKind::Bezier: return n / 4;
  }
  return 0;
}

constexpr const char* kSplineWords[] = {"linear_spline", "quadratic_spline", "cubic_spline", "bezier_spline"};

class Lathe final : public ir::ShapeModel {
 public:
  explicit Lathe(LatheForm form) : f_(std::move(form)) {
    const int n = segment_count(f_);
    const int step = f_.spline == SplineKind::Bezier ? 4 : 1;
    lo_ = Vec2(INFINITY);
    hi_ = Vec2(-INFINITY);
    for (int s = 0; s < n; ++s) {
      segments_.push_back(curve_segment(f_.spline, &f_.points[static_cast<size_t>(s * step)]));
      lo_ = glm::min(lo_, segments_.back().lo);
      hi_ = glm::max(hi_, segments_.back().hi);
    }
    reach_ = segments_.empty() ? 0 : std::max(std::abs(lo_.x), std::abs(hi_.x));
  }

  std::string_view keyword() const override { return "lathe"; }
  const LatheForm& form() const { return f_; }

  ir::Aabb bounds() const override {
    if (segments_.empty()) return {Vec3(0.0), Vec3(0.0)};
    return {Vec3(-reach_, lo_.y, -reach_), Vec3(reach_, hi_.y, reach_)};
  }

  bool intersect(const Vec3& origin, const Vec3& direction, double tmin, double tmax,
                 ShapeHit& hit) const override {
    const double len = glm::length(direction);
    if (segments_.empty() || !(len > 0)) return false;
    const Vec3 d = direction / len;
    const Vec3& p = origin;
    if ((d.y >= 0 && p.y > hi_.y) || (d.y <= 0 && p.y < lo_.y)) return false;
    const double r = d.x * d.x + d.z * d.z;  // the ray's squared speed away from the axis
    const double m = d.x * p.x + d.z * p.z;
    const double p2 = p.x * p.x + p.z * p.z;
    // The ray's nearest approach to the axis.
    if (r > 0 && p2 - m * m / r > reach_ * reach_) return false;
    const double dy2 = d.y * d.y;
    bool found = false;
    auto take = [&](double k, int segment) {
      const double t = k / len;
      if (t > tmin && t < tmax && t > kMinHitDistance && t < kMaxDistance) {
        tmax = t;
        hit.t = t;
        hit.part = segment;
        found = true;
      }
    };
    for (size_t j = 0; j < segments_.size(); ++j) {
      const CurveSegment& s = segments_[j];
      if (misses_shell(s, p, d, r, m, p2)) continue;
      const Cubic Y = {s.a.y, s.b.y, s.c.y, s.d.y - p.y};
      const Cubic X = {s.a.x, s.b.x, s.c.x, s.d.x};
      const Sextic YY = times(Y, Y), XX = times(X, X);
      double c[7];
      for (int i = 0; i < 7; ++i) c[i] = r * YY[i] - dy2 * XX[i];
      for (int i = 3; i < 7; ++i) c[i] += 2.0 * d.y * m * Y[i - 3];
      c[6] += dy2 * p2;
      double w[6];
      const int n = real_roots(c, 6, -1e-9, 1 + 1e-9, w);
      for (int k = 0; k < n; ++k) {
        const double wk = std::clamp(w[k], 0.0, 1.0);
        const Vec2 q = s.at(wk);
        if (std::abs(d.y) > kEpsilon) {
          take((q.y - p.y) / d.y, static_cast<int>(j));
        } else {
          const double e[3] = {r, 2.0 * m, p2 - q.x * q.x};
          double ks[2];
          const int nk = real_roots(e, 2, -INFINITY, INFINITY, ks);
          for (int i = 0; i < nk; ++i) take(ks[i], static_cast<int>(j));
        }
      }
    }
    return found;
  }

  // The profile's tangent turned about the axis: (dy x, -dx r, dy z) at the hit's parameter.
  Vec3 normal(const Vec3& p, const ShapeHit& hit) const override {
    const double r2 = p.x * p.x + p.z * p.z;
    if (!(r2 > kEpsilon)) return Vec3(0, 1, 0);
    const double r = std::sqrt(r2);
    const CurveSegment& s = segments_[static_cast<size_t>(hit.part)];
    const Vec2 t = s.tangent(parameter_at(s, Vec2(r, p.y)));
    return Vec3(t.y * p.x, -t.x * r, t.y * p.z);
  }

  // Crossings of the profile outward from the point at its height: odd means inside.
  bool inside(const Vec3& p) const override {
    if (!(p.y >= lo_.y && p.y <= hi_.y)) return false;
    const double r = std::sqrt(p.x * p.x + p.z * p.z);
    if (!(r >= lo_.x && r <= hi_.x)) return false;
    int crossings = 0;
    for (const CurveSegment& s : segments_) {
      if (!(p.y >= s.lo.y - kEpsilon && p.y <= s.hi.y + kEpsilon)) continue;
      double w[3];
      const int n = roots_in_unit(s.a.y, s.b.y, s.c.y, s.d.y - p.y, w);
      for (int k = 0; k < n; ++k)
        if (s.at(w[k]).x - r >= 0) ++crossings;
    }
    return crossings & 1;
  }

  std::string describe() const override {
    return fmt::format("lathe {} points{}", kSplineWords[int(f_.spline)], points_text(f_.points, " "));
  }
  std::string sdl() const override {
    return fmt::format("lathe {{ {} {}{}{}", kSplineWords[int(f_.spline)], f_.points.size(),
                       points_text(f_.points, ", "), f_.sturm ? " sturm" : "");
  }
  std::vector<double> values() const override { return point_values(f_.points); }

 private:
  // Whether the ray passes the segment's shell (heights lo.y..hi.y, radii up to its largest)
  // by: its height range there misses, or its nearest approach to the axis within it lies
  // beyond the shell's outer radius.
  static bool misses_shell(const CurveSegment& s, const Vec3& p, const Vec3& d, double r, double m,
                           double p2) {
    double k0 = -INFINITY, k1 = INFINITY;
    if (std::abs(d.y) > kEpsilon) {
      k0 = (s.lo.y - p.y) / d.y;
      k1 = (s.hi.y - p.y) / d.y;
      if (k0 > k1) std::swap(k0, k1);
      k0 -= 1e-9 * (1 + std::abs(k0));
      k1 += 1e-9 * (1 + std::abs(k1));
      if (k1 < 0) return true;
    } else if (p.y < s.lo.y - kEpsilon || p.y > s.hi.y + kEpsilon) {
      return true;
    }
    const double outer = std::max(std::abs(s.lo.x), std::abs(s.hi.x));
    // The smallest squared distance from the axis over [k0, k1]: r k^2 + 2 m k + p2.
    const double kmin = r > 0 ? std::clamp(-m / r, k0, k1) : (std::isfinite(k0) ? k0 : 0.0);
    const double nearest = r * kmin * kmin + 2 * m * kmin + p2;
    return nearest > outer * outer * (1 + 1e-9) + 1e-12;
  }

  LatheForm f_;
  std::vector<CurveSegment> segments_;
  Vec2 lo_, hi_;  // the profile's box: radii and heights
  double reach_ = 0;
};

}  // namespace

ir::ModelRef make_lathe(LatheForm form) { return std::make_shared<Lathe>(std::move(form)); }
const LatheForm& lathe_form(const ir::ShapeModel& lathe) { return static_cast<const Lathe&>(lathe).form(); }

}  // namespace povc::trace
