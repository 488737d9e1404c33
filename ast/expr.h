// Expressions as written: a small tree, typed only when lower/ evaluates it in its context
// (float, vector or colour), as POV-Ray does.
#pragma once

#include <memory>
#include <string_view>
#include <variant>
#include <vector>

#include "ast/node_pool.h"
#include "ast/source.h"

namespace povc::ast {

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

// A literal number: `1`, `.5`, `2.5e-3`.
struct Number {
  double value = 0;
};

// A name: a declared identifier or a built-in constant (`pi`, `x`, `y`, `z`, `t`, `u`, `v`).
// Names, like every text in the AST, are views into the SourceFile, which outlives the AST: a
// node owns no memory outside its pool or arena.
struct Name {
  std::string_view name;
};

// `-e`, `+e`.
struct Unary {
  char op = '-';
  ExprPtr operand;
};

// `a + b`, `a - b`, `a * b`, `a / b`.
struct Binary {
  char op = '+';
  ExprPtr lhs;
  ExprPtr rhs;
};

// `sqrt(e)`, `pow(a, b)`, ...: a built-in function applied to its arguments. The name is the
// function's entry in a static table (the grammar's list of functions, or a literal): it costs
// no allocation, and the node stays small (Expr is the AST's most numerous type). It is written
// at the start of the call's range.
struct Call {
  std::string_view function;
  List<ExprPtr> args;
};

// `<e, e, ...>`: 2 to 5 components for vectors and colours, 12 for `matrix`.
struct VectorLiteral {
  List<ExprPtr> components;
};

// `e.x`, `e.red`, ...: one component of a vector or colour.
struct Member {
  ExprPtr object;
  std::string_view member;
};

// `rgb e`, `rgbf e`, `rgbt e`, `rgbft e`: which channels the operand's components fill.
enum class ColorForm { Rgb, Rgbf, Rgbt, Rgbft };

struct ColorLiteral {
  ColorForm form = ColorForm::Rgb;
  SourceRange keyword_range;
  ExprPtr value;
};

// `red e green e blue e filter e transmit e`, any subset, any order, optionally after a base
// colour expression (`White red 0.5`).
enum class Channel { Red, Green, Blue, Filter, Transmit };

struct ChannelValue {
  Channel channel = Channel::Red;
  SourceRange keyword_range;
  ExprPtr value;
};

struct ColorChannels {
  ExprPtr base;  // may be null: channels start from black
  List<ChannelValue> channels;
};

struct Expr {
  POVC_POOLED_NODE
  SourceRange range;
  std::variant<Number, Name, Unary, Binary, Call, VectorLiteral, Member, ColorLiteral, ColorChannels> node;
};

const char* to_string(ColorForm f);
const char* to_string(Channel c);

}  // namespace povc::ast
