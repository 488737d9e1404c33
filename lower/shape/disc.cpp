// disc { <center>, <normal>, radius [, hole_radius] }, as POV-Ray 3.7 reads it.
#include "trace/shape/disc.h"

#include <fmt/format.h>

#include <cmath>

#include "grammar/keywords.h"
#include "lower/shape/shape_syntax.h"

namespace povc::lower {
namespace {

ir::ModelRef read_disc(ShapeReader& r) {
  const Vec3 center = r.vec("the center of the disc (a vector)");
  const Tok n_tok = r.peek();
  const Vec3 normal = r.vec("the normal of the disc (a vector)");
  const Tok r_tok = r.peek();
  const double radius = r.flt("the radius of the disc (a float)");
  double hole = 0;
  const Tok h_tok = r.peek();
  if (r.in().starts_expression(h_tok)) hole = r.flt("the hole radius of the disc (a float)");
  if (r.standin()) return trace::make_disc(center, Vec3(0, 1, 0), 1, 0);
  if (normal == Vec3(0.0)) r.reject(n_tok.range, "the normal of a disc must not be zero");
  if (r.rejected()) return nullptr;
  // POV-Ray keeps the squares of the radii: a negative radius is its magnitude.
  if (radius < 0 || hole < 0)
    r.in().warning(radius < 0 ? r_tok.range : h_tok.range,
                   "a negative radius of a disc is taken as its magnitude, as POV-Ray does");
  if (radius == 0 || std::abs(hole) >= std::abs(radius))
    r.in().warning(r.keyword().range, "this disc has no area (its radius is 0 or not above its hole's)");
  return trace::make_disc(center, glm::normalize(normal), std::abs(radius), std::abs(hole));
}

}  // namespace

extern const ShapeSyntax kDiscSyntax{
    grammar::kw("disc"),
    "a disc has a center, a normal and a radius: disc { <0, 0, 0>, <0, 1, 0>, 2 [, hole_radius] }",
    read_disc};

}  // namespace povc::lower
