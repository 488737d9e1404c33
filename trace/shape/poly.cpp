// The polynomial surfaces as POV-Ray 3.7 traces them: the ray, its direction made unit, is put
// into the polynomial, which becomes one in t; order 2 is solved by the quadratic formula, higher
// orders by POV-Ray's own solver (trace/shape/pov_solver.h), whose closed-form quartic leaves
// the same noise in the pictures as POV-Ray's. Roots within 1e-4 of the start are not hits.
#include "trace/shape/poly.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>

#include "trace/ray.h"
#include "trace/shape/pov_solver.h"
#include "trace/shape/shape_hit.h"

namespace povc::trace {
namespace {

constexpr double kDepthTolerance = 1e-4;   // POV-Ray's: nearer roots are the ray's own start
constexpr double kInsideTolerance = 1e-4;  // inside where the polynomial is below this
constexpr double kRootTolerance = 1e-4;    // a root this near 0 is dropped by the solver
constexpr double kCoeffLimit = 1e-20;      // order 2: a t^2 or t coefficient below this is 0

struct Term {
  double c;
  int i, j, k;  // the powers of x, y, z
};

// binomial[n][r] for n up to 35 (the largest, C(35, 17), fits a double exactly).
struct Binomials {
  double b[kMaxPolyOrder + 1][kMaxPolyOrder + 1] = {};
  Binomials() {
    for (int n = 0; n <= kMaxPolyOrder; ++n) {
      b[n][0] = b[n][n] = 1;
      for (int r = 1; r < n; ++r) b[n][r] = b[n - 1][r - 1] + b[n - 1][r];
    }
  }
};
const Binomials kBinomials;

std::string coefficient_list(const std::vector<double>& c) {
  std::string s;
  for (size_t i = 0; i < c.size(); ++i) s += fmt::format("{}{}", i ? ", " : "", c[i]);
  return s;
}

class Poly final : public ir::ShapeModel {
 public:
  Poly(std::string_view keyword, int order, std::vector<double> coeffs, bool sturm)
      : keyword_(keyword), order_(order), coeffs_(std::move(coeffs)), sturm_(sturm) {
    size_t n = 0;
    for (int i = order_; i >= 0; --i)
      for (int j = order_ - i; j >= 0; --j)
        for (int k = order_ - i - j; k >= 0; --k, ++n)
          if (coeffs_[n] != 0.0) terms_.push_back({coeffs_[n], i, j, k});
  }

  std::string_view keyword() const override { return keyword_; }

  // No box: POV-Ray bounds a poly only by its clipped_by or bounded_by.
  ir::Aabb bounds() const override {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {Vec3(-inf), Vec3(inf)};
  }

  bool intersect(const Vec3& o, const Vec3& direction, double tmin, double tmax,
                 ShapeHit& hit) const override {
    const double len = glm::length(direction);
    if (!(len > 0)) return false;
    const Vec3 d = direction / len;
    double roots[kMaxPolyOrder];
    const int n = order_ == 2 ? quadratic_roots(o, d, roots) : roots_along(o, d, roots);
    bool found = false;
    for (int r = 0; r < n; ++r) {
      if (!(roots[r] > kDepthTolerance)) continue;
      const double t = roots[r] / len;
      if (t > tmin && t < tmax && (!found || t < hit.t)) {
        hit.t = t;
        found = true;
      }
    }
    return found;
  }

  Vec3 normal(const Vec3& p, const ShapeHit&) const override {
    double px[kMaxPolyOrder + 1], py[kMaxPolyOrder + 1], pz[kMaxPolyOrder + 1];
    powers(p, px, py, pz);
    Vec3 g(0.0);
    for (const Term& t : terms_) {
      if (t.i > 0) g.x += t.i * t.c * (px[t.i - 1] * py[t.j] * pz[t.k]);
      if (t.j > 0) g.y += t.j * t.c * (px[t.i] * py[t.j - 1] * pz[t.k]);
      if (t.k > 0) g.z += t.k * t.c * (px[t.i] * py[t.j] * pz[t.k - 1]);
    }
    return g == Vec3(0.0) ? Vec3(1, 0, 0) : g;  // POV-Ray's choice where the gradient vanishes
  }

  bool inside(const Vec3& p) const override { return value(p) < kInsideTolerance; }

  std::string describe() const override {
    return fmt::format("{} order {} <{}> sturm {}", keyword_, order_, coefficient_list(coeffs_),
                       sturm_ ? "yes" : "no");
  }
  std::string sdl() const override {
    const std::string order = keyword_ == "poly" ? fmt::format("{}, ", order_) : "";
    return fmt::format("{} {{ {}<{}>{}", keyword_, order, coefficient_list(coeffs_), sturm_ ? " sturm" : "");
  }
  std::vector<double> values() const override { return coeffs_; }

 private:
  void powers(const Vec3& p, double* px, double* py, double* pz) const {
    px[0] = py[0] = pz[0] = 1.0;
    for (int e = 1; e <= order_; ++e) {
      px[e] = px[e - 1] * p.x;
      py[e] = py[e - 1] * p.y;
      pz[e] = pz[e - 1] * p.z;
    }
  }

  double value(const Vec3& p) const {
    double px[kMaxPolyOrder + 1], py[kMaxPolyOrder + 1], pz[kMaxPolyOrder + 1];
    powers(p, px, py, pz);
    double v = 0.0;
    for (const Term& t : terms_) v += t.c * px[t.i] * py[t.j] * pz[t.k];
    return v;
  }

  // Order 2 as POV-Ray's intersect_quadratic: both roots of a t^2 + b t + c, even a double one.
  int quadratic_roots(const Vec3& o, const Vec3& d, double* roots) const {
    const double* a = coeffs_.data();
    const double ac = a[0] * d.x * d.x + a[1] * d.x * d.y + a[2] * d.x * d.z + a[4] * d.y * d.y +
                      a[5] * d.y * d.z + a[7] * d.z * d.z;
    const double bc = 2 * a[0] * o.x * d.x + a[1] * (o.x * d.y + d.x * o.y) + a[2] * (o.x * d.z + d.x * o.z) +
                      a[3] * d.x + 2 * a[4] * o.y * d.y + a[5] * (o.y * d.z + d.y * o.z) + a[6] * d.y +
                      2 * a[7] * o.z * d.z + a[8] * d.z;
    const double cc = a[0] * o.x * o.x + a[1] * o.x * o.y + a[2] * o.x * o.z + a[3] * o.x + a[4] * o.y * o.y +
                      a[5] * o.y * o.z + a[6] * o.y + a[7] * o.z * o.z + a[8] * o.z + a[9];
    if (std::fabs(ac) < kCoeffLimit) {
      if (std::fabs(bc) < kCoeffLimit) return 0;
      roots[0] = -cc / bc;
      return 1;
    }
    double disc = bc * bc - 4.0 * ac * cc;
    if (disc < 0.0) return 0;
    disc = std::sqrt(disc);
    roots[0] = (-bc + disc) / (2.0 * ac);
    roots[1] = (-bc - disc) / (2.0 * ac);
    return 2;
  }

  // The polynomial in t along o + t d, highest power first, then its roots. Each term's factors
  // (o + t d)^p are expanded by the binomial theorem, and multiplied out in POV-Ray's order.
  int roots_along(const Vec3& o, const Vec3& d, double* roots) const {
    const int n = order_;
    double po[3][kMaxPolyOrder + 1], pd[3][kMaxPolyOrder + 1];
    for (int axis = 0; axis < 3; ++axis) {
      po[axis][0] = pd[axis][0] = 1.0;
      for (int e = 1; e <= n; ++e) {
        po[axis][e] = po[axis][e - 1] * o[axis];
        pd[axis][e] = pd[axis][e - 1] * d[axis];
      }
    }
    // expand(axis, p, h): the t^(p - h) coefficient of (o + t d)^p.
    auto expand = [&](int axis, int p, double* out) {
      for (int h = 0; h <= p; ++h) out[h] = kBinomials.b[p][h] * pd[axis][p - h] * po[axis][h];
    };
    double eqn[kMaxPolyOrder + 1] = {};  // eqn[h]: the coefficient of t^(n - h)
    double ex[kMaxPolyOrder + 1], ey[kMaxPolyOrder + 1], ez[kMaxPolyOrder + 1];
    int last_i = -1, last_j = -1;
    for (const Term& t : terms_) {
      if (t.i != last_i) {
        expand(0, t.i, ex);
        last_i = t.i;
        last_j = -1;
      }
      if (t.j != last_j) {
        expand(1, t.j, ey);
        last_j = t.j;
      }
      expand(2, t.k, ez);
      const int offset = n - (t.i + t.j + t.k);
      for (int a = 0; a <= t.i; ++a)
        for (int b = 0; b <= t.j; ++b)
          for (int c = 0; c <= t.k; ++c) eqn[offset + a + b + c] += t.c * ex[a] * ey[b] * ez[c];
    }
    int lead = 0;
    while (lead <= n && eqn[lead] == 0.0) ++lead;
    const int degree = n - lead;
    if (degree <= 1) return 0;  // POV-Ray solves only what is at least quadratic
    return pov_solve_polynomial(degree, eqn + lead, roots, sturm_, kRootTolerance);
  }

  std::string keyword_;
  int order_;
  std::vector<double> coeffs_;
  bool sturm_;
  std::vector<Term> terms_;  // the non-zero coefficients, in the listed order
};

}  // namespace

ir::ModelRef make_poly(std::string_view keyword, int order, std::vector<double> coeffs, bool sturm) {
  return std::make_shared<Poly>(keyword, order, std::move(coeffs), sturm);
}

}  // namespace povc::trace
