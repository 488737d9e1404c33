// prism { [linear_spline | quadratic_spline | cubic_spline | bezier_spline]
//         [linear_sweep | conic_sweep] height1, height2, n, <u, v> ... [open] [sturm] },
// as POV-Ray 3.7 reads it.
#include "trace/shape/prism.h"

#include <fmt/format.h>

#include <utility>

#include "grammar/keywords.h"
#include "lower/shape/shape_syntax.h"

namespace povc::lower {
namespace {

using grammar::kw;
using trace::PrismForm;
using trace::SplineKind;
using trace::SweepKind;

// The kinds before the heights, in any order; the last of each counts.
void read_kinds(ShapeReader& r, PrismForm& f) {
  for (;;) {
    const Tok t = r.peek();
    if (!t.is(ast::TokenKind::Keyword)) return;
    switch (t.id) {
      case kw("linear_spline"): f.spline = SplineKind::Linear; break;
      case kw("quadratic_spline"): f.spline = SplineKind::Quadratic; break;
      case kw("cubic_spline"): f.spline = SplineKind::Cubic; break;
      case kw("bezier_spline"): f.spline = SplineKind::Bezier; break;
      case kw("linear_sweep"): f.sweep = SweepKind::Linear; break;
      case kw("conic_sweep"): f.sweep = SweepKind::Conic; break;
      default: return;
    }
    r.in().skip();
  }
}

// POV-Ray's least number of points for each spline kind.
bool too_few(const PrismForm& f, const Tok& count_tok, ShapeReader& r) {
  const size_t n = f.points.size();
  switch (f.spline) {
    case SplineKind::Linear:
      if (n >= 3) return false;
      r.reject(count_tok.range, "a prism with linear splines must have at least three points");
      return true;
    case SplineKind::Quadratic:
      if (n >= 5) return false;
      r.reject(count_tok.range, "a prism with quadratic splines must have at least five points");
      return true;
    case SplineKind::Cubic:
      if (n >= 6) return false;
      r.reject(count_tok.range, "a prism with cubic splines must have at least six points");
      return true;
    case SplineKind::Bezier:
      if (n % 4 == 0) return false;
      r.reject(
          count_tok.range,
          fmt::format("a prism with bezier splines must have four points per segment, not {} points", n));
      return true;
  }
  return false;
}

ir::ModelRef read_prism(ShapeReader& r) {
  PrismForm f;
  read_kinds(r, f);
  f.height1 = r.flt("the first height of the prism (a float)");
  f.height2 = r.flt("the second height of the prism (a float)");
  if (f.height1 > f.height2) std::swap(f.height1, f.height2);
  const Tok count_tok = r.peek();
  const int n = r.count("the number of points of the prism", 0, 1 << 20);
  f.points.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    f.points.push_back(r.uv({"point {} of the prism (a 2-D vector <x, z>)", std::to_string(i + 1)}));
  if (r.standin()) return trace::make_prism(PrismForm{});
  if (too_few(f, count_tok, r)) return nullptr;
  if (!trace::prism_points_complete(f)) {
    r.reject(
        r.keyword().range,
        "this prism's last sub-curve is not closed: a quadratic or cubic sub-curve ends where its second "
        "point is repeated (and a cubic one then has one more control point)");
    return nullptr;
  }
  if (f.spline == SplineKind::Linear) {
    const size_t start = trace::open_linear_start(f.points);
    if (start < f.points.size()) {
      r.in().warning(r.keyword().range,
                     "this linear prism's last sub-curve is not closed; it is closed, as POV-Ray does");
      f.points.push_back(f.points[start]);
    }
  }
  return trace::make_prism(std::move(f));
}

constexpr std::string_view kPrismModifiers[] = {"open", "sturm"};

// The same prism, open or marked `sturm`: rebuilt from its listing's form.
ir::ModelRef modify_prism(ShapeReader& r, const ir::ShapeModel& prism) {
  const Tok word = r.peek();
  r.in().skip();
  PrismForm f = trace::prism_form(prism);
  if (word.text == "open") {
    f.open = true;
  } else {
    f.sturm = true;
  }
  return trace::make_prism(std::move(f));
}

}  // namespace

extern const ShapeSyntax kPrismSyntax{grammar::kw("prism"),
                                      "a prism has two heights, a point count and the points: prism { "
                                      "linear_spline 0, 1, 4, <0, 0>, <1, 0>, <0, 1>, "
                                      "<0, 0> }",
                                      read_prism, kPrismModifiers, modify_prism};

}  // namespace povc::lower
