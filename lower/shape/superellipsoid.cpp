// superellipsoid { <e, n> }, as POV-Ray 3.7 reads it: a two-component vector (a float stands
// for both).
#include "trace/shape/superellipsoid.h"

#include <fmt/format.h>

#include <cmath>

#include "grammar/keywords.h"
#include "lower/shape/shape_syntax.h"

namespace povc::lower {
namespace {

ir::ModelRef read_superellipsoid(ShapeReader& r) {
  Interpreter& in = r.in();
  const Tok at = r.peek();
  if (in.at_punct('}'))
    in.fail_expected("expected the exponents of the superellipsoid (a vector <e, n>)",
                     "a superellipsoid has two exponents: superellipsoid { <0.5, 1> }");
  const Value v = in.read_numeric("the exponents of the superellipsoid (a vector <e, n>)");
  const SourceRange where{at.range.file, at.range.begin, in.last_range().end};
  in.accept_punct(',');
  if (v.kind == NumKind::Colour || (v.kind == NumKind::Vector && v.size != 2))
    in.fail(where,
            fmt::format("the exponents of a superellipsoid are a vector of two, <e, n>, not of {}", v.size),
            "write superellipsoid { <0.5, 1> }");
  const double e = v.c[0], n = v.kind == NumKind::Float ? v.c[0] : v.c[1];
  if (r.standin()) return trace::make_superellipsoid(1, 1);
  if (!std::isfinite(e) || !std::isfinite(n)) {
    r.reject(where, "the exponents of a superellipsoid must be finite numbers");
    return nullptr;
  }
  if (!(e > 0) || !(n > 0))
    in.warning(where, fmt::format("a superellipsoid's exponents should be above 0 (here <{}, {}>): POV-Ray "
                                  "accepts them, but the shape degenerates",
                                  e, n));
  return trace::make_superellipsoid(e, n);
}

}  // namespace

extern const ShapeSyntax kSuperellipsoidSyntax{
    grammar::kw("superellipsoid"),
    "a superellipsoid has two exponents, east-west and north-south: superellipsoid { <0.5, 1> }",
    read_superellipsoid};

}  // namespace povc::lower
