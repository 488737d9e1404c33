// The prism as POV-Ray 3.7 traces it (Dieter Bayer's method): each spline segment is
// A w^3 + B w^2 + C w + D for 0 <= w <= 1 in the (x, z) plane. A ray meets a segment's wall
// where its projection crosses the curve, one polynomial in w; the caps are the planes
// y = height1, height2 where the point lies inside the curve (an odd number of crossings of
// the curve along +x).
#include "trace/shape/prism.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace povc::trace {
namespace {

// A wall segment: the curve's, with the box of its wall over the heights.
struct Segment : CurveSegment {
  Vec2 swept_lo{0.0}, swept_hi{0.0};
};

constexpr int kBaseHit = 0, kCapHit = 1, kFirstSegment = 2;  // ShapeHit::part

// Whether the walk over a quadratic or cubic prism's points ends on a closed sub-curve (its
// last segment used the last points it may).
bool closed_at_end(const PrismForm& f);

// POV-Ray's segments from the points, a sub-curve closed where a point repeats its first.
std::vector<Segment> segments_of(const PrismForm& f, bool* complete = nullptr) {
  std::vector<Segment> out;
  if (complete) *complete = false;
  const auto& p = f.points;
  const int n = static_cast<int>(p.size());
  const int needs = points_per_segment(f.spline);
  if (n < 2) return out;
  Vec2 first = f.spline == SplineKind::Linear ? p[0] : p[std::min(1, n - 1)];
  auto same = [](const Vec2& u, const Vec2& v) {
    return std::abs(u.x - v.x) < kEpsilon && std::abs(u.y - v.y) < kEpsilon;
  };
  for (int i = 0; i + needs - 1 < n; ++i) {
    Segment s;
    static_cast<CurveSegment&>(s) = curve_segment(f.spline, &p[i]);
    out.push_back(s);
    switch (f.spline) {
      case SplineKind::Linear:
        if (same(p[i + 1], first)) {
          ++i;
          if (i + 1 < n) first = p[i + 1];
        }
        break;
      case SplineKind::Quadratic:
        if (same(p[i + 2], first)) {
          i += 2;
          if (i + 2 < n) first = p[i + 2];
        }
        break;
      case SplineKind::Cubic:
        if (same(p[i + 2], first)) {
          i += 3;
          if (i + 2 < n) first = p[i + 2];
        }
        break;
      case SplineKind::Bezier: i += 3; break;
    }
  }
  // POV-Ray stops with "too few points" where a segment lacks its points before the last one.
  if (complete)
    *complete = f.spline == SplineKind::Linear || f.spline == SplineKind::Bezier || closed_at_end(f);
  return out;
}

constexpr const char* kSplineWords[] = {"linear_spline", "quadratic_spline", "cubic_spline", "bezier_spline"};
constexpr const char* kSweepWords[] = {"linear_sweep", "conic_sweep"};

class Prism final : public ir::ShapeModel {
 public:
  explicit Prism(PrismForm form) : f_(std::move(form)), segments_(segments_of(f_)) {
    lo_ = Vec2(INFINITY);
    hi_ = Vec2(-INFINITY);
    for (Segment& s : segments_) {
      lo_ = glm::min(lo_, s.lo);
      hi_ = glm::max(hi_, s.hi);
      s.swept_lo = s.lo;
      s.swept_hi = s.hi;
      if (f_.sweep == SweepKind::Conic) scale_box(s.swept_lo, s.swept_hi);
    }
    swept_lo_ = lo_;
    swept_hi_ = hi_;
    if (f_.sweep == SweepKind::Conic) scale_box(swept_lo_, swept_hi_);
  }

  std::string_view keyword() const override { return "prism"; }
  const PrismForm& form() const { return f_; }

  ir::Aabb bounds() const override {
    if (segments_.empty()) return {Vec3(0.0), Vec3(0.0)};
    return {Vec3(swept_lo_.x, f_.height1, swept_lo_.y), Vec3(swept_hi_.x, f_.height2, swept_hi_.y)};
  }

  bool intersect(const Vec3& origin, const Vec3& direction, double tmin, double tmax,
                 ShapeHit& hit) const override {
    if (segments_.empty()) return false;
    const double len = glm::length(direction);
    if (!(len > 0)) return false;
    const Vec3 d = direction / len;
    const Vec3& p = origin;
    if (misses_box(p, d, swept_lo_, swept_hi_)) return false;
    bool found = false;
    auto take = [&](double k, int part) {
      const double t = k / len;
      if (t > tmin && t < tmax && t > kMinHitDistance) {
        tmax = t;
        hit.t = t;
        hit.part = part;
        found = true;
      }
    };
    const bool conic = f_.sweep == SweepKind::Conic;
    if (std::abs(d.y) < kEpsilon) {
      if (p.y < f_.height1 || p.y > f_.height2) return false;
    } else if (!f_.open) {
      for (int which = 0; which < 2; ++which) {
        const double h = which == kCapHit ? f_.height2 : f_.height1;
        if (conic && !(std::abs(h) > kEpsilon)) continue;
        const double k = (h - p.y) / d.y;
        if (!(k > kMinHitDistance && k < kMaxDistance)) continue;
        double u = p.x + k * d.x, v = p.z + k * d.z;
        if (conic) {
          u /= h;
          v /= h;
        }
        if (in_curve(u, v)) take(k, which);
      }
    }
    if (!(std::abs(d.x) > kEpsilon || std::abs(d.z) > kEpsilon)) return found;
    // The constants of the conic equation that depend on the ray only.
    const double k1 = p.z * d.y - p.y * d.z, k2 = p.y * d.x - p.x * d.y, k3 = p.x * d.z - p.z * d.x;
    for (size_t j = 0; j < segments_.size(); ++j) {
      const Segment& s = segments_[j];
      if (misses_box(p, d, s.swept_lo, s.swept_hi)) continue;
      double w[3];
      int n;
      if (!conic) {
        n = roots_in_unit(s.a.x * d.z - s.a.y * d.x, s.b.x * d.z - s.b.y * d.x, s.c.x * d.z - s.c.y * d.x,
                          d.z * (s.d.x - p.x) - d.x * (s.d.y - p.z), w);
      } else {
        n = roots_in_unit(s.a.x * k1 + s.a.y * k2, s.b.x * k1 + s.b.y * k2, s.c.x * k1 + s.c.y * k2,
                          s.d.x * k1 + s.d.y * k2 + k3, w);
      }
      for (int r = 0; r < n; ++r) {
        const Vec2 q = s.at(w[r]);
        double k;
        if (!conic) {
          k = std::abs(d.x) > kEpsilon ? (q.x - p.x) / d.x : (q.y - p.z) / d.z;
        } else {
          // On the ray, x / y = q.x (or z / y = q.y).
          const double hx = d.x - q.x * d.y;
          if (std::abs(hx) > kEpsilon) {
            k = (q.x * p.y - p.x) / hx;
          } else {
            const double hz = d.z - q.y * d.y;
            if (!(std::abs(hz) > kEpsilon)) continue;
            k = (q.y * p.y - p.z) / hz;
          }
        }
        const double h = p.y + k * d.y;
        if (h >= f_.height1 && h <= f_.height2) take(k, kFirstSegment + static_cast<int>(j));
      }
    }
    return found;
  }

  Vec3 normal(const Vec3& p, const ShapeHit& hit) const override {
    if (hit.part < kFirstSegment) return Vec3(0, hit.part == kCapHit ? 1 : -1, 0);
    const Segment& s = segments_[hit.part - kFirstSegment];
    const bool conic = f_.sweep == SweepKind::Conic;
    Vec2 q(p.x, p.z);
    if (conic) {
      if (!(std::abs(p.y) > kEpsilon)) return Vec3(0, 1, 0);
      q /= p.y;
    }
    const Vec2 t = s.tangent(parameter_at(s, q));
    Vec3 n(t.y, 0, -t.x);
    if (conic) n.y = -(p.x * n.x + p.z * n.z) / p.y;
    return n;  // which side it faces depends on the curve's winding, as in POV-Ray
  }

  bool inside(const Vec3& point) const override {
    if (!(point.y >= f_.height1 && point.y < f_.height2)) return false;
    double u = point.x, v = point.z;
    if (f_.sweep == SweepKind::Conic) {
      if (!(std::abs(point.y) > kEpsilon)) return false;
      u /= point.y;
      v /= point.y;
    }
    return in_curve(u, v);
  }

  std::string describe() const override {
    return fmt::format("prism {} {} heights {:g} {:g} open {} points{}", kSplineWords[int(f_.spline)],
                       kSweepWords[int(f_.sweep)], f_.height1, f_.height2, f_.open ? "yes" : "no",
                       points_text(f_.points, " "));
  }
  std::string sdl() const override {
    return fmt::format("prism {{ {} {} {}, {}, {}{}{}{}", kSplineWords[int(f_.spline)],
                       kSweepWords[int(f_.sweep)], f_.height1, f_.height2, f_.points.size(),
                       points_text(f_.points, ", "), f_.open ? " open" : "", f_.sturm ? " sturm" : "");
  }
  std::vector<double> values() const override {
    std::vector<double> v = point_values(f_.points);
    v.push_back(f_.height1);
    v.push_back(f_.height2);
    return v;
  }

 private:
  // A conic sweep's wall reaches from the curve scaled by height1 to it scaled by height2.
  void scale_box(Vec2& lo, Vec2& hi) const {
    const Vec2 c[4] = {lo * f_.height1, lo * f_.height2, hi * f_.height1, hi * f_.height2};
    lo = glm::min(glm::min(c[0], c[1]), glm::min(c[2], c[3]));
    hi = glm::max(glm::max(c[0], c[1]), glm::max(c[2], c[3]));
  }

  // POV-Ray's quick rejection: the ray's (x, z) projection moves away from the box.
  static bool misses_box(const Vec3& p, const Vec3& d, const Vec2& lo, const Vec2& hi) {
    return (d.x >= 0 && p.x > hi.x) || (d.x <= 0 && p.x < lo.x) || (d.z >= 0 && p.z > hi.y) ||
           (d.z <= 0 && p.z < lo.y);
  }

  // Crossings of the curve along +u from (u, v): odd means inside.
  bool in_curve(double u, double v) const {
    if (!(u >= lo_.x && u <= hi_.x && v >= lo_.y && v <= hi_.y)) return false;
    int crossings = 0;
    for (const Segment& s : segments_) {
      if (!(v >= s.lo.y && v <= s.hi.y && u <= s.hi.x)) continue;
      double w[3];
      const int n = roots_in_unit(s.a.y, s.b.y, s.c.y, s.d.y - v, w);
      for (int r = 0; r < n; ++r)
        if (s.at(w[r]).x - u >= 0) ++crossings;
    }
    return crossings & 1;
  }

  PrismForm f_;
  std::vector<Segment> segments_;
  Vec2 lo_, hi_;              // the curve's box (in_curve's quick test)
  Vec2 swept_lo_, swept_hi_;  // the walls' box
};

}  // namespace

ir::ModelRef make_prism(PrismForm form) { return std::make_shared<Prism>(std::move(form)); }

const PrismForm& prism_form(const ir::ShapeModel& prism) { return static_cast<const Prism&>(prism).form(); }

namespace {
bool closed_at_end(const PrismForm& f) {
  const auto& p = f.points;
  const int n = static_cast<int>(p.size());
  const int reach = f.spline == SplineKind::Quadratic ? 2 : 3;  // points after the segment's first
  auto same = [](const Vec2& u, const Vec2& v) {
    return std::abs(u.x - v.x) < kEpsilon && std::abs(u.y - v.y) < kEpsilon;
  };
  if (n < reach + 1) return false;
  Vec2 first = p[1];
  for (int i = 0; i < n - 1; ++i) {
    if (i + reach >= n) return false;  // a segment without its points
    if (same(p[i + 2], first)) {
      i += reach == 2 ? 2 : 3;
      if (i + 2 < n) first = p[i + 2];
    }
  }
  return true;
}

}  // namespace

bool prism_points_complete(const PrismForm& f) {
  bool complete = false;
  segments_of(f, &complete);
  return complete;
}

size_t open_linear_start(const std::vector<glm::dvec2>& p) {
  size_t start = 0;
  for (size_t i = 1; i < p.size(); ++i) {
    if (std::abs(p[i].x - p[start].x) < kEpsilon && std::abs(p[i].y - p[start].y) < kEpsilon) {
      start = i + 1;  // closed: the next point starts a new sub-curve
      ++i;
    }
  }
  return start;
}

}  // namespace povc::trace
