// Real roots of polynomials, for the shapes whose surfaces are polynomial in the ray parameter
// (torus, poly, cubic, quartic, ...). Roots are isolated with a Sturm sequence, so that none is
// lost to a poor starting guess (POV-Ray's `sturm` keyword asks for this; povc always does it),
// then polished by safeguarded Newton steps.
#pragma once

namespace povc::trace {

inline constexpr int kMaxPolynomialDegree = 35;  // POV-Ray's poly takes orders up to 35

// The distinct real roots of c[0] x^n + c[1] x^(n-1) + ... + c[n] with lo < x < hi, ascending,
// into roots[] (room for n); returns how many. Leading coefficients that are zero (or tiny
// beside the rest) lower the degree.
int real_roots(const double* c, int n, double lo, double hi, double* roots);

}  // namespace povc::trace
