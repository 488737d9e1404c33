// polygon { N, P1, ..., PN }, as POV-Ray 3.7 reads it: at least 3 points (2-D ones lie in z = 0),
// a point within 1e-10 of its sub-polygon's first made equal to it, and a polygon whose last
// point does not close it closed with a warning. Points off one plane, or on one line, leave
// the polygon out with a warning, as POV-Ray ignores it.
#include "trace/shape/polygon.h"

#include <fmt/format.h>

#include <cmath>

#include "grammar/keywords.h"
#include "lower/shape/shape_syntax.h"

namespace povc::lower {
namespace {

bool near(const Vec3& a, const Vec3& b) {
  return std::abs(a.x - b.x) < 1e-10 && std::abs(a.y - b.y) < 1e-10 && std::abs(a.z - b.z) < 1e-10;
}

ir::ModelRef read_polygon(ShapeReader& r) {
  const int n = r.count("the number of points of the polygon (a whole number)", 3, 1 << 24);
  std::vector<Vec3> points;
  points.reserve(static_cast<size_t>(n) + 1);
  for (int k = 0; k < n; ++k) {
    // 2-D points <u, v> lie in z = 0, as POV-Ray reads them (no warning: they are the usual form).
    const Tok at = r.peek();
    const Value v = r.in().read_numeric("a point of the polygon (a vector)");
    if (v.kind == NumKind::Colour || v.size > 3)
      r.in().fail({at.range.file, at.range.begin, r.in().last_range().end},
                  "expected a point of the polygon (a 2-D or 3-D vector)");
    points.push_back(v.size == 1 ? Vec3(v.c[0]) : Vec3(v.c[0], v.c[1], v.size > 2 ? v.c[2] : 0.0));
    if (!std::isfinite(points.back().x + points.back().y + points.back().z))
      r.in().fail(at.range, "a point of the polygon is not finite");
    r.in().accept_punct(',');
  }
  if (r.standin()) return nullptr;
  // POV-Ray's Parse_Polygon: each sub-polygon ends at the point equal to its first.
  Vec3 first = points[0], last = points[0];
  for (size_t i = 1; i < points.size(); ++i) {
    last = points[i];
    if (near(first, last)) {
      points[i] = first;
      if (++i < points.size()) first = points[i];
    }
  }
  if (!near(first, last)) {
    points.push_back(first);
    r.in().warning(r.keyword().range, "this polygon is not closed: POV-Ray closes it, and so does povc");
  }
  ir::ModelRef model = trace::make_polygon(points);
  if (!model)
    r.in().warning(r.keyword().range,
                   "the points of this polygon are on one line or off one plane: POV-Ray ignores it, and so does povc");
  return model;
}

}  // namespace

extern const ShapeSyntax kPolygonSyntax{
    grammar::kw("polygon"), "a polygon lists its points: polygon { 4, <0, 0>, <1, 0>, <0, 1>, <0, 0> }",
    read_polygon};

}  // namespace povc::lower
