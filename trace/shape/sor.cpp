// The surface of revolution as POV-Ray 3.7 traces it: on the segment between points i+1 and
// i+2 the squared radius is f(y) = A y^3 + B y^2 + C y + D, the cubic through both points with
// slopes from their neighbours. Along a ray, x^2 + z^2 = f(y) is a cubic in the distance.
#include "trace/shape/sor.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace povc::trace {
namespace {

struct SorSegment {
  double a = 0, b = 0, c = 0, d = 0;  // f(y)
  double y0 = 0, y1 = 0;              // its heights
  double r_max = 0;                   // its largest radius

  double f(double y) const { return ((a * y + b) * y + c) * y + d; }
  double slope(double y) const { return (3 * a * y + 2 * b) * y + c; }
};

// The cubic with f(y0) = r0^2, f(y1) = r1^2 and POV-Ray's end slopes
// f'(y0) = 2 r0 (r1 - r_before) / (y1 - y_before), f'(y1) = 2 r1 (r_after - r0) / (y_after - y0).
SorSegment segment(const Vec2* p) {
  const double y0 = p[1].y, y1 = p[2].y;
  const double f0 = p[1].x * p[1].x, f1 = p[2].x * p[2].x;
  const double s0 = 2 * p[1].x * (p[2].x - p[0].x) / (p[2].y - p[0].y);
  const double s1 = 2 * p[2].x * (p[3].x - p[1].x) / (p[3].y - p[1].y);
  // Hermite form on u = (y - y0) / h, then expanded in y.
  const double h = y1 - y0;
  const double ca = 2 * (f0 - f1) + h * (s0 + s1);      // u^3
  const double cb = 3 * (f1 - f0) - h * (2 * s0 + s1);  // u^2
  const double cc = h * s0, cd = f0;                    // u, 1
  const double ih = 1 / h, ih2 = ih * ih, ih3 = ih2 * ih;
  SorSegment s;
  // c3 u^3 + c2 u^2 + c1 u + c0 with u = (y - y0) / h.
  s.a = ca * ih3;
  s.b = cb * ih2 - 3 * ca * ih3 * y0;
  s.c = cc * ih - 2 * cb * ih2 * y0 + 3 * ca * ih3 * y0 * y0;
  s.d = cd - cc * ih * y0 + cb * ih2 * y0 * y0 - ca * ih3 * y0 * y0 * y0;
  for (double* v : {&s.a, &s.b, &s.c, &s.d})
    if (std::abs(*v) < kEpsilon) *v = 0;  // as POV-Ray rounds them
  s.y0 = y0;
  s.y1 = y1;
  double r2 = std::max(f0, f1);
  const double e[3] = {3 * s.a, 2 * s.b, s.c};
  double ys[2];
  const int n = real_roots(e, 2, y0, y1, ys);
  for (int k = 0; k < n; ++k) r2 = std::max(r2, s.f(ys[k]));
  s.r_max = std::sqrt(std::max(0.0, r2));
  return s;
}

constexpr int kCurveHit = 0, kBaseHit = -1, kCapHit = -2;  // ShapeHit::part, else the segment

class Sor final : public ir::ShapeModel {
 public:
  explicit Sor(SorForm form) : f_(std::move(form)) {
    for (size_t i = 0; i + 3 < f_.points.size(); ++i) {
      segments_.push_back(segment(&f_.points[i]));
      radius_ = std::max(radius_, segments_.back().r_max);
    }
    if (!segments_.empty()) {
      height1_ = segments_.front().y0;
      height2_ = segments_.back().y1;
      base2_ = std::max(0.0, segments_.front().f(height1_));
      cap2_ = std::max(0.0, segments_.back().f(height2_));
    }
  }

  std::string_view keyword() const override { return "sor"; }
  const SorForm& form() const { return f_; }

  ir::Aabb bounds() const override {
    return {Vec3(-radius_, height1_, -radius_), Vec3(radius_, height2_, radius_)};
  }

  bool intersect(const Vec3& origin, const Vec3& direction, double tmin, double tmax,
                 ShapeHit& hit) const override {
    const double len = glm::length(direction);
    if (segments_.empty() || !(len > 0)) return false;
    const Vec3 d = direction / len;
    const Vec3& p = origin;
    if ((d.y >= 0 && p.y > height2_) || (d.y <= 0 && p.y < height1_)) return false;
    const double r = d.x * d.x + d.z * d.z;
    const double m = p.x * d.x + p.z * d.z;
    const double p2 = p.x * p.x + p.z * p.z;
    if (r > 0 && p2 - m * m / r > radius_ * radius_) return false;
    bool found = false;
    auto take = [&](double k, int part) {
      const double t = k / len;
      if (t > tmin && t < tmax && t > kMinHitDistance && t < kMaxDistance) {
        tmax = t;
        hit.t = t;
        hit.part = part;
        found = true;
      }
    };
    if (!f_.open && std::abs(d.y) > kEpsilon) {
      for (const auto& [h, radius2, part] :
           {std::tuple{height1_, base2_, kBaseHit}, std::tuple{height2_, cap2_, kCapHit}}) {
        if (!(radius2 > kMinHitDistance)) continue;
        const double k = (h - p.y) / d.y;
        const double u = p.x + k * d.x, v = p.z + k * d.z;
        if (u * u + v * v <= radius2) take(k, part);
      }
    }
    for (size_t j = 0; j < segments_.size(); ++j) {
      const SorSegment& s = segments_[j];
      double lo = tmin * len, hi = tmax * len;
      if (std::abs(d.y) > kEpsilon) {
        double k0 = (s.y0 - p.y) / d.y, k1 = (s.y1 - p.y) / d.y;
        if (k0 > k1) std::swap(k0, k1);
        lo = std::max(lo, k0 - 1e-9 * (1 + std::abs(k0)));
        hi = std::min(hi, k1 + 1e-9 * (1 + std::abs(k1)));
        if (!(lo < hi)) continue;
      } else if (p.y < s.y0 || p.y > s.y1) {
        continue;
      }
      const double c[4] = {s.a * d.y * d.y * d.y, d.y * d.y * (3 * s.a * p.y + s.b) - r,
                           d.y * (p.y * (3 * s.a * p.y + 2 * s.b) + s.c) - 2 * m,
                           p.y * (p.y * (s.a * p.y + s.b) + s.c) + s.d - p2};
      double ks[3];
      const int n = real_roots(c, 3, lo, hi, ks);
      for (int i = 0; i < n; ++i) {
        const double h = p.y + ks[i] * d.y;
        if (h >= s.y0 && h <= s.y1) take(ks[i], kCurveHit + static_cast<int>(j));
      }
    }
    return found;
  }

  Vec3 normal(const Vec3& p, const ShapeHit& hit) const override {
    if (hit.part == kBaseHit) return Vec3(0, -1, 0);
    if (hit.part == kCapHit) return Vec3(0, 1, 0);
    const SorSegment& s = segments_[static_cast<size_t>(hit.part)];
    return Vec3(p.x, -0.5 * s.slope(p.y), p.z);
  }

  bool inside(const Vec3& p) const override {
    if (!(p.y >= height1_ && p.y <= height2_)) return false;
    const double r2 = p.x * p.x + p.z * p.z;
    if (r2 > radius_ * radius_) return false;
    for (const SorSegment& s : segments_)
      if (p.y >= s.y0 && p.y <= s.y1) return r2 <= s.f(p.y);  // the first segment at this height
    return false;
  }

  std::string describe() const override {
    return fmt::format("sor open {} points{}", f_.open ? "yes" : "no", points_text(f_.points, " "));
  }
  std::string sdl() const override {
    return fmt::format("sor {{ {}{}{}{}", f_.points.size(), points_text(f_.points, ", "),
                       f_.open ? " open" : "", f_.sturm ? " sturm" : "");
  }
  std::vector<double> values() const override { return point_values(f_.points); }

 private:
  SorForm f_;
  std::vector<SorSegment> segments_;
  double radius_ = 0, height1_ = 0, height2_ = 0, base2_ = 0, cap2_ = 0;
};

}  // namespace

ir::ModelRef make_sor(SorForm form) { return std::make_shared<Sor>(std::move(form)); }
const SorForm& sor_form(const ir::ShapeModel& sor) { return static_cast<const Sor&>(sor).form(); }

}  // namespace povc::trace
