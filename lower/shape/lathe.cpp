// lathe { [linear_spline | quadratic_spline | cubic_spline | bezier_spline] n, <r, y>... [sturm] }
// and sor { n, <r, y>... [open] [sturm] }, as POV-Ray 3.7 reads them.
#include "trace/shape/lathe.h"

#include <fmt/format.h>

#include <cmath>
#include <utility>

#include "grammar/keywords.h"
#include "lower/shape/shape_syntax.h"
#include "trace/shape/sor.h"

namespace povc::lower {
namespace {

using grammar::kw;
using trace::SplineKind;

std::vector<trace::Vec2> read_points(ShapeReader& r, const char* shape, int least) {
  const Tok count_tok = r.peek();
  const int n = r.count({"the number of points of the {}", shape}, 0, 1 << 20);
  std::vector<trace::Vec2> points;
  points.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    points.push_back(r.uv(fmt::format("point {} of the {} (a 2-D vector <radius, height>)", i + 1, shape)));
  if (n < least && !r.standin())
    r.reject(count_tok.range, fmt::format("a {} must have at least {} points, not {}", shape, least, n));
  return points;
}

ir::ModelRef read_lathe(ShapeReader& r) {
  trace::LatheForm f;
  for (bool more = true; more;) {
    switch (r.peek().id * r.peek().is(ast::TokenKind::Keyword)) {
      case kw("linear_spline"): f.spline = SplineKind::Linear; break;
      case kw("quadratic_spline"): f.spline = SplineKind::Quadratic; break;
      case kw("cubic_spline"): f.spline = SplineKind::Cubic; break;
      case kw("bezier_spline"): f.spline = SplineKind::Bezier; break;
      default: more = false; continue;
    }
    r.in().skip();
  }
  static constexpr int kLeast[] = {2, 3, 4, 4};  // POV-Ray's least counts per spline kind
  static constexpr const char* kName[] = {"linear", "quadratic", "cubic", "bezier"};
  const Tok count_tok = r.peek();
  f.points = read_points(r, "lathe", 0);
  if (r.standin()) return trace::make_lathe({});
  const int n = static_cast<int>(f.points.size());
  const int kind = static_cast<int>(f.spline);
  if (n < kLeast[kind])
    r.reject(count_tok.range, fmt::format("a lathe with {} splines must have at least {} points, not {}",
                                          kName[kind], kLeast[kind], n));
  else if (f.spline == SplineKind::Bezier && n % 4 != 0)
    r.reject(count_tok.range,
             fmt::format("a lathe with bezier splines must have four points per segment, not {} points", n));
  if (r.rejected()) return nullptr;
  return trace::make_lathe(std::move(f));
}

constexpr std::string_view kSturm[] = {"sturm"};
constexpr std::string_view kOpenSturm[] = {"open", "sturm"};

ir::ModelRef modify_lathe(ShapeReader& r, const ir::ShapeModel& lathe) {
  r.in().skip();  // `sturm`
  trace::LatheForm f = trace::lathe_form(lathe);
  f.sturm = true;
  return trace::make_lathe(std::move(f));
}

ir::ModelRef read_sor(ShapeReader& r) {
  trace::SorForm f;
  const Tok first = r.peek();
  f.points = read_points(r, "surface of revolution", 4);
  if (r.standin()) return trace::make_sor({});
  if (r.rejected()) return nullptr;
  // POV-Ray's "incorrect point": a negative radius, or inner heights that do not rise.
  const size_t n = f.points.size();
  for (size_t i = 0; i < n; ++i) {
    if (f.points[i].x < 0) {
      r.reject(first.range,
               fmt::format("point {} of this sor has a negative radius ({})", i + 1, f.points[i].x));
      return nullptr;
    }
  }
  for (size_t i = 1; i + 2 < n; ++i) {
    if (!(f.points[i + 1].y > f.points[i].y)) {
      r.reject(first.range,
               fmt::format("the heights of a sor's points must rise from the second to the one before "
                           "the last, but point {} is at {} and point {} at {}",
                           i + 1, f.points[i].y, i + 2, f.points[i + 1].y));
      return nullptr;
    }
  }
  for (size_t i = 0; i + 3 < n; ++i) {
    if (std::abs(f.points[i + 2].y - f.points[i].y) < 1e-10 ||
        std::abs(f.points[i + 3].y - f.points[i + 1].y) < 1e-10) {
      r.reject(first.range, fmt::format("points {} and {} of this sor are at the same height", i + 1, i + 3));
      return nullptr;
    }
  }
  return trace::make_sor(std::move(f));
}

ir::ModelRef modify_sor(ShapeReader& r, const ir::ShapeModel& sor) {
  const Tok word = r.peek();
  r.in().skip();
  trace::SorForm f = trace::sor_form(sor);
  (word.text == "open" ? f.open : f.sturm) = true;
  return trace::make_sor(std::move(f));
}

}  // namespace

extern const ShapeSyntax kLatheSyntax{grammar::kw("lathe"),
                                      "a lathe has a point count and its <radius, height> points: lathe { "
                                      "linear_spline 3, <0, 0>, <1, 0.5>, <0, 1> }",
                                      read_lathe, kSturm, modify_lathe};

extern const ShapeSyntax kSorSyntax{grammar::kw("sor"),
                                    "a sor has a point count and at least four <radius, height> points: sor "
                                    "{ 4, <0, 0>, <1, 0>, <0.5, 1>, <0, 2> }",
                                    read_sor, kOpenSturm, modify_sor};

}  // namespace povc::lower
