// User-defined functions, `function { ... }`, as POV-Ray 3.7 has them: a float expression of its
// parameters compiled into a short stack program (lower/function.cpp), a pattern's value
// (`function { pattern { ... } }`) or a pigment's colour (`function { pigment { ... } }`). The
// same program runs while the scene is read (`#declare A = F(1, 2, 3);`) and while it renders (a
// `function` pattern), so both give the same number.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "trace/ir.h"

namespace povc::ir {

enum class FnOp : uint8_t {
  Const,   // push constants[index]
  Arg,     // push the parameter `index`
  Add,
  Sub,
  Mul,
  Div,
  Neg,
  Not,     // 1 if zero, else 0
  Lt,
  Le,
  Gt,
  Ge,
  Eq,
  Ne,
  And,     // 1 if both are not zero
  Or,
  Unary,   // a one-argument function of the language, FnUnary(index)
  Atan2,
  Mod,     // fmod
  Pow,
  Min,     // of the top `index` values
  Max,
  Select3,  // select(a, b, c): b if a < 0, else c
  Select4,  // select(a, b, c, d): b if a < 0, c if a is 0, else d
  Call,     // callees[index] of the top values, one per its parameter
  Member,   // callees[index] (a pigment function) of the top 3 values, its channel `sub` (5: grey)
  Internal,  // functions.inc's internal(index) of the top internal_params(index) values (`sub`: the noise generator)
};

enum class FnUnary : uint8_t {
  Abs, Acos, Acosh, Asin, Asinh, Atan, Atanh, Ceil, Cos, Cosh, Degrees, Exp, Floor, Int, Ln, Log,
  Radians, Sin, Sinh, Sqrt, Tan, Tanh
};
// The language's name of a one-argument function ("abs", ...).
const char* fn_unary_name(FnUnary f);

// The id of functions.inc's internal function that `f` is (`function { internal(61) }`), or -1.
int internal_id(const Function& f);

// How many arguments functions.inc's `internal(id)` takes (x, y, z and its own), or 0 for one
// povc does not compute yet.
int internal_params(int id);

struct FnInstr {
  FnOp op = FnOp::Const;
  uint8_t sub = 0;     // Member: the channel
  uint16_t index = 0;  // Const, Arg, Unary, Min, Max, Call, Member: see FnOp
};

// What a function is: an expression program, a pattern's value, or a pigment's colour.
enum class FunctionKind : uint8_t { Expression, Pattern, Pigment };

struct Function {
  FunctionKind kind = FunctionKind::Expression;
  std::vector<std::string> params{"x", "y", "z"};  // their names, for listings
  // Expression: the program, its constants and the functions it calls.
  std::vector<FnInstr> code;
  std::vector<double> constants;
  std::vector<std::shared_ptr<const Function>> callees;
  int stack = 0;  // the most values the program holds at once
  // Pattern and Pigment: what is evaluated at the point (x, y, z), with the patterns it indexes
  // (Pattern: `pattern` is patterns[0]; Pigment: `pigment` indexes them as a scene's do).
  std::shared_ptr<const Scene> own;
  Pigment pigment;
};

// The value of a float function (Expression or Pattern) for `args` (as many as its params).
double evaluate(const Function& f, const double* args);
// A pigment function's colour at (x, y, z): r, g, b, filter, transmit.
std::array<double, 5> evaluate_colour(const Function& f, const double* args);

// The expression a function computes of the arguments `args` (SDL, one per parameter), as SDL:
// callees written out in place, each argument in brackets; a pattern or pigment function's call
// is written `NAME(x, y, z).gray` or `NAME(x, y, z).red` with NAME from `name_of` (ir_sdl declares
// them before the scene).
std::string function_expression(const Function& f, const std::vector<std::string>& args,
                                 const std::function<std::string(const Function&)>& name_of);
// The name `--dump-expanded` declares a pattern or pigment function by (ir_sdl.cpp), while it
// writes a scene.
std::string sdl_function_name(const Function& f);

}  // namespace povc::ir
