// The expression evaluator: an ast::Expr evaluated in its context (float, vector or colour), as
// POV-Ray does. Every failure is reported in Diagnostics at the offending expression and gives
// std::nullopt; callers keep going so that every error of a run is reported.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "ast/diagnostics.h"
#include "ast/expr.h"
#include "lower/symbols.h"
#include "lower/values.h"

namespace povc::lower {

class Evaluator {
 public:
  Evaluator(Symbols& symbols, Diagnostics& diags) : symbols_(symbols), diags_(diags) {}

  // Any numeric value (a declaration's right-hand side). `expected` names what the context
  // wants, for the message when a name of another kind is used ("expected a colour but 'F1' is
  // a finish").
  std::optional<Value> value(const ast::Expr& e, std::string_view expected = "a float, a vector or a colour");

  // A float; a vector or colour is an error.
  std::optional<double> scalar(const ast::Expr& e);
  // A 3-vector: a float f is promoted to <f, f, f>; a 2-vector gets z = 0 with a warning.
  std::optional<Vec3> vector(const ast::Expr& e);
  // A colour: a colour value as is; a vector fills r g b [f [t]]; a float sets all five channels.
  std::optional<Colour> colour(const ast::Expr& e);
  // A colour or a float that means grey (`ambient 0.2`, `reflection rgb <...>`): only r g b.
  std::optional<Vec3> grey_or_colour(const ast::Expr& e);
  // The 12 numbers of `matrix <...>`.
  std::optional<std::array<double, 12>> matrix(const ast::Expr& e);

  // Converts an already evaluated value; `where` is the expression's range for messages.
  std::optional<double> to_scalar(const Value& v, SourceRange where);
  std::optional<Vec3> to_vector(const Value& v, SourceRange where);
  Colour to_colour(const Value& v);

  Diagnostics& diags() { return diags_; }
  Symbols& symbols() { return symbols_; }

 private:
  std::optional<Value> eval(const ast::Expr& e, std::string_view expected);
  std::optional<Value> eval_name(const ast::Expr& e, const ast::Name& n, std::string_view expected);
  std::optional<Value> eval_unary(const ast::Expr& e, const ast::Unary& u, std::string_view expected);
  std::optional<Value> eval_binary(const ast::Expr& e, const ast::Binary& b, std::string_view expected);
  std::optional<Value> eval_call(const ast::Expr& e, const ast::Call& c);
  std::optional<Value> eval_vector_literal(const ast::Expr& e, const ast::VectorLiteral& v);
  std::optional<Value> eval_member(const ast::Expr& e, const ast::Member& m, std::string_view expected);
  std::optional<Value> apply_binary(const ast::Expr& e, const ast::Binary& b, const Value& l, const Value& r);
  std::optional<Value> apply_member(const ast::Expr& e, const Value& v);
  std::optional<Value> eval_color_literal(const ast::Expr& e, const ast::ColorLiteral& c);
  std::optional<Value> eval_color_channels(const ast::Expr& e, const ast::ColorChannels& c);
  // Reports a non-finite result at `where`; true when the value is finite.
  bool check_finite(const Value& v, SourceRange where);

  Symbols& symbols_;  // not const: an undeclared use is remembered there
  Diagnostics& diags_;
};

}  // namespace povc::lower
