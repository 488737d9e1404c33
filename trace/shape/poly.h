// poly { ORDER, <c...> }, cubic { <20> }, quartic { <35> }: the surface where the polynomial in
// x, y, z is 0, inside where it is below POV-Ray's 1e-4. The coefficients are in POV-Ray's term
// order: x's power from ORDER down to 0, then y's from what is left down to 0, then z's likewise
// (x^2, xy, xz, x, y^2, yz, y, z^2, z, 1 for order 2).
#pragma once

#include <string_view>
#include <vector>

#include "trace/ir.h"

namespace povc::trace {

inline constexpr int kMinPolyOrder = 2;
inline constexpr int kMaxPolyOrder = 35;  // POV-Ray's MAX_ORDER

// How many coefficients a polynomial of this order has: (n + 1)(n + 2)(n + 3) / 6.
constexpr int poly_term_count(int order) { return (order + 1) * (order + 2) * (order + 3) / 6; }

// `keyword` is "poly", "cubic" or "quartic" (how it is written back); coeffs has
// poly_term_count(order) values.
ir::ModelRef make_poly(std::string_view keyword, int order, std::vector<double> coeffs, bool sturm);

}  // namespace povc::trace
