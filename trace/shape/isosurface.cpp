// The isosurface as POV-Ray 3.7.0.10 traces it (its isosurf.cpp, R. Suzuki's method): along the
// ray, inside the container, an interval is split in halves while the function's values at its
// ends, less max_gradient times its length, could still reach the threshold; a root is the far
// end of the first interval shorter than `accuracy` whose far value is below the threshold. The
// container's own surface is a crossing where the function there is below the threshold (unless
// `open`). Distances stay in the ray's own units (the direction is not normalised), as
// POV-Ray's do, so max_gradient bounds the function's change per object-space unit.
#include "trace/shape/isosurface.h"

#include "trace/ray.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace povc::trace {
namespace {

// POV-Ray's DEPTH_TOLERANCE and its "no depth" bound.
constexpr double kDepthTolerance = 1e-6;
constexpr double kBoundHuge = 2e10;
// How many crossings `all_intersections` looks for.
constexpr int kAllCrossings = 1 << 20;

class Isosurface final : public ir::ShapeModel {
 public:
  explicit Isosurface(IsosurfaceParams p) : p_(std::move(p)) {}

  std::string_view keyword() const override { return "isosurface"; }

  ir::Aabb bounds() const override {
    if (p_.sphere) return {p_.center - Vec3(p_.radius), p_.center + Vec3(p_.radius)};
    return {p_.lo, p_.hi};
  }

  bool intersect(const Vec3& o, const Vec3& d, double tmin, double tmax, ShapeHit& hit) const override {
    Crossing found[kListed];
    const int n = crossings(o, d, found);
    // POV-Ray sorts an object's crossings; the nearest within the range is the hit.
    double best = tmax;
    bool any = false;
    for (int k = 0; k < n; ++k) {
      if (found[k].t > tmin && found[k].t < best) {
        best = found[k].t;
        hit.t = found[k].t;
        hit.part = found[k].part;
        any = true;
      }
    }
    return any;
  }

  // The container's normal where its surface was hit, else the function's forward differences
  // at `accuracy`, as POV-Ray takes them.
  Vec3 normal(const Vec3& p, const ShapeHit& hit) const override {
    if (hit.part > 0) {
      if (p_.sphere) return p - p_.center;
      const int side = hit.part - 1;
      Vec3 n(0.0);
      n[side / 2] = side % 2 ? 1.0 : -1.0;
      return n;
    }
    const double f = value(p);
    Vec3 n(value(p + Vec3(p_.accuracy, 0, 0)) - f, value(p + Vec3(0, p_.accuracy, 0)) - f,
           value(p + Vec3(0, 0, p_.accuracy)) - f);
    if (n.x == 0 && n.y == 0 && n.z == 0) n.x = 1;
    return glm::normalize(n);
  }

  bool inside(const Vec3& p) const override {
    if (!in_container(p)) return false;
    return !(value(p) - p_.threshold > 0);
  }

  std::string describe() const override {
    return fmt::format(
        "isosurface container {} threshold {:g} accuracy {:g} max_gradient {:g} max_trace {} open {}",
        p_.sphere ? fmt::format("sphere <{:g}, {:g}, {:g}> {:g}", p_.center.x, p_.center.y, p_.center.z, p_.radius)
                  : fmt::format("box <{:g}, {:g}, {:g}> <{:g}, {:g}, {:g}>", p_.lo.x, p_.lo.y, p_.lo.z, p_.hi.x,
                                p_.hi.y, p_.hi.z),
        p_.threshold, p_.accuracy, p_.max_gradient, p_.all_intersections ? std::string("all") : std::to_string(p_.max_trace),
        p_.open ? "yes" : "no");
  }

  std::string sdl() const override {
    const std::string body = ir::function_expression(*p_.function, {"x", "y", "z"}, ir::sdl_function_name);
    const std::string container =
        p_.sphere ? fmt::format("sphere {{ <{}, {}, {}>, {} }}", p_.center.x, p_.center.y, p_.center.z, p_.radius)
                  : fmt::format("box {{ <{}, {}, {}>, <{}, {}, {}> }}", p_.lo.x, p_.lo.y, p_.lo.z, p_.hi.x, p_.hi.y,
                                p_.hi.z);
    std::string out = fmt::format(
        "isosurface {{ function {{ {} }} contained_by {{ {} }} threshold {} accuracy {} max_gradient {}", body,
        container, p_.threshold, p_.accuracy, p_.max_gradient);
    out += p_.all_intersections ? std::string(" all_intersections") : fmt::format(" max_trace {}", p_.max_trace);
    if (p_.open) out += " open";
    return out;
  }

  std::vector<double> values() const override {
    if (p_.sphere) return {p_.center.x, p_.center.y, p_.center.z, p_.radius, p_.threshold, p_.accuracy};
    return {p_.lo.x, p_.lo.y, p_.lo.z, p_.hi.x, p_.hi.y, p_.hi.z, p_.threshold, p_.accuracy};
  }

  std::vector<std::shared_ptr<const ir::Function>> functions() const override { return {p_.function}; }

 private:
  // A crossing: its distance, and 1 + the container's side (0 for the function's surface).
  struct Crossing {
    double t;
    int part;
  };
  // The most a ray lists: both container crossings and the roots POV-Ray looks for.
  static constexpr int kListed = 64;

  double value(const Vec3& p) const {
    const double args[3] = {p.x, p.y, p.z};
    return ir::evaluate(*p_.function, args);
  }

  bool in_container(const Vec3& p) const {
    if (p_.sphere) {
      const Vec3 v = p - p_.center;
      return glm::dot(v, v) <= p_.radius * p_.radius;
    }
    return p.x >= p_.lo.x && p.x <= p_.hi.x && p.y >= p_.lo.y && p.y <= p_.hi.y && p.z >= p_.lo.z &&
           p.z <= p_.hi.z;
  }

  // The container's entry and exit along o + t d (t1 may be negative for a sphere, 0 for a box
  // the ray starts in) and their sides (1 + box side; 1 for the sphere).
  bool container(const Vec3& o, const Vec3& d, double& t1, double& t2, int& s1, int& s2) const {
    if (p_.sphere) {
      const double len = glm::length(d);
      const Vec3 u = d / len;
      const Vec3 oc = p_.center - o;
      const double oc2 = glm::dot(oc, oc);
      const double closest = glm::dot(oc, u);
      const double r2 = p_.radius * p_.radius;
      if (oc2 >= r2 && closest < kEpsilon) return false;
      const double half2 = r2 - oc2 + closest * closest;
      if (half2 < kEpsilon) return false;
      const double half = std::sqrt(half2);
      t1 = (closest - half) / len;
      t2 = (closest + half) / len;
      s1 = s2 = 1;
      return true;
    }
    // POV-Ray's Box::Intersect: the slabs from t = 0.
    double lo = 0, hi = kBoundHuge;
    int slo = 0, shi = 0;
    for (int a = 0; a < 3; ++a) {
      if (d[a] < -kEpsilon) {
        double t = (p_.lo[a] - o[a]) / d[a];
        if (t < lo) return false;
        if (t <= hi) {
          shi = 2 * a;
          hi = t;
        }
        t = (p_.hi[a] - o[a]) / d[a];
        if (t >= lo) {
          if (t > hi) return false;
          slo = 2 * a + 1;
          lo = t;
        }
      } else if (d[a] > kEpsilon) {
        double t = (p_.hi[a] - o[a]) / d[a];
        if (t < lo) return false;
        if (t <= hi) {
          shi = 2 * a + 1;
          hi = t;
        }
        t = (p_.lo[a] - o[a]) / d[a];
        if (t >= lo) {
          if (t > hi) return false;
          slo = 2 * a;
          lo = t;
        }
      } else if (o[a] < p_.lo[a] || o[a] > p_.hi[a]) {
        return false;
      }
    }
    if (hi < kDepthTolerance) return false;
    t1 = lo;
    t2 = hi;
    s1 = 1 + slo;
    s2 = 1 + shi;
    return true;
  }

  // The function's value less the threshold along the ray, its sign flipped by `sign`.
  struct Ray {
    Vec3 o, d;
    double sign;
  };
  double along(const Isosurface::Ray& r, double t) const { return r.sign * (value(r.o + t * r.d) - p_.threshold); }

  // Function_Find_Root_R: whether [a, b] holds a root, its distance in `root`.
  bool find_root(const Isosurface::Ray& r, double ta, double fa, double tb, double fb, double dt, double span,
                 double& root) const {
    if (span < p_.accuracy) {
      if (fb < 0) {
        root = tb;
        return true;
      }
      return false;
    }
    if (fa + fb - dt < 0) {
      span *= 0.5;
      dt *= 0.5;
      const double tm = ta + span;
      const double fm = along(r, tm);
      if (find_root(r, ta, fa, tm, fm, dt, span, root)) return true;
      return find_root(r, tm, fm, tb, fb, dt, span, root);
    }
    return false;
  }

  // Every crossing POV-Ray's All_Intersections lists for the ray, in its order.
  int crossings(const Vec3& o, const Vec3& d, Crossing* out) const {
    double t1 = 0, t2 = 0;
    int s1 = 0, s2 = 0;
    if (!container(o, d, t1, t2, s1, s2)) return 0;
    if (t1 < 0) t1 = 0;
    int n = 0;
    int traced = 0;
    const double acc = p_.accuracy;
    const double maxg = p_.max_gradient;
    Isosurface::Ray r{o, d, 1.0};
    auto f = [&](double t) { return value(o + t * d) - p_.threshold; };
    if (!p_.open) {
      if (t1 > acc) {
        if (f(t1) < 0.0) {  // the ray meets the container where the function is below the threshold
          out[n++] = {t1, s1};
          ++traced;
          r.sign = -r.sign;
        }
      } else {
        if (f(t1) < maxg * acc * 4.0) {
          t1 = acc * 5.0;
          if (f(t1) < 0) r.sign = -1;
        }
        if (f(t2) < 0.0) out[n++] = {t2, s2};
      }
    }
    double tmax = t2 = std::min(t2, kBoundHuge);
    double tmin = t1 = std::min(t2, t1);
    if (tmax - tmin < acc) return 0;  // POV-Ray drops what it listed, too
    if (t1 < acc && r.sign == 1.0) {
      // The ray starts on the surface: step into it.
      if (std::abs(f(tmin)) < maxg * acc * 4.0) {
        tmin = acc * 5.0;
        if (f(tmin) < 0) r.sign = -1;
      }
    }
    const int wanted = p_.all_intersections ? kAllCrossings : p_.max_trace;
    const double len = glm::length(d);
    for (; traced < wanted && n < kListed; ++traced) {
      // Function_Find_Root over [tmin, tmax].
      double fa = along(r, tmin);
      if (p_.open && fa < 0.0) {
        r.sign = -r.sign;
        fa = -fa;
      }
      const double fb = along(r, tmax);
      const double span = tmax - tmin;
      double root = 0;
      if (!find_root(r, tmin, fa, tmax, fb, maxg * len * span, span, root)) break;
      out[n++] = {root, 0};
      tmin = root + acc * 5.0;
      if (tmax - tmin < acc) break;
      r.sign = -r.sign;
    }
    return n;
  }

  IsosurfaceParams p_;
};

}  // namespace

ir::ModelRef make_isosurface(IsosurfaceParams params) { return std::make_shared<Isosurface>(std::move(params)); }

}  // namespace povc::trace
