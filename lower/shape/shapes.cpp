// The list of shapes described in one place: adding a shape adds its line here.
#include <fmt/format.h>

#include "lower/shape/shape_syntax.h"

namespace povc::lower {

extern const ShapeSyntax kDiscSyntax;
extern const ShapeSyntax kTextSyntax;
extern const ShapeSyntax kTorusSyntax;

namespace {
constexpr const ShapeSyntax* kShapes[] = {&kDiscSyntax, &kTextSyntax, &kTorusSyntax};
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

Diagnostic& ShapeReader::reject(SourceRange where, std::string message) {
  rejected_ = true;
  return in_.error(where, std::move(message));
}

}  // namespace povc::lower
