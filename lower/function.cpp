// User-defined functions: `function [(PARAMS)] { BODY }` compiled into ir::Function's stack
// program (trace/function.h), with POV-Ray 3.7's function syntax (its reference, "User-Defined
// Functions"): | over & over one comparison over + - over * / over signs and !; numbers, the
// parameters, declared floats (their value when the function is made), the float functions of
// the language, other functions, and a pigment function's channel (`F(x, y, z).red`).
#include <fmt/format.h>

#include <algorithm>

#include "grammar/keywords.h"
#include "lower/interp.h"
#include "lower/scene_builder.h"
#include "trace/function.h"

namespace povc::lower {

using grammar::kw;

namespace {

// POV-Ray's limit on a function's parameters.
constexpr size_t kMaxParams = 56;
// Deeper than this, a body is an error rather than a stack overflow.
constexpr int kMaxNesting = 256;

struct UnaryWord {
  uint16_t id;
  ir::FnUnary f;
};
const UnaryWord kUnary[] = {
    {kw("abs"), ir::FnUnary::Abs},     {kw("acos"), ir::FnUnary::Acos},       {kw("acosh"), ir::FnUnary::Acosh},
    {kw("asin"), ir::FnUnary::Asin},   {kw("asinh"), ir::FnUnary::Asinh},     {kw("atan"), ir::FnUnary::Atan},
    {kw("atanh"), ir::FnUnary::Atanh}, {kw("ceil"), ir::FnUnary::Ceil},       {kw("cos"), ir::FnUnary::Cos},
    {kw("cosh"), ir::FnUnary::Cosh},   {kw("degrees"), ir::FnUnary::Degrees}, {kw("exp"), ir::FnUnary::Exp},
    {kw("floor"), ir::FnUnary::Floor}, {kw("int"), ir::FnUnary::Int},         {kw("ln"), ir::FnUnary::Ln},
    {kw("log"), ir::FnUnary::Log},     {kw("radians"), ir::FnUnary::Radians}, {kw("sin"), ir::FnUnary::Sin},
    {kw("sinh"), ir::FnUnary::Sinh},   {kw("sqrt"), ir::FnUnary::Sqrt},       {kw("tan"), ir::FnUnary::Tan},
    {kw("tanh"), ir::FnUnary::Tanh},
};

// The parameter a name is, if any: x and u are one, y and v are one.
std::string_view param_alias(std::string_view name) {
  if (name == "u") return "x";
  if (name == "v") return "y";
  return name;
}

// A channel's index for `.NAME` after a pigment function's call (5: gray).
std::optional<uint8_t> channel_of(std::string_view m) {
  const std::optional<int> k = member_index(m);
  if (!k) return std::nullopt;
  return static_cast<uint8_t>(*k < 0 ? 5 : *k);
}

}  // namespace

// What a function's body is compiled into, with the stack's depth as it grows.
struct Interpreter::FunctionBuild {
  ir::Function f;
  std::optional<Unsupported>& unsupported;
  int depth = 0;
  int nesting = 0;

  void emit(ir::FnOp op, int pops, uint16_t index = 0, uint8_t sub = 0) {
    f.code.push_back({op, sub, index});
    depth += 1 - pops;
    f.stack = std::max(f.stack, depth);
  }
  void constant(double v) {
    f.constants.push_back(v);
    emit(ir::FnOp::Const, 0, static_cast<uint16_t>(f.constants.size() - 1));
  }
  std::optional<uint16_t> param(std::string_view name) const {
    const std::string_view n = param_alias(name);
    for (size_t k = 0; k < f.params.size(); ++k)
      if (param_alias(f.params[k]) == n) return static_cast<uint16_t>(k);
    return std::nullopt;
  }
  uint16_t callee(std::shared_ptr<const ir::Function> g) {
    for (size_t k = 0; k < f.callees.size(); ++k)
      if (f.callees[k] == g) return static_cast<uint16_t>(k);
    f.callees.push_back(std::move(g));
    return static_cast<uint16_t>(f.callees.size() - 1);
  }
};

std::shared_ptr<const ir::Function> Interpreter::read_function(const Tok& keyword,
                                                                std::optional<Unsupported>& unsupported) {
  FunctionBuild b{{}, unsupported};
  if (at_punct('(')) {
    const Tok open = next();
    b.f.params.clear();
    for (;;) {
      const Tok p = next();
      if (!p.is(ast::TokenKind::Identifier) && !p.is(ast::TokenKind::Keyword))
        fail(p.range, fmt::format("expected a parameter's name but found {}", describe(p)),
             "a function's parameters are names: function (x, y, z) { ... }");
      if (b.param(p.text))
        fail(p.range, fmt::format("the parameter '{}' is named twice", p.text),
             "x and u, y and v name the same parameter");
      b.f.params.emplace_back(p.text);
      if (b.f.params.size() > kMaxParams)
        fail(p.range, fmt::format("a function takes at most {} parameters", kMaxParams));
      if (accept_punct(',')) continue;
      expect_closing(')', open, "expected ',' or ')' after a parameter");
      break;
    }
  }
  const Tok open = open_block("function");
  const Tok t = peek();
  if (t.is_kw(kw("pattern")) || t.is_kw(kw("pigment"))) {
    // A pattern's value or a pigment's colour at (x, y, z), its patterns in a scene of its own.
    skip();
    const Tok inner = open_block(t.text);
    PigmentValue pigment;
    read_pigment_body(inner, pigment, unsupported);
    expect_closing('}', open, "expected '}' to close the function");
    if (unsupported) return nullptr;
    auto own = std::make_shared<ir::Scene>();
    if (t.is_kw(kw("pattern"))) {
      if (!pigment.pattern) fail(t.range, "a pattern function needs a pattern: function { pattern { bozo } }");
      b.f.kind = ir::FunctionKind::Pattern;
      ir::Pattern p = pigment.pattern->params;
      if (p.noise_generator == 0) p.noise_generator = out_.noise_generator();
      own->patterns.push_back(std::move(p));
    } else {
      b.f.kind = ir::FunctionKind::Pigment;
      b.f.pigment = pigment_ir(pigment, own->patterns);
      for (ir::Pattern& p : own->patterns)
        if (p.noise_generator == 0) p.noise_generator = out_.noise_generator();
    }
    b.f.params = {"x", "y", "z"};
    b.f.own = std::move(own);
    return std::make_shared<const ir::Function>(std::move(b.f));
  }
  if (t.is_kw(kw("transform")) || t.is_kw(kw("spline"))) {
    if (!unsupported) unsupported = Unsupported{fmt::format("a '{}' function", t.text), t.range, {}};
    skip_block_rest();
    return nullptr;
  }
  fn_logical(b);
  expect_closing('}', open, "expected '}' to close the function (or an operator before it)");
  if (unsupported) return nullptr;
  (void)keyword;
  return std::make_shared<const ir::Function>(std::move(b.f));
}

void Interpreter::fn_logical(FunctionBuild& b) {
  fn_and(b);
  while (accept_punct('|')) {
    fn_and(b);
    b.emit(ir::FnOp::Or, 2);
  }
}

void Interpreter::fn_and(FunctionBuild& b) {
  fn_relation(b);
  while (accept_punct('&')) {
    fn_relation(b);
    b.emit(ir::FnOp::And, 2);
  }
}

void Interpreter::fn_relation(FunctionBuild& b) {
  fn_sum(b);
  for (;;) {
    const Tok t = peek();
    ir::FnOp op;
    if (t.is_punct('<')) op = ir::FnOp::Lt;
    else if (t.is_punct(ast::kLessEqual)) op = ir::FnOp::Le;
    else if (t.is_punct('>')) op = ir::FnOp::Gt;
    else if (t.is_punct(ast::kGreaterEqual)) op = ir::FnOp::Ge;
    else if (t.is_punct('=')) op = ir::FnOp::Eq;
    else if (t.is_punct(ast::kNotEqual)) op = ir::FnOp::Ne;
    else return;
    skip();
    fn_sum(b);
    b.emit(op, 2);
  }
}

void Interpreter::fn_sum(FunctionBuild& b) {
  fn_product(b);
  for (;;) {
    if (accept_punct('+')) {
      fn_product(b);
      b.emit(ir::FnOp::Add, 2);
    } else if (accept_punct('-')) {
      fn_product(b);
      b.emit(ir::FnOp::Sub, 2);
    } else {
      return;
    }
  }
}

void Interpreter::fn_product(FunctionBuild& b) {
  fn_unary(b);
  for (;;) {
    if (accept_punct('*')) {
      fn_unary(b);
      b.emit(ir::FnOp::Mul, 2);
    } else if (accept_punct('/')) {
      fn_unary(b);
      b.emit(ir::FnOp::Div, 2);
    } else {
      return;
    }
  }
}

void Interpreter::fn_unary(FunctionBuild& b) {
  const Tok t = peek();
  if (++b.nesting > kMaxNesting) fail(t.range, fmt::format("a function is nested more than {} deep here", kMaxNesting));
  check_stack(t.range);
  if (t.is_punct('-') || t.is_punct('+') || t.is_punct('!')) {
    skip();
    fn_unary(b);
    if (t.is_punct('-')) b.emit(ir::FnOp::Neg, 1);
    if (t.is_punct('!')) b.emit(ir::FnOp::Not, 1);
  } else {
    fn_primary(b);
  }
  --b.nesting;
}

// `( a, b, ... )`: each argument's program; returns how many.
size_t Interpreter::fn_arguments(FunctionBuild& b, const Tok& name) {
  const Tok open = expect_punct('(', {"expected '(' after '{}'", name.text});
  size_t n = 0;
  if (accept_punct(')')) return 0;
  for (;;) {
    fn_logical(b);
    ++n;
    if (accept_punct(',')) continue;
    expect_closing(')', open, "expected ',' or ')' in the arguments");
    return n;
  }
}

void Interpreter::fn_primary(FunctionBuild& b) {
  const Tok t = next();
  switch (t.kind) {
    case ast::TokenKind::Number: b.constant(t.number); return;
    case ast::TokenKind::Punct:
      if (t.is_punct('(')) {
        fn_logical(b);
        expect_closing(')', t, "expected ')'");
        return;
      }
      break;
    case ast::TokenKind::Keyword: {
      if (const auto p = b.param(t.text)) {
        b.emit(ir::FnOp::Arg, 0, *p);
        return;
      }
      for (const UnaryWord& u : kUnary) {
        if (t.id != u.id) continue;
        if (fn_arguments(b, t) != 1) fail(t.range, fmt::format("'{}' takes one argument", t.text));
        b.emit(ir::FnOp::Unary, 1, static_cast<uint16_t>(u.f));
        return;
      }
      if (t.id == kw("atan2") || t.id == kw("mod") || t.id == kw("pow")) {
        if (fn_arguments(b, t) != 2) fail(t.range, fmt::format("'{}' takes two arguments", t.text));
        b.emit(t.id == kw("atan2") ? ir::FnOp::Atan2 : t.id == kw("mod") ? ir::FnOp::Mod : ir::FnOp::Pow, 2);
        return;
      }
      if (t.id == kw("sqr")) {
        if (fn_arguments(b, t) != 1) fail(t.range, "'sqr' takes one argument");
        b.constant(2);
        b.emit(ir::FnOp::Pow, 2);
        return;
      }
      if (t.id == kw("min") || t.id == kw("max")) {
        const size_t n = fn_arguments(b, t);
        if (n < 1) fail(t.range, fmt::format("'{}' takes at least one argument", t.text));
        b.emit(t.id == kw("min") ? ir::FnOp::Min : ir::FnOp::Max, static_cast<int>(n), static_cast<uint16_t>(n));
        return;
      }
      if (t.id == kw("select")) {
        const size_t n = fn_arguments(b, t);
        if (n != 3 && n != 4) fail(t.range, "'select' takes three or four arguments");
        b.emit(n == 3 ? ir::FnOp::Select3 : ir::FnOp::Select4, static_cast<int>(n));
        return;
      }
      if (t.id == kw("internal")) {
        const Tok open = expect_punct('(', "expected '(' after 'internal'");
        const double n = read_float("the internal function's number");
        expect_closing(')', open, "expected ')'");
        const int id = n >= 0 && n < 1000 ? static_cast<int>(n) : -1;
        const int count = id == n ? ir::internal_params(id) : 0;
        if (count == 0) {
          if (!b.unsupported)
            b.unsupported = Unsupported{fmt::format("functions.inc's internal function {}", n), t.range, {}};
          b.constant(0);
          return;
        }
        // `function { internal(N) }`, as functions.inc declares them: x, y, z and its own parameters.
        if (!b.f.code.empty() || b.f.params.size() != 3)
          fail(t.range, "'internal' is a function's whole body: function { internal(61) }");
        for (int k = 3; k < count; ++k) b.f.params.push_back(fmt::format("P{}", k - 3));
        for (int k = 0; k < count; ++k) b.emit(ir::FnOp::Arg, 0, static_cast<uint16_t>(k));
        // f_noise3d's generator: the scene's, as set so far.
        b.emit(ir::FnOp::Internal, count, static_cast<uint16_t>(id), static_cast<uint8_t>(out_.noise_generator()));
        return;
      }
      if (t.id == kw("sum") || t.id == kw("prod")) {
        if (!b.unsupported) b.unsupported = Unsupported{fmt::format("'{}' in a function", t.text), t.range, {}};
        if (at_punct('(')) skip_balanced();
        b.constant(0);
        return;
      }
      if (auto v = builtin_constant(t); v && v->kind == NumKind::Float) {
        b.constant(v->c[0]);
        return;
      }
      if (t.text == "x" || t.text == "y" || t.text == "z" || t.text == "u" || t.text == "v")
        fail(t.range, fmt::format("'{}' is not a parameter of this function", t.text),
             fmt::format("its parameters are {}", fmt::join(b.f.params, ", ")));
      fail(t.range, fmt::format("'{}' cannot be used in a function", t.text),
           "a function takes numbers, its parameters, declared floats, other functions and the float "
           "functions abs ... tanh, min, max, select, mod, pow, atan2");
    }
    case ast::TokenKind::Identifier: {
      if (const auto p = b.param(t.text)) {
        b.emit(ir::FnOp::Arg, 0, *p);
        return;
      }
      fn_name(b, t);
      return;
    }
    default: break;
  }
  fail(t.range, fmt::format("expected a number, a parameter or a function in the function but found {}",
                            describe(t)));
}

// A declared name in a function's body: a float's value, a vector's component, a function's
// call, or a macro's body read in its place.
void Interpreter::fn_name(FunctionBuild& b, const Tok& name) {
  Symbol* s = named(name);
  if (!s) fail_undeclared(name);
  switch (s->kind) {
    case Kind::Macro:
      call_macro(name, *std::get<std::shared_ptr<const MacroDef>>(s->value));
      fn_primary(b);
      return;
    case Kind::Float: b.constant(std::get<Value>(s->value).c[0]); return;
    case Kind::Vector:
    case Kind::Colour: {
      const Value v = std::get<Value>(s->value);
      if (!at_punct('.'))
        fail(name.range, fmt::format("'{}' is {}: a function takes one of its components, {}.x", name.text,
                                     kind_phrase(s->kind), name.text));
      skip();
      const Tok m = next();
      const auto c = channel_of(m.text);
      if (!c) fail(m.range, fmt::format("unknown component '.{}'", m.text));
      if (*c == 5)
        b.constant(0.297 * v.c[0] + 0.589 * v.c[1] + 0.114 * v.c[2]);
      else if (*c >= v.size)
        fail(m.range, fmt::format("'.{}' is out of range: '{}' has {} components", m.text, name.text, v.size));
      else
        b.constant(v.c[*c]);
      return;
    }
    case Kind::Function: {
      const auto g = std::get<std::shared_ptr<const ir::Function>>(s->value);
      const size_t n = fn_arguments(b, name);
      if (n != g->params.size())
        fail(name.range, fmt::format("'{}' takes {} argument{}, not {}", name.text, g->params.size(),
                                     g->params.size() == 1 ? "" : "s", n));
      if (g->kind == ir::FunctionKind::Pigment) {
        if (!at_punct('.'))
          fail(name.range, fmt::format("'{}' is a pigment function: take one channel of its colour, {}(...).red",
                                       name.text, name.text),
               "a pigment function's channels are .red .green .blue .filter .transmit .gray (or .x .y .z)");
        skip();
        const Tok m = next();
        const auto c = channel_of(m.text);
        if (!c) fail(m.range, fmt::format("unknown channel '.{}'", m.text));
        b.emit(ir::FnOp::Member, 3, b.callee(g), *c);
        return;
      }
      b.emit(ir::FnOp::Call, static_cast<int>(n), b.callee(g));
      return;
    }
    case Kind::Unsupported: {
      const Unsupported& u = std::get<Boxed<Unsupported>>(s->value);
      if (!b.unsupported) {
        b.unsupported = u;
        b.unsupported->trail.push_back({name.range, fmt::format("'{}' is used here", name.text)});
      }
      // Its call stands in as 0: the arguments, and the channel of a pigment function's colour.
      if (at_punct('(')) skip_balanced();
      if (accept_punct('.')) skip();
      b.constant(0);
      return;
    }
    case Kind::Invalid: throw StatementFailed{};
    default:
      fail(name.range, fmt::format("'{}' is {}: a function takes floats, vectors' components and functions",
                                   name.text, kind_phrase(s->kind)))
          ;
  }
}

std::shared_ptr<const ir::Function> Interpreter::read_pigment_pattern(std::optional<Unsupported>& unsupported) {
  const Tok open = open_block("pigment_pattern");
  PigmentValue pigment;
  read_pigment_body(open, pigment, unsupported);
  if (unsupported) return nullptr;
  auto colour = std::make_shared<ir::Function>();
  auto own = std::make_shared<ir::Scene>();
  colour->kind = ir::FunctionKind::Pigment;
  colour->pigment = pigment_ir(pigment, own->patterns);
  for (ir::Pattern& p : own->patterns)
    if (p.noise_generator == 0) p.noise_generator = out_.noise_generator();
  colour->own = std::move(own);
  // gray(P(x, y, z)): POV-Ray's value of a pigment_pattern.
  FunctionBuild b{{}, unsupported};
  for (uint16_t k = 0; k < 3; ++k) b.emit(ir::FnOp::Arg, 0, k);
  b.emit(ir::FnOp::Member, 3, b.callee(std::move(colour)), 5);
  return std::make_shared<const ir::Function>(std::move(b.f));
}

std::shared_ptr<const ir::Function> Interpreter::read_pattern_function(const Tok& t,
                                                                        std::optional<Unsupported>& unsupported) {
  std::shared_ptr<const ir::Function> f =
      t.is_kw(kw("pigment_pattern")) ? read_pigment_pattern(unsupported) : read_function(t, unsupported);
  if (f && f->params.size() > 3)
    fail(t.range, fmt::format("a function pattern is given x, y and z: this function takes {} parameters",
                              f->params.size()));
  if (f && f->kind == ir::FunctionKind::Pigment)
    fail(t.range, "a pattern's function gives a float: take one channel of a pigment function, F(x, y, z).gray");
  return f;
}

// `F(a, b, c)` in an expression of the scene: the function run on the arguments' values.
Interpreter::Expr Interpreter::call_function(const Tok& name, const ir::Function& f) {
  record_unusable();
  const Tok open = expect_punct('(', {"expected '(' after the function '{}'", name.text});
  std::vector<double> args;
  if (!accept_punct(')')) {
    for (;;) {
      args.push_back(read_float("a function's argument (a float)"));
      if (accept_punct(',')) continue;
      expect_closing(')', open, "expected ',' or ')' in the arguments");
      break;
    }
  }
  if (args.size() != f.params.size())
    fail(name.range, fmt::format("'{}' takes {} argument{}, not {}", name.text, f.params.size(),
                                 f.params.size() == 1 ? "" : "s", args.size()));
  Expr e;
  e.range = {name.range.file, name.range.begin, last_range_.end};
  if (f.kind == ir::FunctionKind::Pigment) {
    const std::array<double, 5> c = ir::evaluate_colour(f, args.data());
    e.num = Value::of_colour({c[0], c[1], c[2], c[3], c[4]});
  } else {
    e.num = Value::of_float(ir::evaluate(f, args.data()));
  }
  return e;
}

}  // namespace povc::lower
