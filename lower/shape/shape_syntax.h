// The syntax of a shape described in one place: its keyword, how its parameters are read and
// the modifiers only it takes. Each shape's file (lower/shape/NAME.cpp) defines one
// ShapeSyntax; lower/shape/shapes.cpp lists them. The geometry is the shape's ir::ShapeModel
// (trace/shape/NAME.h). The eight shapes of the assignment are still read in lower/objects.cpp.
#pragma once

#include <cmath>
#include <span>
#include <string_view>

#include "lower/interp.h"
#include "trace/ir.h"

namespace povc::lower {

// What a shape's reader uses: the interpreter's reading, with a shape's own help line for its
// messages and the rule that a stand-in value (a feature povc lacks, read as 1) is not checked.
class ShapeReader {
 public:
  ShapeReader(Interpreter& in, const Tok& keyword, const char* help, std::optional<Unsupported>& unsupported)
      : in_(in), keyword_(keyword), help_(help), unsupported_(unsupported) {}

  // A parameter, then an optional comma; "expected WHAT" (with the shape's form) if it is missing.
  Vec3 vec(What what);
  double flt(What what);
  // A 2-D vector <u, v> (a float is <f, f>; a 3-D one is an error naming it).
  glm::dvec2 uv(What what);
  // A whole number (a point count) in [lo, hi].
  int count(What what, int lo, int hi);
  // A parameter's token, before it is read (for messages that point at it).
  Tok peek() { return in_.peek(); }
  Interpreter& in() { return in_; }
  const Tok& keyword() const { return keyword_; }
  // Whether a value read so far stood in for a feature povc lacks: checks on it would mislead.
  bool standin() const { return unsupported_.has_value() || in_.unsupported_pending(); }
  // An error at `where` that leaves the object out (the statement goes on); notes may be added.
  Diagnostic& reject(SourceRange where, std::string message);
  bool rejected() const { return rejected_; }
  // A feature povc lacks, written at `where`: the object is left out and the scene reported as
  // needing it (the first one counts).
  void unsupported(std::string feature, SourceRange where) {
    if (!unsupported_) unsupported_ = Unsupported{std::move(feature), where, {}};
  }

 private:
  Interpreter& in_;
  Tok keyword_;
  const char* help_;
  std::optional<Unsupported>& unsupported_;
  bool rejected_ = false;
};

struct ShapeSyntax {
  uint16_t keyword;  // grammar::kw("torus")
  const char* help;  // the shape's form, shown with a missing or bad parameter
  // Reads the parameters after the '{'; nothing when the shape is rejected (reported).
  ir::ModelRef (*read)(ShapeReader&);
  // Words among the object's modifiers that only this shape takes (`sturm`), each read by
  // `modify` (the word is at the read position), which returns the changed shape.
  std::span<const std::string_view> modifiers = {};
  ir::ModelRef (*modify)(ShapeReader&, const ir::ShapeModel& shape) = nullptr;
  // What the shape does to its object before the modifiers are read (text: POV-Ray's tilt).
  void (*placed)(ObjectValue& object) = nullptr;
};

// The shape a keyword makes, if it is one of these.
const ShapeSyntax* find_shape_syntax(uint16_t keyword_id);
std::span<const ShapeSyntax* const> all_shape_syntaxes();

}  // namespace povc::lower
