// torus { major_radius, minor_radius [sturm] }, as POV-Ray 3.7 reads it.
#include "trace/shape/torus.h"

#include <fmt/format.h>

#include "grammar/keywords.h"
#include "lower/shape/shape_syntax.h"

namespace povc::lower {
namespace {

ir::ModelRef read_torus(ShapeReader& r) {
  const Tok major_tok = r.peek();
  const double major = r.flt("the major radius of the torus (a float)");
  const Tok minor_tok = r.peek();
  const double minor = r.flt("the minor radius of the torus (a float)");
  if (r.standin()) return trace::make_torus(1, 0.25, false);
  if (!(minor > 0))
    r.reject(minor_tok.range, fmt::format("the minor radius of a torus must be positive, not {}", minor));
  if (major < 0)
    r.reject(major_tok.range, fmt::format("the major radius of a torus must not be negative, not {}", major));
  if (r.rejected()) return nullptr;
  return trace::make_torus(major, minor, false);
}

constexpr std::string_view kTorusModifiers[] = {"sturm"};

ir::ModelRef modify_torus(ShapeReader& r, const ir::ShapeModel& torus) {
  r.in().skip();  // `sturm`: the roots are always isolated by Sturm sequences; kept for listings
  const std::vector<double> v = torus.values();
  return trace::make_torus(v[0], v[1], true);
}

}  // namespace

extern const ShapeSyntax kTorusSyntax{grammar::kw("torus"),
                                      "a torus has a major and a minor radius: torus { 1, 0.25 }", read_torus,
                                      kTorusModifiers, modify_torus};

}  // namespace povc::lower
