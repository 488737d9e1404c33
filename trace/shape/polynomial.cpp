#include "trace/shape/polynomial.h"

#include <algorithm>
#include <cmath>

namespace povc::trace {
namespace {

// A polynomial of degree `n`, coefficients highest power first.
struct Poly {
  int n = -1;
  double c[kMaxPolynomialDegree + 1];  // c[0..n]; left uninitialised: a chain holds 36 of these

  double at(double x) const {
    double v = c[0];
    for (int i = 1; i <= n; ++i) v = v * x + c[i];
    return v;
  }
  // The value and the derivative at x.
  void at(double x, double& v, double& dv) const {
    v = c[0];
    dv = 0;
    for (int i = 1; i <= n; ++i) {
      dv = dv * x + v;
      v = v * x + c[i];
    }
  }
};

// The remainder of a / b, negated (the next member of a Sturm sequence); b's leading
// coefficient is not zero.
Poly negated_remainder(const Poly& a, const Poly& b) {
  double r[kMaxPolynomialDegree + 1];
  std::copy(a.c, a.c + a.n + 1, r);
  for (int k = 0; k + b.n <= a.n; ++k) {
    const double q = r[k] / b.c[0];
    for (int i = 0; i <= b.n; ++i) r[k + i] -= q * b.c[i];
  }
  // What is left: r[a.n - b.n + 1 .. a.n], degree below b's. Terms tiny beside the dividend's
  // coefficients are rounding left over from the division (an exact division's remainder, where
  // the polynomial has a repeated root) and are dropped.
  Poly out;
  const int first = a.n - b.n + 1;
  double scale = 0;
  for (int i = 0; i <= a.n; ++i) scale = std::max(scale, std::abs(a.c[i]));
  int lead = first;
  while (lead <= a.n && std::abs(r[lead]) <= 1e-12 * scale) ++lead;
  if (lead > a.n) return out;  // exact division: degree -1
  out.n = a.n - lead;
  for (int i = 0; i <= out.n; ++i) out.c[i] = -r[lead + i];
  return out;
}

struct Sturm {
  Poly chain[kMaxPolynomialDegree + 1];
  int count = 0;

  explicit Sturm(const Poly& p) {
    chain[0] = p;
    Poly& d = chain[1];
    d.n = p.n - 1;
    for (int i = 0; i <= d.n; ++i) d.c[i] = p.c[i] * (p.n - i);
    count = 2;
    while (chain[count - 1].n > 0) {
      Poly next = negated_remainder(chain[count - 2], chain[count - 1]);
      if (next.n < 0) break;
      chain[count++] = next;
    }
  }
  // Sign changes along the chain at x: the number of distinct roots above x, less a constant.
  int changes(double x) const {
    int n = 0;
    double last = 0;
    for (int k = 0; k < count; ++k) {
      const double v = chain[k].at(x);
      if (v == 0) continue;
      if (last != 0 && (v < 0) != (last < 0)) ++n;
      last = v;
    }
    return n;
  }
};

// The one root of p in (lo, hi): bisection by Sturm counts where p does not change sign (a
// double root), else Newton steps kept inside the bracket.
double polish(const Poly& p, const Sturm& s, double lo, double hi, int changes_lo) {
  double flo = p.at(lo), fhi = p.at(hi);
  if ((flo < 0) == (fhi < 0) || flo == 0 || fhi == 0) {
    for (int i = 0; i < 200 && hi - lo > 1e-14 * std::max(1.0, std::abs(lo)); ++i) {
      const double mid = 0.5 * (lo + hi);
      if (s.changes(mid) < changes_lo) {
        hi = mid;
      } else {
        lo = mid;
      }
    }
    return 0.5 * (lo + hi);
  }
  double x = 0.5 * (lo + hi);
  for (int i = 0; i < 100; ++i) {
    double v, dv;
    p.at(x, v, dv);
    if (v == 0) return x;
    if ((v < 0) == (flo < 0)) {
      lo = x;
    } else {
      hi = x;
    }
    double next = dv != 0 ? x - v / dv : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // a Newton step out of the bracket
    if (std::abs(next - x) <= 1e-15 * std::max(1.0, std::abs(x)) ||
        hi - lo <= 1e-15 * std::max(1.0, std::abs(x)))
      return next;
    x = next;
  }
  return x;
}

// Roots in (lo, hi) with changes_lo - changes_hi of them, split until each interval holds one.
void isolate(const Poly& p, const Sturm& s, double lo, double hi, int changes_lo, int changes_hi,
             double* roots, int& found, int depth) {
  const int n = changes_lo - changes_hi;
  if (n <= 0) return;
  if (n == 1) {
    roots[found++] = polish(p, s, lo, hi, changes_lo);
    return;
  }
  const double mid = 0.5 * (lo + hi);
  if (depth > 80 || !(mid > lo && mid < hi)) {  // roots closer than doubles tell apart: one
    roots[found++] = mid;
    return;
  }
  const int changes_mid = s.changes(mid);
  isolate(p, s, lo, mid, changes_lo, changes_mid, roots, found, depth + 1);
  isolate(p, s, mid, hi, changes_mid, changes_hi, roots, found, depth + 1);
}

}  // namespace

int real_roots(const double* c, int n, double lo, double hi, double* roots) {
  if (n > kMaxPolynomialDegree) return 0;
  double scale = 0;
  for (int i = 0; i <= n; ++i) scale = std::max(scale, std::abs(c[i]));
  if (!(scale > 0) || !std::isfinite(scale)) return 0;
  int lead = 0;
  while (lead < n && std::abs(c[lead]) <= 1e-14 * scale) ++lead;
  Poly p;
  p.n = n - lead;
  for (int i = 0; i <= p.n; ++i) p.c[i] = c[lead + i] / scale;
  if (p.n == 0) return 0;
  if (p.n == 1) {
    const double x = -p.c[1] / p.c[0];
    if (!(x > lo && x < hi)) return 0;
    roots[0] = x;
    return 1;
  }
  if (p.n == 2) {
    // The quadratic formula in the form that loses no digits to cancellation.
    const double a = p.c[0], b = p.c[1], c = p.c[2];
    const double disc = b * b - 4 * a * c;
    if (disc < 0) return 0;
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    double x0 = q / a, x1 = q != 0 ? c / q : x0;
    if (x0 > x1) std::swap(x0, x1);
    int found = 0;
    if (x0 > lo && x0 < hi) roots[found++] = x0;
    if (x1 != x0 && x1 > lo && x1 < hi) roots[found++] = x1;
    return found;
  }
  // No root lies beyond Cauchy's bound 1 + max |c_i / c_0|.
  double bound = 0;
  for (int i = 1; i <= p.n; ++i) bound = std::max(bound, std::abs(p.c[i] / p.c[0]));
  bound += 1;
  lo = std::max(lo, -bound);
  hi = std::min(hi, bound);
  if (!(lo < hi)) return 0;
  const Sturm s(p);
  int found = 0;
  isolate(p, s, lo, hi, s.changes(lo), s.changes(hi), roots, found, 0);
  return found;
}

}  // namespace povc::trace
