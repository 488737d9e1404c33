// The julia_fractal as POV-Ray 3.7 traces it (fractal.cpp, quatern.cpp, hcmplx.cpp by Pascal
// Massimino): a point is in the set when its orbit stays within the exit radius for
// max_iteration steps. A ray is marched through the bounding sphere with steps of at least
// 1 / precision (longer where a distance estimate allows), the crossing is bisected down to
// 1e-7, and the normal comes from the derivative of the orbit at the inside end of the crossing.
#include "trace/shape/julia_fractal.h"

#include <fmt/format.h>

#include <cmath>
#include <vector>

namespace povc::trace {
namespace {

using Quad = std::array<double, 4>;

// POV-Ray's tolerances: the bisection's end and the first step (fractal.cpp), the smallest
// useful slope of the hypercomplex step estimate (hcmplx.cpp), a ray's grazing limit (spheres).
constexpr double kFractalTolerance = 1e-7;
constexpr double kSlopeTolerance = 1e-8;
constexpr double kSphereEpsilon = 1e-10;

double norm2(const Quad& q) { return q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]; }

class JuliaFractal final : public ir::ShapeModel {
 public:
  explicit JuliaFractal(const JuliaFractalParams& p) : p_(p), step_(1.0 / p.precision) {
    if (p.algebra == JuliaAlgebra::Quaternion) {
      radius_ = std::min(2.0, 1.0 + std::sqrt(norm2(p.c)) + kFractalTolerance);
      exit_ = radius_ * radius_ + kFractalTolerance;
    } else {
      radius_ = 4.0;
      exit_ = 16.0;
    }
  }

  std::string_view keyword() const override { return "julia_fractal"; }

  ir::Aabb bounds() const override { return {Vec3(-radius_), Vec3(radius_)}; }

  bool intersect(const Vec3& origin, const Vec3& direction, double tmin, double tmax,
                 ShapeHit& hit) const override {
    const double len = glm::length(direction);
    if (!(len > 0)) return false;
    const Vec3 d = direction / len;
    double depth = 0, depth_max = 0;
    if (!bounding_sphere(origin, d, depth, depth_max)) return false;
    if (depth_max < kFractalTolerance) return false;
    depth = std::max(depth, kFractalTolerance);
    std::vector<Quad> orbit(p_.max_iteration + 1);
    Vec3 next = origin + depth * d;
    double dist = 0;
    bool current = estimate(next, d, dist, orbit);
    if (current) {  // a ray that starts inside (a shadow ray) is moved off its start
      next += 2.0 * kFractalTolerance * d;
      depth += 2.0 * kFractalTolerance;
      if (depth > depth_max) return false;
      current = estimate(next, d, dist, orbit);
    }
    // March until the side changes, keeping the last point before the change.
    Vec3 before;
    for (;;) {
      dist = std::max(dist, step_);
      depth += dist;
      if (depth > depth_max) return false;
      before = next;
      next += dist * d;
      double dist_next = 0;
      if (estimate(next, d, dist_next, orbit) != current) {
        depth -= dist;
        break;
      }
      dist = dist_next;
    }
    // Bisect, keeping `before` on the starting side.
    while (dist > kFractalTolerance) {
      dist *= 0.5;
      const Vec3 mid = before + dist * d;
      if (iterate(mid, orbit, true) == current) {
        before = mid;
        depth += dist;
        if (depth > depth_max) return false;
      }
    }
    if (!current) depth += dist;  // the crossing is reported at its inside end
    // POV-Ray reports only the first crossing of a fractal that is not in CSG.
    const double t = depth / len;
    if (!(t > tmin && t < tmax)) return false;
    hit.t = t;
    return true;
  }

  // The orbit's derivative, followed without the exit test (the point is on the surface).
  Vec3 normal(const Vec3& p, const ShapeHit&) const override {
    std::vector<Quad> orbit(p_.max_iteration + 1);
    iterate(p, orbit, false);
    const Vec3 n = p_.algebra == JuliaAlgebra::Quaternion ? quaternion_normal(orbit, p_.max_iteration)
                                                          : hypercomplex_normal(orbit, p_.max_iteration, scaled());
    // Many steps of z^3 overflow the derivative (POV-Ray's normal is then not a number too):
    // the bounding sphere's normal stands in.
    if (!(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z))) return p;
    return n;
  }

  bool inside(const Vec3& p) const override {
    std::vector<Quad> orbit(p_.max_iteration + 1);
    return iterate(p, orbit, true);
  }

  std::string describe() const override {
    return fmt::format("julia_fractal <{:g}, {:g}, {:g}, {:g}> {} {} max_iteration {} precision {:g} slice <{:g}, {:g}, {:g}, {:g}>, {:g}",
                       p_.c[0], p_.c[1], p_.c[2], p_.c[3], algebra_name(), function_name(), p_.max_iteration,
                       p_.precision, p_.slice[0], p_.slice[1], p_.slice[2], p_.slice[3], p_.slice_distance);
  }
  std::string sdl() const override {
    return fmt::format("julia_fractal {{ <{}, {}, {}, {}> {} {} max_iteration {} precision {} slice <{}, {}, {}, {}>, {}",
                       p_.c[0], p_.c[1], p_.c[2], p_.c[3], algebra_name(), function_name(), p_.max_iteration,
                       p_.precision, p_.slice[0], p_.slice[1], p_.slice[2], p_.slice[3], p_.slice_distance);
  }
  std::vector<double> values() const override {
    return {p_.c[0], p_.c[1], p_.c[2], p_.c[3], p_.precision, p_.slice_distance};
  }

 private:
  const char* algebra_name() const { return p_.algebra == JuliaAlgebra::Quaternion ? "quaternion" : "hypercomplex"; }
  const char* function_name() const { return p_.function == JuliaFunction::Sqr ? "sqr" : "cube"; }

  // The entry and exit distances of the bounding sphere about the origin (unit direction).
  bool bounding_sphere(const Vec3& o, const Vec3& d, double& near, double& far) const {
    const double r2 = radius_ * radius_;
    const double oc2 = glm::dot(o, o);
    const double closest = -glm::dot(o, d);
    if (oc2 >= r2 && closest < kSphereEpsilon) return false;
    const double half2 = r2 - oc2 + closest * closest;
    if (!(half2 > kSphereEpsilon)) return false;
    const double half = std::sqrt(half2);
    near = closest - half;
    far = closest + half;
    return true;
  }

  // The 4-D point of the slice above a 3-D point.
  Quad lift(const Vec3& p) const {
    const auto& s = p_.slice;
    return {p.x, p.y, p.z, (p_.slice_distance - s[0] * p.x - s[1] * p.y - s[2] * p.z) / s[3]};
  }

  // One step z -> f(z) + c.
  Quad step(const Quad& q) const {
    const double x = q[0], y = q[1], z = q[2], w = q[3];
    if (p_.algebra == JuliaAlgebra::Quaternion) {
      const double d = y * y + z * z + w * w, x2 = x * x;
      if (p_.function == JuliaFunction::Sqr) {
        const double x_2 = 2.0 * x;
        return {x2 - d + p_.c[0], x_2 * y + p_.c[1], x_2 * z + p_.c[2], x_2 * w + p_.c[3]};
      }
      const double k = 3.0 * x2 - d;
      return {x * (x2 - 3.0 * d) + p_.c[0], y * k + p_.c[1], z * k + p_.c[2], w * k + p_.c[3]};
    }
    return {x * x + w * w - (y * y + z * z) + p_.c[0], 2.0 * (x * y - z * w) + p_.c[1],
            2.0 * (x * z - w * y) + p_.c[2], 2.0 * (x * w + y * z) + p_.c[3]};
  }

  // The orbit of a point into `orbit` (0..max_iteration); whether it stays (is in the set).
  // Without `escape` the whole orbit is followed. `escaped_at` is the step whose test failed.
  bool iterate(const Vec3& p, std::vector<Quad>& orbit, bool escape, int* escaped_at = nullptr,
               double* escaped_norm = nullptr) const {
    orbit[0] = lift(p);
    for (int i = 1; i <= p_.max_iteration; ++i) {
      const double n = norm2(orbit[i - 1]);
      if (escape && n > exit_) {
        if (escaped_at) *escaped_at = i;
        if (escaped_norm) *escaped_norm = n;
        return false;
      }
      orbit[i] = step(orbit[i - 1]);
    }
    return true;
  }

  // Whether a point is in the set, with the step the march may take from it: 1 / precision
  // inside, and outside a lower bound of the distance to the set (quaternions) or the step that
  // the orbit's slope along the ray suggests (hypercomplex numbers).
  bool estimate(const Vec3& p, const Vec3& d, double& dist, std::vector<Quad>& orbit) const {
    int at = 0;
    double n = 0;
    if (iterate(p, orbit, true, &at, &n)) {
      dist = step_;
      return true;
    }
    if (p_.algebra == JuliaAlgebra::Quaternion) {
      // |z_i|^2 / |dz_i/dz_0|^2 with |dz_i/dz_0| = k^i |z_0 ... z_(i-1)|, k the power.
      const double k = p_.function == JuliaFunction::Sqr ? 2.0 : 3.0;
      double scale = 1.0 / k, product = norm2(orbit[0]);
      for (int j = 1; j < at; ++j) {
        product *= norm2(orbit[j]);
        scale /= k;
      }
      dist = scale * std::sqrt(n / product) * std::log(n);
      return false;
    }
    double slope = glm::dot(hypercomplex_normal(orbit, at - 1, scaled()), d);
    dist = step_;
    if (slope < -kSlopeTolerance) {
      slope *= -2.0;
      if (n > step_ * slope && n < 30 * step_ * slope) dist = n / slope;
    }
    return false;
  }

  // The gradient of the orbit's last value for the quaternion maps, a 3x4 Jacobian carried along.
  static Vec3 quaternion_normal_rows(const std::vector<Quad>& orbit, int steps, bool cube) {
    double m[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
    for (int i = 1; i <= steps; ++i) {
      const double x = orbit[i - 1][0], y = orbit[i - 1][1], z = orbit[i - 1][2], w = orbit[i - 1][3];
      for (auto& r : m) {
        if (!cube) {
          const double r0 = r[0] * x - r[1] * y - r[2] * z - r[3] * w;
          r[1] = r[0] * y + x * r[1];
          r[2] = r[0] * z + x * r[2];
          r[3] = r[0] * w + x * r[3];
          r[0] = r0;
        } else {
          const double d = y * y + z * z + w * w, x2 = x * x;
          const double a = x2 - d, b = 3.0 * x2 - d;
          const double e = 2.0 * (r[1] * y + r[2] * z + r[3] * w);
          const double f = 6.0 * x * r[0] - e;
          r[0] = (r[0] * a - x * e) * 3.0;
          r[1] = r[1] * b + y * f;
          r[2] = r[2] * b + z * f;
          r[3] = r[3] * b + w * f;
        }
      }
    }
    const Quad& q = orbit[steps];
    Vec3 out;
    for (int k = 0; k < 3; ++k) out[k] = m[k][0] * q[0] + m[k][1] * q[1] + m[k][2] * q[2] + m[k][3] * q[3];
    return out;
  }

  Vec3 quaternion_normal(const std::vector<Quad>& orbit, int steps) const {
    return quaternion_normal_rows(orbit, steps, p_.function == JuliaFunction::Cube);
  }

  // POV-Ray's hypercomplex `cube` iterates z^2 + c as sqr does, but leaves the powers of 2 out of
  // the gradient, which changes the march's step estimate.
  bool scaled() const { return p_.function == JuliaFunction::Sqr; }

  // The hypercomplex gradient: the product of the orbit's values (the derivative of z^2 up to
  // powers of 2, kept when `scaled`) against the last value.
  static Vec3 hypercomplex_normal(const std::vector<Quad>& orbit, int steps, bool scaled) {
    double x = orbit[0][0], y = orbit[0][1], z = orbit[0][2], w = orbit[0][3];
    double scale = 2.0;
    for (int i = 1; i < steps; ++i) {
      const double a = orbit[i][0], b = orbit[i][1], c = orbit[i][2], e = orbit[i][3];
      const double xx = a * x - b * y - c * z + e * w;
      const double yy = b * x + a * y - e * z - c * w;
      const double zz = c * x - e * y + a * z - b * w;
      const double ww = e * x + c * y + b * z + a * w;
      x = xx, y = yy, z = zz, w = ww;
      scale *= 2.0;
    }
    if (!scaled) scale = 1.0;
    const Quad& q = orbit[steps];
    const double n1 = q[0] * scale, n2 = q[1] * scale, n3 = q[2] * scale, n4 = q[3] * scale;
    return {x * n1 + y * n2 + z * n3 + w * n4, -y * n1 + x * n2 - w * n3 + z * n4,
            -z * n1 - w * n2 + x * n3 + y * n4};
  }

  JuliaFractalParams p_;
  double step_;    // 1 / precision
  double radius_;  // of the bounding sphere about the origin
  double exit_;    // the squared exit radius of an orbit
};

}  // namespace

ir::ModelRef make_julia_fractal(const JuliaFractalParams& p) { return std::make_shared<JuliaFractal>(p); }

}  // namespace povc::trace
