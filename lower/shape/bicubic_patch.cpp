// bicubic_patch { type 0|1 [u_steps U] [v_steps V] [flatness F] [accuracy A] P1, ..., P16
// modifiers }, as POV-Ray 3.7 reads it: the type is required, the settings in any order before
// the 16 control points (row by row in u, each row's four in v).
#include "trace/shape/bicubic_patch.h"

#include <fmt/format.h>

#include "grammar/keywords.h"
#include "lower/shape/shape_syntax.h"

namespace povc::lower {
namespace {

using grammar::kw;

ir::ModelRef read_bicubic_patch(ShapeReader& r) {
  Interpreter& in = r.in();
  trace::BicubicPatchParams p;
  bool typed = false;
  for (;;) {
    const Tok t = in.peek();
    if (t.is_kw(kw("type"))) {
      in.skip();
      const Tok at = r.peek();
      const double type = r.flt("the patch type (0 or 1)");
      if (type != 0 && type != 1 && !r.standin())
        r.reject(at.range, fmt::format("a bicubic_patch's type is 0 or 1, not {}", type));
      p.type = type == 1 ? 1 : 0;
      typed = true;
    } else if (t.is_kw(kw("u_steps")) || t.is_kw(kw("v_steps"))) {
      in.skip();
      const int steps = r.count({"the {} (a whole number)", t.text}, 0, 16);
      (t.is_kw(kw("u_steps")) ? p.u_steps : p.v_steps) = steps;
    } else if (t.is_kw(kw("flatness"))) {
      in.skip();
      const Tok at = r.peek();
      p.flatness = r.flt("the flatness (a float from 0 to 1)");
      if (!(p.flatness >= 0) && !r.standin()) r.reject(at.range, "the flatness must not be negative");
    } else if (t.is_kw(kw("accuracy"))) {
      in.skip();
      r.flt("the accuracy (a float)");  // POV-Ray reads it and uses it nowhere
    } else if (t.is_kw(kw("uv_vectors"))) {
      in.skip();
      for (int k = 0; k < 4; ++k) r.uv("a corner's uv vector (a 2-D vector)");
    } else {
      break;
    }
  }
  if (!typed && !r.standin())
    in.fail_expected("expected 'type 0' or 'type 1' first in the bicubic_patch",
                     "a bicubic_patch names its type, then its 16 control points: bicubic_patch { type 1 <0,0,0>, ... }");
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      p.points[static_cast<size_t>(i)][static_cast<size_t>(j)] =
          r.vec({"control point {} of the bicubic_patch (a vector)", std::to_string(4 * i + j + 1)});
  if (r.rejected()) return nullptr;
  return trace::make_bicubic_patch(p);
}

}  // namespace

extern const ShapeSyntax kBicubicPatchSyntax{
    kw("bicubic_patch"),
    "a bicubic_patch has a type and 16 control points: bicubic_patch { type 1 u_steps 3 v_steps 3 <0,0,0>, ... }",
    read_bicubic_patch};

}  // namespace povc::lower
