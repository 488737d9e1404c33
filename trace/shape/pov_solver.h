// POV-Ray 3.7's own root finder for the polynomial shapes (poly, cubic, quartic): the closed
// forms for degrees 2 to 4 (the cubic by trigonometry, the quartic by Vieta's resolvent) unless
// `sturm` is asked for or the quartic's coefficients span more than 12 orders of magnitude, and
// Sturm sequences with regula falsi above. Its pictures, including the noise of the closed-form
// quartic, are what povc must reproduce, so it is followed step by step (povc's own solver,
// trace/shape/polynomial.h, finds every root but not always POV-Ray's).
#pragma once

namespace povc::trace {

inline constexpr int kMaxPovSolverOrder = 35;

// The real roots of c[0] x^n + ... + c[n] (n <= 35), in no particular order, into roots[] (room
// for n); returns how many. Roots found by the Sturm solver lie in [0, 1e7]. When `epsilon` > 0 a
// root closer to 0 than about epsilon is dropped (POV-Ray's cure for surface acne): for degrees 3
// and 4 only, as in POV-Ray.
int pov_solve_polynomial(int n, const double* c, double* roots, bool sturm, double epsilon);

}  // namespace povc::trace
