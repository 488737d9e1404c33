// julia_fractal { <4-D parameter> [quaternion|hypercomplex] [sqr|cube] [max_iteration N]
// [precision P] [slice <4-D normal>, DISTANCE] modifiers }, as POV-Ray 3.7 reads it: the items
// in any order, the last of each kind counting (defaults: quaternion sqr, 20 iterations,
// precision 20, the slice <0, 0, 0, 1>, 0). The other maps (reciprocal, exp, sin, pwr, ...) are
// a missing feature with hypercomplex and POV-Ray's error with quaternion.
#include "trace/shape/julia_fractal.h"

#include <fmt/format.h>

#include <cmath>

#include "grammar/keywords.h"
#include "lower/shape/shape_syntax.h"

namespace povc::lower {
namespace {

using grammar::kw;

constexpr const char* kHelp =
    "a julia_fractal has a 4-D parameter: julia_fractal { <-0.083, 0, -0.83, -0.025> quaternion sqr "
    "max_iteration 8 precision 15 }";

// The maps POV-Ray's hypercomplex julia_fractal also takes, which povc does not trace yet.
constexpr std::string_view kOtherMaps[] = {"reciprocal", "exp",  "ln",   "sin",  "asin", "cos",   "acos",
                                           "tan",        "atan", "sinh", "asinh", "cosh", "acosh", "tanh",
                                           "atanh"};

// A 4-D vector; a float stands for all four components and a shorter vector is padded with 0.
std::array<double, 4> read_vector4(ShapeReader& r, What what) {
  Interpreter& in = r.in();
  if (in.at_punct('}')) in.fail_expected(fmt::format("expected {}", what.str()), kHelp);
  const Tok first = in.peek();
  const Value v = in.read_numeric(what);
  const SourceRange where{first.range.file, first.range.begin, in.last_range().end};
  if (v.kind == NumKind::Colour) in.fail(where, fmt::format("expected {} but this is a colour", what.str()));
  if (v.size > 4)
    in.fail(where, fmt::format("expected {}, a 4-D vector, but this one has {} components", what.str(), v.size));
  std::array<double, 4> out{};
  for (int k = 0; k < 4; ++k) out[static_cast<size_t>(k)] = v.size == 1 ? v.c[0] : (k < v.size ? v.c[static_cast<size_t>(k)] : 0.0);
  for (double c : out)
    if (!std::isfinite(c)) in.fail(where, fmt::format("{} is not finite", what.str()));
  in.accept_punct(',');
  return out;
}

bool is_other_map(const Tok& t) {
  for (std::string_view w : kOtherMaps)
    if (t.text == w) return true;
  return false;
}

ir::ModelRef read_julia_fractal(ShapeReader& r) {
  Interpreter& in = r.in();
  trace::JuliaFractalParams p;
  p.c = read_vector4(r, "the julia parameter of the julia_fractal (a 4-D vector)");
  Tok other_map{};  // the last map word that is none of sqr and cube
  bool other = false;
  for (;;) {
    const Tok t = in.peek();
    if (t.is_kw(kw("quaternion"))) {
      in.skip();
      p.algebra = trace::JuliaAlgebra::Quaternion;
    } else if (t.is_kw(kw("hypercomplex"))) {
      in.skip();
      p.algebra = trace::JuliaAlgebra::Hypercomplex;
    } else if (t.is_kw(kw("sqr"))) {
      in.skip();
      p.function = trace::JuliaFunction::Sqr;
      other = false;
    } else if (t.is_kw(kw("cube"))) {
      in.skip();
      p.function = trace::JuliaFunction::Cube;
      other = false;
    } else if (t.is_kw(kw("max_iteration"))) {
      in.skip();
      // POV-Ray takes the floor and makes anything below 1 one iteration.
      const double n = std::floor(r.flt("the max_iteration (a whole number)"));
      p.max_iteration = n < 1 ? 1 : n > 1e6 ? 1000000 : static_cast<int>(n);
    } else if (t.is_kw(kw("precision"))) {
      in.skip();
      p.precision = std::max(1.0, r.flt("the precision (a float)"));  // POV-Ray raises it to 1
    } else if (t.is_kw(kw("slice"))) {
      in.skip();
      const Tok st = r.peek();
      std::array<double, 4> s = read_vector4(r, "the slice's 4-D normal (a 4-D vector)");
      p.slice_distance = r.flt("the slice's distance (a float)");
      const double n2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + s[3] * s[3];
      if (!r.standin()) {
        if (std::fabs(n2) < 1e-10) r.reject(st.range, "the slice's normal must not be zero");
        else if (std::fabs(s[3]) < 1e-10) r.reject(st.range, "the slice's normal must have a t (4th) component");
      }
      if (n2 > 0)
        for (double& c : s) c /= std::sqrt(n2);
      p.slice = s;
    } else if (is_other_map(t)) {
      other_map = t;
      other = true;
      in.skip();
    } else if (t.is_kw(kw("pwr"))) {
      other_map = t;
      other = true;
      in.skip();
      const Tok open = in.peek();
      if (in.accept_punct('(')) {
        r.flt("the real exponent of pwr (a float)");
        r.flt("the imaginary exponent of pwr (a float)");
        in.expect_closing(')', open, "expected ')' to close pwr");
      }
    } else {
      break;
    }
  }
  const bool quaternion = p.algebra == trace::JuliaAlgebra::Quaternion;
  if (other && quaternion)
    r.reject(other_map.range, fmt::format("a quaternion julia_fractal takes only sqr and cube, not {} "
                                           "(hypercomplex takes the other maps)", other_map.text));
  else if (other)
    r.unsupported(fmt::format("the hypercomplex julia_fractal map '{}' (povc traces sqr and cube)", other_map.text),
                  other_map.range);
  if (r.rejected() || r.standin()) return nullptr;
  return trace::make_julia_fractal(p);
}

}  // namespace

extern const ShapeSyntax kJuliaFractalSyntax{grammar::kw("julia_fractal"), kHelp, read_julia_fractal};

}  // namespace povc::lower
