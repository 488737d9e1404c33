#include "trace/shape/pov_solver.h"

#include <cmath>

namespace povc::trace {
namespace {

constexpr double kSmall = 1e-10;         // a coefficient or discriminant this small counts as 0
constexpr double kRelError = 1e-12;      // the relative accuracy the Sturm solver stops at
constexpr int kMaxIterations = 50;       // bisection and regula falsi steps per root
constexpr double kDifficultSpan = 1e12;  // a quartic whose coefficients span more goes to Sturm
constexpr double kFarthest = 1e7;        // the Sturm solver looks for roots in [0, this]

// x^2 c[0] + x c[1] + c[2]; a discriminant within kSmall of 0 is one (double) root.
int quadratic(const double* c, double* roots) {
  double a = c[0], b = -c[1], k = c[2];
  if (a == 0.0) {
    if (b == 0.0) return 0;
    roots[0] = k / b;
    return 1;
  }
  b /= a;
  k /= a;
  const double d = b * b - 4.0 * k;
  if (d > -kSmall && d < kSmall) {
    roots[0] = 0.5 * b;
    return 1;
  }
  if (d < 0.0) return 0;
  const double s = std::sqrt(d);
  roots[0] = 0.5 * (b + s);
  roots[1] = 0.5 * (b - s);
  return 2;
}

// The cubic by the trigonometric method (three real roots) or Cardano's (one).
int cubic(const double* c, double* roots) {
  const double a0 = c[0];
  if (a0 == 0.0) return quadratic(c + 1, roots);
  double a1 = c[1], a2 = c[2], a3 = c[3];
  if (a0 != 1.0) {
    a1 /= a0;
    a2 /= a0;
    a3 /= a0;
  }
  const double a1sq = a1 * a1;
  const double q = (a1sq - 3.0 * a2) / 9.0;
  const double r = (a1 * (a1sq - 4.5 * a2) + 13.5 * a3) / 27.0;
  const double q3 = q * q * q, r2 = r * r;
  const double shift = a1 / 3.0;
  if (q3 - r2 >= 0.0) {
    const double theta = std::acos(r / std::sqrt(q3)) / 3.0;
    const double m = -2.0 * std::sqrt(q);
    constexpr double kThird = 2.0943951023931954923084, kTwoThirds = 4.1887902047863909846168;
    roots[0] = m * std::cos(theta) - shift;
    roots[1] = m * std::cos(theta + kThird) - shift;
    roots[2] = m * std::cos(theta + kTwoThirds) - shift;
    return 3;
  }
  const double s = std::pow(std::sqrt(r2 - q3) + std::fabs(r), 1.0 / 3.0);
  roots[0] = (r < 0 ? 1.0 : -1.0) * (s + q / s) - shift;
  return 1;
}

// The quartic through the first root of Vieta's cubic resolvent, as two quadratic factors.
// The asymmetric signs of the double roots (p == 0) are POV-Ray's.
int quartic(const double* c, double* roots) {
  double c1 = c[1], c2 = c[2], c3 = c[3], c4 = c[4];
  if (c[0] != 1.0) {
    c1 /= c[0];
    c2 /= c[0];
    c3 /= c[0];
    c4 /= c[0];
  }
  const double c1sq = c1 * c1;
  double p = -0.375 * c1sq + c2;
  const double q = 0.125 * c1sq * c1 - 0.5 * c1 * c2 + c3;
  const double r = -0.01171875 * c1sq * c1sq + 0.0625 * c1sq * c2 - 0.25 * c1 * c3 + c4;
  const double resolvent[4] = {1.0, -0.5 * p, -r, 0.5 * r * p - 0.125 * q * q};
  double z3[3];
  if (cubic(resolvent, z3) == 0) return 0;
  const double z = z3[0];
  double d1 = 2.0 * z - p, d2;
  if (d1 < 0.0) {
    if (d1 > -kSmall) {
      d1 = 0.0;
    } else {
      return 0;
    }
  }
  if (d1 < kSmall) {
    d2 = z * z - r;
    if (d2 < 0.0) return 0;
    d2 = std::sqrt(d2);
  } else {
    d1 = std::sqrt(d1);
    d2 = 0.5 * q / d1;
  }
  const double d1sq = d1 * d1, shift = -0.25 * c1;
  int n = 0;
  p = d1sq - 4.0 * (z - d2);
  if (p == 0) {
    roots[n++] = -0.5 * d1 - shift;
  } else if (p > 0) {
    p = std::sqrt(p);
    roots[n++] = -0.5 * (d1 + p) + shift;
    roots[n++] = -0.5 * (d1 - p) + shift;
  }
  p = d1sq - 4.0 * (z + d2);
  if (p == 0) {
    roots[n++] = 0.5 * d1 - shift;
  } else if (p > 0) {
    p = std::sqrt(p);
    roots[n++] = 0.5 * (d1 + p) + shift;
    roots[n++] = 0.5 * (d1 - p) + shift;
  }
  return n;
}

// POV-Ray's test (from POV-Ray 1.0) for coefficients too far apart for the closed form. It keeps
// the signed value of the largest-so-far, so a negative one lets every later coefficient
// replace it: kept as it is, since it decides which solver makes the picture.
bool difficult(int n, const double* c) {
  double biggest = 0.0;
  for (int i = 0; i <= n; ++i)
    if (std::fabs(c[i]) > biggest) biggest = c[i];
  if (biggest == 0.0) return false;
  for (int i = 0; i <= n; ++i)
    if (c[i] != 0.0 && std::fabs(biggest / c[i]) > kDifficultSpan) return true;
  return false;
}

// ---- Sturm sequences; coefficients here are lowest power first ----

struct Poly {
  int order = 0;
  double c[kMaxPovSolverOrder + 1] = {};
  double at(double x) const {
    double v = c[order];
    for (int i = order - 1; i >= 0; --i) v = v * x + c[i];
    return v;
  }
};

// The remainder of u / v into r, where v's leading coefficient is +1 or -1; its order (0 when
// it is a constant). Trailing terms below kSmall are zeroed.
int remainder(const Poly& u, const Poly& v, Poly& r) {
  r = u;
  const int steps = u.order - v.order;
  if (v.c[v.order] < 0.0) {
    for (int k = steps - 1; k >= 0; k -= 2) r.c[k] = -r.c[k];
    for (int k = steps; k >= 0; --k)
      for (int j = v.order + k - 1; j >= k; --j) r.c[j] = -r.c[j] - r.c[v.order + k] * v.c[j - k];
  } else {
    for (int k = steps; k >= 0; --k)
      for (int j = v.order + k - 1; j >= k; --j) r.c[j] -= r.c[v.order + k] * v.c[j - k];
  }
  int k = v.order - 1;
  while (k >= 0 && std::fabs(r.c[k]) < kSmall) r.c[k--] = 0.0;
  r.order = k < 0 ? 0 : k;
  return r.order;
}

struct Sturm {
  Poly seq[kMaxPovSolverOrder + 1];
  int last = 0;  // the index of the sequence's last member

  // seq[0] is set (monic); the derivative, then negated remainders, each normalised.
  void build() {
    const int n = seq[0].order;
    seq[1].order = n - 1;
    const double f = std::fabs(seq[0].c[n] * n);
    for (int i = 1; i <= n; ++i) seq[1].c[i - 1] = seq[0].c[i] * i / f;
    int k = 2;
    while (k <= kMaxPovSolverOrder && remainder(seq[k - 2], seq[k - 1], seq[k]) != 0) {
      const double g = -std::fabs(seq[k].c[seq[k].order]);
      for (int i = seq[k].order; i >= 0; --i) seq[k].c[i] /= g;
      ++k;
    }
    if (k > kMaxPovSolverOrder) k = kMaxPovSolverOrder;
    seq[k].c[0] = -seq[k].c[0];
    last = k;
  }
  // Sign changes from value to value (a zero before a value counts as one, as in POV-Ray).
  template <class Value>
  int changes_of(Value value) const {
    int n = 0;
    double prev = value(seq[0]);
    for (int k = 1; k <= last; ++k) {
      const double v = value(seq[k]);
      if (prev == 0.0 || prev * v < 0) ++n;
      prev = v;
    }
    return n;
  }
  int changes(double x) const {
    return changes_of([x](const Poly& p) { return p.at(x); });
  }
};

// The root of p in [a, b] by regula falsi (the Illinois variant); false if it does not settle.
bool regula_falsi(const Poly& p, double a, double b, double& root) {
  double fa = p.at(a), fb = p.at(b);
  if (fa * fb > 0.0) return false;
  if (std::fabs(fa) < kSmall) {
    root = a;
    return true;
  }
  if (std::fabs(fb) < kSmall) {
    root = b;
    return true;
  }
  double last = fa;
  for (int i = 0; i < kMaxIterations; ++i) {
    const double x = (fb * a - fa * b) / (fb - fa);
    const double fx = p.at(x);
    if (std::fabs(x) > kRelError ? std::fabs(fx / x) < kRelError : std::fabs(fx) < kRelError) {
      root = x;
      return true;
    }
    // Move the end whose value has fx's sign; halve the other end's value when the same end moves
    // twice running.
    if ((fa < 0) == (fx < 0)) {
      a = x;
      fa = fx;
      if (last * fx > 0) fb /= 2;
    } else {
      b = x;
      fb = fx;
      if (last * fx > 0) fa /= 2;
    }
    if (std::fabs(b - a) < kRelError) {
      root = x;
      return true;
    }
    last = fx;
  }
  return false;
}

bool narrow_enough(double lo, double hi, double mid) {
  return std::fabs(mid) > kRelError ? std::fabs((hi - lo) / mid) < kRelError : std::fabs(hi - lo) < kRelError;
}

// The roots in [lo, hi], where the sequence has at_lo and at_hi sign changes.
int bisect(const Sturm& s, double lo, double hi, int at_lo, int at_hi, double* roots) {
  double mid = lo;
  if (at_lo - at_hi == 1) {
    if (regula_falsi(s.seq[0], lo, hi, roots[0])) return 1;
    for (int i = 0; i < kMaxIterations; ++i) {
      mid = (lo + hi) / 2;
      const int at_mid = s.changes(mid);
      if (at_mid < at_hi || at_mid > at_lo) return 0;  // rounding broke the sequence
      if (narrow_enough(lo, hi, mid)) break;
      if (at_lo == at_mid) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    roots[0] = mid;
    return 1;
  }
  for (int i = 0; i < kMaxIterations; ++i) {
    mid = (lo + hi) / 2;
    const int at_mid = s.changes(mid);
    if (at_mid < at_hi || at_mid > at_lo) return 0;
    if (narrow_enough(lo, hi, mid)) break;
    const int below = at_lo - at_mid, above = at_mid - at_hi;
    if (below != 0 && above != 0) {
      const int n = bisect(s, lo, mid, at_lo, at_mid, roots);
      return n + bisect(s, mid, hi, at_mid, at_hi, roots + n);
    }
    if (below == 0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  roots[0] = mid;  // roots closer than the bisection can tell apart: one
  return 1;
}

int sturm_roots(int n, const double* c, double* roots) {
  Sturm s;
  s.seq[0].order = n;
  for (int i = 0; i <= n; ++i) s.seq[0].c[n - i] = c[i] / c[0];
  s.build();
  // No roots at all on the positive side: the counts at 0 and at infinity agree.
  const int at_zero = s.changes_of([](const Poly& p) { return p.c[0]; });
  const int at_inf = s.changes_of([](const Poly& p) { return p.c[p.order]; });
  if (at_zero == at_inf) return 0;
  const int at_lo = s.changes(0.0), at_hi = s.changes(kFarthest);
  if (at_lo == at_hi) return 0;
  return bisect(s, 0.0, kFarthest, at_lo, at_hi, roots);
}

}  // namespace

int pov_solve_polynomial(int n, const double* c0, double* roots, bool sturm, double epsilon) {
  if (n < 0 || n > kMaxPovSolverOrder) return 0;
  int lead = 0;
  while (lead < n && std::fabs(c0[lead]) < kSmall) ++lead;
  n -= lead;
  const double* c = c0 + lead;
  // A root within epsilon of 0 (the ray leaving the surface it starts on): solved without it.
  const bool drop_zero = epsilon > 0.0 && n >= 3 && c[n - 1] != 0.0 && std::fabs(c[n] / c[n - 1]) < epsilon;
  switch (n) {
    case 0: return 0;
    case 1:
      if (c[0] == 0.0) return 0;
      roots[0] = -c[1] / c[0];
      return 1;
    case 2: return quadratic(c, roots);
    case 3:
      if (drop_zero) return quadratic(c, roots);
      return sturm ? sturm_roots(3, c, roots) : cubic(c, roots);
    case 4:
      if (drop_zero) return sturm ? sturm_roots(3, c, roots) : cubic(c, roots);
      return sturm || difficult(4, c) ? sturm_roots(4, c, roots) : quartic(c, roots);
    default:
      // POV-Ray solves the reduced polynomial here too but then the whole one, whose roots it
      // keeps: higher orders drop no root.
      return sturm_roots(n, c, roots);
  }
}

}  // namespace povc::trace
