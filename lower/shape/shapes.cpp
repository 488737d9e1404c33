// The list of shapes described in one place: adding a shape adds its line here.
#include <fmt/format.h>

#include "lower/shape/shape_syntax.h"

namespace povc::lower {

extern const ShapeSyntax kBicubicPatchSyntax;
extern const ShapeSyntax kBlobSyntax;
extern const ShapeSyntax kCubicSyntax;
extern const ShapeSyntax kDiscSyntax;
extern const ShapeSyntax kHeightFieldSyntax;
extern const ShapeSyntax kIsosurfaceSyntax;
extern const ShapeSyntax kJuliaFractalSyntax;
extern const ShapeSyntax kLatheSyntax;
extern const ShapeSyntax kMeshSyntax;
extern const ShapeSyntax kMesh2Syntax;
extern const ShapeSyntax kPolySyntax;
extern const ShapeSyntax kPolygonSyntax;
extern const ShapeSyntax kPrismSyntax;
extern const ShapeSyntax kQuarticSyntax;
extern const ShapeSyntax kSorSyntax;
extern const ShapeSyntax kSuperellipsoidSyntax;
extern const ShapeSyntax kTextSyntax;
extern const ShapeSyntax kTorusSyntax;

namespace {
constexpr const ShapeSyntax* kShapes[] = {&kBicubicPatchSyntax, &kBlobSyntax,  &kCubicSyntax, &kDiscSyntax,    &kHeightFieldSyntax, &kIsosurfaceSyntax, &kJuliaFractalSyntax,
                                          &kLatheSyntax, &kMeshSyntax, &kMesh2Syntax, &kPolySyntax, &kPolygonSyntax,  &kPrismSyntax,   &kQuarticSyntax,
                                          &kSorSyntax,   &kSuperellipsoidSyntax, &kTextSyntax, &kTorusSyntax};
}  // namespace

const ShapeSyntax* find_shape_syntax(uint16_t keyword_id) {
  for (const ShapeSyntax* s : kShapes)
    if (s->keyword == keyword_id) return s;
  return nullptr;
}

std::span<const ShapeSyntax* const> all_shape_syntaxes() { return kShapes; }

Vec3 ShapeReader::vec(What what) {
  if (in_.at_punct('}')) in_.fail_expected(fmt::format("expected {}", what.str()), help_);
  const Vec3 v = in_.read_vector(what, help_);
  if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)))
    in_.fail(in_.last_range(), fmt::format("{} is not finite", what.str()));
  in_.accept_punct(',');
  return v;
}

double ShapeReader::flt(What what) {
  if (in_.at_punct('}')) in_.fail_expected(fmt::format("expected {}", what.str()), help_);
  const double v = in_.read_float(what, help_);
  if (!std::isfinite(v)) in_.fail(in_.last_range(), fmt::format("{} is not a finite number", what.str()));
  in_.accept_punct(',');
  return v;
}

glm::dvec2 ShapeReader::uv(What what) {
  if (in_.at_punct('}')) in_.fail_expected(fmt::format("expected {}", what.str()), help_);
  const Tok first = in_.peek();
  const Value v = in_.read_numeric(what);
  const SourceRange where{first.range.file, first.range.begin, in_.last_range().end};
  if (v.kind == NumKind::Colour) in_.fail(where, fmt::format("expected {} but this is a colour", what.str()));
  if (v.size > 2)
    in_.fail(where, fmt::format("expected {}, a 2-D vector <u, v>, but this one has {} components",
                                what.str(), v.size));
  const glm::dvec2 out = v.size == 1 ? glm::dvec2(v.c[0]) : glm::dvec2(v.c[0], v.c[1]);
  if (!(std::isfinite(out.x) && std::isfinite(out.y)))
    in_.fail(where, fmt::format("{} is not finite", what.str()));
  in_.accept_punct(',');
  return out;
}

int ShapeReader::count(What what, int lo, int hi) {
  const Tok t = in_.peek();
  const double v = flt(what);
  if (!(v >= lo && v <= hi))
    in_.fail(t.range, fmt::format("{} must be from {} to {}, not {}", what.str(), lo, hi, v));
  return static_cast<int>(v);
}

Diagnostic& ShapeReader::reject(SourceRange where, std::string message) {
  rejected_ = true;
  return in_.error(where, std::move(message));
}

}  // namespace povc::lower
