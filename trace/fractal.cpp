#include "trace/fractal.h"

#include <cmath>

namespace povc::trace {

namespace {

// The value where z escapes after `iters` steps, at its last value a + bi.
double exterior(const ir::Fractal& f, int iters, double a, double b) {
  const double k = f.exterior_factor;
  switch (f.exterior_type) {
    case 0: return k;
    case 1: return static_cast<double>(iters) / static_cast<double>(f.iterations);
    case 2: return a * k;
    case 3: return b * k;
    case 4: return a * a * k;
    case 5: return b * b * k;
    case 6: return std::sqrt(a * a + b * b) * k;
    case 7: return static_cast<double>(iters % static_cast<unsigned>(k)) / k;
    case 8: return static_cast<double>(iters % static_cast<unsigned>(1 + k)) / k;
    default: return 0;
  }
}

// The value where z stays bounded, `mindist2` the least |z|^2 met on the way.
double interior(const ir::Fractal& f, double a, double b, double mindist2) {
  const double k = f.interior_factor;
  switch (f.interior_type) {
    case 0: return k;
    case 1: return std::sqrt(mindist2) * k;
    case 2: return a * k;
    case 3: return b * k;
    case 4: return a * a * k;
    case 5: return b * b * k;
    case 6: return a * a + b * b * k;  // as POV-Ray 3.7 writes it: only b^2 is scaled
    default: return 0;
  }
}

// z^n for n > 4 by the binomial sums, in POV-Ray's order of terms.
void power(double a, double b, int n, double& re, double& im) {
  re = std::pow(a, n);
  double c = 1;  // C(n, k), built up term by term
  im = 0;
  for (int k = 1; k <= n; ++k) {
    c = c * (n - k + 1) / k;
    const double term = std::round(c) * std::pow(a, n - k) * std::pow(b, k);
    const bool negative = (k & 2) != 0;  // i^k's sign
    if (k % 2 == 0) {
      re += negative ? -term : term;
    } else {
      im += negative ? -term : term;
    }
  }
}

// mandel (c the point) and julia (c fixed): z -> z^n + c until |z|^2 > 4.
double mandel_julia(const ir::Fractal& f, const ir::Vec3& q, double cr, double ci) {
  double a = q.x, b = q.y;
  double a2 = a * a, b2 = b * b;
  double mindist2 = a2 + b2;
  for (int col = 0; col < f.iterations; ++col) {
    switch (f.exponent) {
      case 2:
        b = 2.0 * a * b + ci;
        a = a2 - b2 + cr;
        break;
      case 3:
        b = 3.0 * a2 * b - b2 * b + ci;
        a = a2 * a - 3.0 * a * b2 + cr;
        break;
      case 4:
        b = 4.0 * (a2 * a * b - a * b2 * b) + ci;
        a = a2 * a2 - 6.0 * a2 * b2 + b2 * b2 + cr;
        break;
      default: {
        double re, im;
        power(a, b, f.exponent, re, im);
        a = re + cr;
        b = im + ci;
        break;
      }
    }
    a2 = a * a;
    b2 = b * b;
    const double dist2 = a2 + b2;
    if (dist2 < mindist2) mindist2 = dist2;
    if (dist2 > 4.0) return exterior(f, col, a, b);
  }
  return interior(f, a, b, mindist2);
}

// The magnet formulas: z -> ((z^2 + c - 1) / (2z + c - 2))^2 (type 1) or its cubic form (type
// 2), until |z|^2 > 10000 or z is within 0.01 of 1.
double magnet(const ir::Fractal& f, const ir::Vec3& q, bool julia, bool second) {
  double a, b, a2, b2, mindist2, cr, ci;
  if (julia) {
    a = q.x, b = q.y;
    a2 = a * a, b2 = b * b;
    mindist2 = a2 + b2;
    cr = f.julia_re, ci = f.julia_im;
  } else {
    a = b = a2 = b2 = 0;
    mindist2 = 10000;
    cr = q.x, ci = q.y;
  }
  const double c1r = cr - 1, c2r = cr - 2;
  const double c1c2r = c1r * c2r - ci * ci;
  const double c1c2i = (c1r + c2r) * ci;
  for (int col = 0; col < f.iterations; ++col) {
    double t1r, t1i, t2r, t2i;
    if (!second) {
      t1r = a2 - b2 + cr - 1;
      t1i = 2 * a * b + ci;
      t2r = 2 * a + cr - 2;
      t2i = 2 * b + ci;
    } else {
      t1r = a2 * a - 3 * a * b2 + 3 * (a * c1r - b * ci) + c1c2r;
      t1i = 3 * a2 * b - b2 * b + 3 * (a * ci + b * c1r) + c1c2i;
      t2r = 3 * (a2 - b2) + 3 * (a * c2r - b * ci) + c1c2r + 1;
      t2i = 6 * a * b + 3 * (a * ci + b * c2r) + c1c2i;
    }
    const double t = t2r * t2r + t2i * t2i;
    a = (t1r * t2r + t1i * t2i) / t;
    b = (t1i * t2r - t1r * t2i) / t;
    b2 = b * b;
    b = 2 * a * b;
    a = a * a - b2;
    a2 = a * a;
    b2 = b * b;
    const double dist2 = a2 + b2;
    if (dist2 < mindist2) mindist2 = dist2;
    const double am1 = a - 1;
    if (dist2 > 10000.0 || am1 * am1 + b2 < 1 / 10000.0) return exterior(f, col, a, b);
  }
  return interior(f, a, b, mindist2);
}

}  // namespace

double fractal(const ir::Fractal& f, const ir::Vec3& q) {
  using K = ir::FractalKind;
  switch (f.kind) {
    case K::Mandel: return mandel_julia(f, q, q.x, q.y);
    case K::Julia: return mandel_julia(f, q, f.julia_re, f.julia_im);
    case K::Magnet1Mandel: return magnet(f, q, false, false);
    case K::Magnet1Julia: return magnet(f, q, true, false);
    case K::Magnet2Mandel: return magnet(f, q, false, true);
    case K::Magnet2Julia: return magnet(f, q, true, true);
  }
  return 0;
}

}  // namespace povc::trace
