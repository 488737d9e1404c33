// poly { ORDER, <c...> [sturm] }, cubic { <20 coefficients> [sturm] } and
// quartic { <35 coefficients> [sturm] }, as POV-Ray 3.7 reads them: one polynomial surface.
#include "trace/shape/poly.h"

#include <fmt/format.h>

#include <cmath>

#include "grammar/keywords.h"
#include "lower/shape/shape_syntax.h"

namespace povc::lower {
namespace {

// `<c0, c1, ...>` with exactly poly_term_count(order) floats (commas optional, as in POV-Ray).
// With `order` 0 (an order already rejected) the list is read and nothing made.
ir::ModelRef read_coefficients(ShapeReader& r, std::string_view keyword, int order) {
  const int expected = order ? trace::poly_term_count(order) : 0;
  Interpreter& in = r.in();
  const Tok open =
      in.expect_punct('<', {"expected '<' to start the coefficients of the {}", keyword},
                      expected ? fmt::format("write {} coefficients: <c1, c2, ...>", expected) : "");
  std::vector<double> c;
  const std::string what = fmt::format("a coefficient of the {} (a float)", keyword);
  while (!in.at_punct('>')) {
    if (in.peek().is_end() || in.at_punct('}'))
      in.expect_closing('>', open, "expected '>' to end the coefficients");
    const double v = in.read_float(what);
    if (!std::isfinite(v)) in.fail(in.last_range(), fmt::format("{} is not a finite number", what));
    c.push_back(v);
    in.accept_punct(',');
  }
  const Tok close = in.next();
  in.accept_punct(',');
  if (order == 0) return nullptr;
  if (r.standin()) return trace::make_poly(keyword, order, std::vector<double>(expected, 0.0), false);
  if (static_cast<int>(c.size()) != expected) {
    r.reject({open.range.file, open.range.begin, close.range.end},
             fmt::format("a {} of order {} has {} coefficients, not {}", keyword, order, expected, c.size()));
    return nullptr;
  }
  bool any = false;
  for (double v : c) any |= v != 0.0;
  if (!any)
    in.warning(open.range, fmt::format("every coefficient of this {} is 0: it has no surface", keyword));
  return trace::make_poly(keyword, order, std::move(c), false);
}

ir::ModelRef read_poly(ShapeReader& r) {
  const Tok order_tok = r.peek();
  const double order = r.flt("the order of the poly (an integer from 2 to 35)");
  if (!(order >= trace::kMinPolyOrder && order < trace::kMaxPolyOrder + 1) && !r.standin()) {
    r.reject(order_tok.range, fmt::format("the order of a poly must be from {} to {}, not {}",
                                          trace::kMinPolyOrder, trace::kMaxPolyOrder, order));
    return read_coefficients(r, "poly", 0);
  }
  // POV-Ray takes the integer part.
  const int n = r.standin() ? 2 : static_cast<int>(order);
  if (n != order && !r.standin())
    r.in().warning(order_tok.range,
                   fmt::format("the order {} of this poly is taken as {}, as POV-Ray does", order, n));
  return read_coefficients(r, "poly", n);
}

ir::ModelRef read_cubic(ShapeReader& r) { return read_coefficients(r, "cubic", 3); }
ir::ModelRef read_quartic(ShapeReader& r) { return read_coefficients(r, "quartic", 4); }

constexpr std::string_view kPolyModifiers[] = {"sturm"};

// `sturm`: POV-Ray's Sturm-sequence solver instead of its closed forms (orders 3 and 4).
ir::ModelRef modify_poly(ShapeReader& r, const ir::ShapeModel& poly) {
  r.in().skip();
  const std::vector<double> c = poly.values();
  int order = 2;
  while (trace::poly_term_count(order) < static_cast<int>(c.size())) ++order;
  return trace::make_poly(poly.keyword(), order, c, true);
}

}  // namespace

extern const ShapeSyntax kPolySyntax{
    grammar::kw("poly"),
    "a poly has an order and its coefficients: poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, -1> } (a sphere)",
    read_poly, kPolyModifiers, modify_poly};
extern const ShapeSyntax kCubicSyntax{grammar::kw("cubic"),
                                      "a cubic has 20 coefficients: cubic { <c1, ..., c20> }", read_cubic,
                                      kPolyModifiers, modify_poly};
extern const ShapeSyntax kQuarticSyntax{grammar::kw("quartic"),
                                        "a quartic has 35 coefficients: quartic { <c1, ..., c35> }",
                                        read_quartic, kPolyModifiers, modify_poly};

}  // namespace povc::lower
