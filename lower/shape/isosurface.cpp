// isosurface { function { ... } [contained_by { box { A, B } | sphere { C, R } }] [threshold T]
// [accuracy A] [max_gradient G] [max_trace N | all_intersections] [open] modifiers }, as POV-Ray
// 3.7 reads it: the function first, then its items in any order (defaults: a box from -1 to 1,
// threshold 0, accuracy 0.001, max_gradient 1.1, max_trace 1).
#include "trace/shape/isosurface.h"

#include <fmt/format.h>

#include <cmath>

#include "grammar/keywords.h"
#include "lower/shape/shape_syntax.h"

namespace povc::lower {
namespace {

using grammar::kw;

constexpr const char* kContainerHelp =
    "contained_by takes a box or a sphere: contained_by { box { <-1, -1, -1>, <1, 1, 1> } }";

// contained_by { box { A, B } | sphere { C, R } }, after its keyword.
void read_container(ShapeReader& r, trace::IsosurfaceParams& p) {
  Interpreter& in = r.in();
  const Tok open = in.open_block("contained_by");
  const Tok shape = in.next();
  if (!shape.is_kw(kw("box")) && !shape.is_kw(kw("sphere")))
    in.fail(shape.range, fmt::format("expected a box or a sphere in contained_by but found {}", in.describe(shape)),
            kContainerHelp);
  const Tok inner = in.open_block(shape.text);
  if (shape.is_kw(kw("box"))) {
    const Vec3 a = r.vec("the first corner of the container (a vector)");
    const Vec3 b = r.vec("the second corner of the container (a vector)");
    p.sphere = false;
    p.lo = glm::min(a, b);
    p.hi = glm::max(a, b);
  } else {
    p.sphere = true;
    p.center = r.vec("the center of the container (a vector)");
    const Tok rt = r.peek();
    p.radius = r.flt("the radius of the container (a float)");
    if (!(p.radius > 0) && !r.standin()) r.reject(rt.range, "the container's radius must be positive");
  }
  in.expect_closing('}', inner, fmt::format("expected '}}' to close the {}", shape.text));
  in.expect_closing('}', open, "expected '}' to close contained_by");
}

ir::ModelRef read_isosurface(ShapeReader& r) {
  Interpreter& in = r.in();
  trace::IsosurfaceParams p;
  const Tok fn = in.peek();
  if (!fn.is_kw(kw("function")))
    in.fail_expected("expected 'function { ... }' first in the isosurface",
                     "an isosurface begins with its function: isosurface { function { x * x + y * y + z * z - 1 } }");
  in.skip();
  std::optional<Unsupported> lacking;
  p.function = in.read_function(fn, lacking);
  if (lacking) {
    // The object is left out; its items are still read, a stand-in function in its place.
    r.unsupported(lacking->feature, lacking->where);
    p.function = std::make_shared<const ir::Function>();
  }
  if (p.function->params.size() > 3)
    r.reject(fn.range, fmt::format("an isosurface's function is given x, y and z: this one takes {} parameters",
                                   p.function->params.size()));
  if (p.function->kind == ir::FunctionKind::Pigment)
    r.reject(fn.range, "an isosurface's function gives a float: a pigment function gives a colour");
  for (;;) {
    const Tok t = in.peek();
    if (t.is_kw(kw("contained_by"))) {
      in.skip();
      read_container(r, p);
    } else if (t.is_kw(kw("threshold"))) {
      in.skip();
      p.threshold = r.flt("the threshold (a float)");
    } else if (t.is_kw(kw("accuracy"))) {
      in.skip();
      const Tok at = r.peek();
      p.accuracy = r.flt("the accuracy (a float)");
      if (!(p.accuracy > 0) && !r.standin()) r.reject(at.range, "the accuracy must be positive");
    } else if (t.is_kw(kw("max_gradient"))) {
      in.skip();
      const Tok at = r.peek();
      p.max_gradient = r.flt("the max_gradient (a float)");
      if (!(p.max_gradient > 0) && !r.standin()) r.reject(at.range, "the max_gradient must be positive");
    } else if (t.is_kw(kw("max_trace"))) {
      in.skip();
      p.max_trace = r.count("the max_trace (a whole number)", 1, 1 << 20);
      p.all_intersections = false;
    } else if (t.is_kw(kw("all_intersections"))) {
      in.skip();
      p.all_intersections = true;
    } else if (t.is_kw(kw("open"))) {
      in.skip();
      p.open = true;
    } else if (t.is_kw(kw("evaluate"))) {
      r.unsupported("'evaluate' in an isosurface", t.range);
      in.skip();
      for (int k = 0; k < 3; ++k) r.flt("a value of evaluate (a float)");
    } else {
      break;
    }
  }
  if (r.rejected()) return nullptr;
  return trace::make_isosurface(std::move(p));
}

}  // namespace

extern const ShapeSyntax kIsosurfaceSyntax{
    grammar::kw("isosurface"),
    "an isosurface is where a function is 0: isosurface { function { x * x + y * y + z * z - 1 } "
    "contained_by { box { -2, 2 } } }",
    read_isosurface};

}  // namespace povc::lower
