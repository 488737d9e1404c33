#include "lower/eval.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "ast/overloaded.h"

namespace povc::lower {

namespace {

constexpr double kPi = 3.1415926535897932384626;

const char* num_phrase(const Value& v) {
  switch (v.kind) {
    case NumKind::Float: return "a float";
    case NumKind::Vector: return "a vector";
    case NumKind::Colour: return "a colour";
  }
  return "a value";
}

const char* form_keyword(ast::ColorForm f) {
  switch (f) {
    case ast::ColorForm::Rgb: return "rgb";
    case ast::ColorForm::Rgbf: return "rgbf";
    case ast::ColorForm::Rgbt: return "rgbt";
    case ast::ColorForm::Rgbft: return "rgbft";
  }
  return "rgb";
}

// Brings a value to `size` components of `kind`, as POV-Ray promotes expressions: a float fills
// every component, a shorter vector gets zeros.
Value promote(Value v, int size, NumKind kind) {
  if (v.size == 1) {
    for (int i = 1; i < size; ++i) v.c[static_cast<size_t>(i)] = v.c[0];
  }
  v.size = std::max(v.size, size);
  v.kind = kind;
  return v;
}

// Built-in constants: `pi`, the unit vectors and the boolean words.
std::optional<Value> builtin(std::string_view name) {
  if (name == "pi") return Value::of_float(kPi);
  if (name == "x") return Value::of_vector({1, 0, 0});
  if (name == "y") return Value::of_vector({0, 1, 0});
  if (name == "z") return Value::of_vector({0, 0, 1});
  if (name == "t") return Value::of_vector({0, 0, 0, 1});
  if (name == "u") return Value::of_vector({1, 0});
  if (name == "v") return Value::of_vector({0, 1});
  if (name == "true" || name == "yes" || name == "on") return Value::of_float(1);
  if (name == "false" || name == "no" || name == "off") return Value::of_float(0);
  return std::nullopt;
}

struct FunctionInfo {
  const char* name;
  int min_args;
  int max_args;  // -1: any number
};

constexpr FunctionInfo kFunctions[] = {
    {"abs", 1, 1},     {"sqrt", 1, 1},    {"pow", 2, 2},   {"sin", 1, 1},   {"cos", 1, 1},  {"tan", 1, 1},
    {"asin", 1, 1},    {"acos", 1, 1},    {"atan", 1, 1},  {"atan2", 2, 2}, {"min", 1, -1}, {"max", 1, -1},
    {"radians", 1, 1}, {"degrees", 1, 1}, {"floor", 1, 1}, {"ceil", 1, 1},  {"mod", 2, 2},  {"exp", 1, 1},
    {"log", 1, 1},     {"ln", 1, 1},      {"int", 1, 1},   {"sqr", 1, 1},   {"div", 2, 2},
};

const FunctionInfo* find_function(std::string_view name) {
  for (const FunctionInfo& f : kFunctions) {
    if (name == f.name) return &f;
  }
  return nullptr;
}

// A member name's component index: x y z t / u v / red green blue filter transmit; -1: gray.
std::optional<int> member_index(std::string_view m) {
  if (m == "x" || m == "u" || m == "red") return 0;
  if (m == "y" || m == "v" || m == "green") return 1;
  if (m == "z" || m == "blue") return 2;
  if (m == "t" || m == "filter") return 3;
  if (m == "transmit") return 4;
  if (m == "gray" || m == "grey") return -1;
  return std::nullopt;
}

}  // namespace

// ---- contexts ------------------------------------------------------------------------------

std::optional<Value> Evaluator::value(const ast::Expr& e, std::string_view expected) {
  return eval(e, expected);
}

namespace {

// "expected a float but 'V' is a vector" for a bare name, else "... but this is a vector".
void report_mismatch(const Symbols& symbols, Diagnostics& diags, const ast::Expr& e,
                     std::string_view expected, const char* found) {
  if (const auto* n = std::get_if<ast::Name>(&e.node)) {
    if (const Symbol* s = symbols.find(n->name)) {
      symbols.report_wrong_kind(diags, n->name, e.range, expected, *s);
      return;
    }
    diags.error(e.range, fmt::format("expected {} but '{}' is {}", expected, n->name, found));
    return;
  }
  diags.error(e.range, fmt::format("expected {} but this is {}", expected, found));
}

}  // namespace

namespace {

// The fast paths: a finite number literal (most of a scene's expressions), and a vector literal
// of three of them. Anything else, or a number that needs a message, takes the general path.
inline const double* finite_number(const ast::Expr& e) {
  const auto* n = std::get_if<ast::Number>(&e.node);
  return n && std::isfinite(n->value) ? &n->value : nullptr;
}

// A finite number literal, or one with a sign in front (`-1.5`): into `out`.
inline bool signed_number(const ast::Expr& e, double& out) {
  if (const double* d = finite_number(e)) {
    out = *d;
    return true;
  }
  const auto* u = std::get_if<ast::Unary>(&e.node);
  if (!u || !u->operand) return false;
  const double* d = finite_number(*u->operand);
  if (!d) return false;
  out = u->op == '-' ? -*d : *d;
  return true;
}

inline bool literal_vector3(const ast::Expr& e, Vec3& out) {
  const auto* lit = std::get_if<ast::VectorLiteral>(&e.node);
  if (!lit || lit->components.size() != 3) return false;
  for (size_t i = 0; i < 3; ++i) {
    const ast::ExprPtr& c = lit->components[i];
    if (!c || !signed_number(*c, out[static_cast<glm::length_t>(i)])) return false;
  }
  return true;
}

}  // namespace

std::optional<double> Evaluator::scalar(const ast::Expr& e) {
  if (double d; signed_number(e, d)) return d;
  auto v = eval(e, "a float");
  if (!v) return std::nullopt;
  if (v->kind != NumKind::Float) {
    report_mismatch(symbols_, diags_, e, "a float", num_phrase(*v));
    return std::nullopt;
  }
  return v->c[0];
}

std::optional<double> Evaluator::to_scalar(const Value& v, SourceRange where) {
  if (v.kind != NumKind::Float) {
    diags_.error(where, fmt::format("expected a float but this is {}", num_phrase(v)));
    return std::nullopt;
  }
  return v.c[0];
}

std::optional<Vec3> Evaluator::vector(const ast::Expr& e) {
  if (Vec3 out; literal_vector3(e, out)) return out;
  if (double d; signed_number(e, d)) return Vec3(d);
  auto v = eval(e, "a vector");
  if (!v) return std::nullopt;
  if (v->kind == NumKind::Colour) {
    report_mismatch(symbols_, diags_, e, "a vector", "a colour");
    return std::nullopt;
  }
  return to_vector(*v, e.range);
}

std::optional<Vec3> Evaluator::to_vector(const Value& v, SourceRange where) {
  if (v.kind == NumKind::Colour) {
    diags_.error(where, "expected a vector but this is a colour");
    return std::nullopt;
  }
  if (v.size == 1) return Vec3(v.c[0]);
  if (v.size == 2) {
    diags_.warning(where, "a 2-component vector where a 3-component vector is expected; its z is 0");
  } else if (v.size > 3) {
    diags_.error(where, fmt::format("expected a 3-component vector but this one has {} components", v.size));
    return std::nullopt;
  }
  return Vec3(v.c[0], v.c[1], v.c[2]);
}

std::optional<Colour> Evaluator::colour(const ast::Expr& e) {
  auto v = eval(e, "a colour");
  if (!v) return std::nullopt;
  return to_colour(*v);
}

Colour Evaluator::to_colour(const Value& v) {
  // A float sets all five channels (POV-Ray: `color 0.5` is rgbft <.5,.5,.5,.5,.5>); a vector
  // fills r g b [f [t]] and leaves the rest 0.
  return promote(v, 5, NumKind::Colour).channels();
}

std::optional<Vec3> Evaluator::grey_or_colour(const ast::Expr& e) {
  if (double d; signed_number(e, d)) return Vec3(d);
  auto v = eval(e, "a float or a colour");
  if (!v) return std::nullopt;
  return to_colour(*v).rgb();
}

std::optional<std::array<double, 12>> Evaluator::matrix(const ast::Expr& e) {
  const auto* lit = std::get_if<ast::VectorLiteral>(&e.node);
  if (!lit) {
    diags_.error(e.range, "expected the 12 numbers of a matrix, written <m00, m01, m02, ..., m32>");
    return std::nullopt;
  }
  if (lit->components.size() != 12) {
    diags_.error(e.range,
                 fmt::format("a matrix needs 12 numbers but this one has {}", lit->components.size()));
    return std::nullopt;
  }
  std::array<double, 12> out{};
  bool ok = true;
  for (size_t i = 0; i < 12; ++i) {
    auto v = scalar(*lit->components[i]);
    if (v) {
      out[i] = *v;
    } else {
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return out;
}

// ---- evaluation ----------------------------------------------------------------------------

bool Evaluator::check_finite(const Value& v, SourceRange where) {
  for (int i = 0; i < v.size; ++i) {
    if (!std::isfinite(v.c[static_cast<size_t>(i)])) {
      diags_.error(where, std::isnan(v.c[static_cast<size_t>(i)])
                              ? "the value of this expression is not a number"
                              : "the value of this expression overflows (it is not a finite number)");
      return false;
    }
  }
  return true;
}

std::optional<Value> Evaluator::eval(const ast::Expr& e, std::string_view expected) {
  return std::visit(overloaded{
                        [&](const ast::Number& n) -> std::optional<Value> {
                          if (!std::isfinite(n.value)) {
                            diags_.error(e.range, "this number does not fit a double");
                            return std::nullopt;
                          }
                          return Value::of_float(n.value);
                        },
                        [&](const ast::Name& n) { return eval_name(e, n, expected); },
                        [&](const ast::Unary& u) { return eval_unary(e, u, expected); },
                        [&](const ast::Binary& b) { return eval_binary(e, b, expected); },
                        [&](const ast::Call& c) { return eval_call(e, c); },
                        [&](const ast::VectorLiteral& v) { return eval_vector_literal(e, v); },
                        [&](const ast::Member& m) { return eval_member(e, m, expected); },
                        [&](const ast::ColorLiteral& c) { return eval_color_literal(e, c); },
                        [&](const ast::ColorChannels& c) { return eval_color_channels(e, c); },
                    },
                    e.node);
}

std::optional<Value> Evaluator::eval_name(const ast::Expr& e, const ast::Name& n, std::string_view expected) {
  if (auto b = builtin(n.name)) return b;
  const Symbol* s = symbols_.find(n.name);
  if (!s) {
    symbols_.report_undeclared(diags_, n.name, e.range);
    return std::nullopt;
  }
  if (s->kind == Kind::Invalid) return std::nullopt;  // its declaration already failed
  if (const auto* v = std::get_if<Value>(&s->value)) return *v;
  symbols_.report_wrong_kind(diags_, n.name, e.range, expected, *s);
  return std::nullopt;
}

std::optional<Value> Evaluator::eval_unary(const ast::Expr&, const ast::Unary& u, std::string_view expected) {
  if (!u.operand) return std::nullopt;
  auto v = eval(*u.operand, expected);
  if (!v) return std::nullopt;
  if (u.op == '-') {
    for (int i = 0; i < v->size; ++i) v->c[static_cast<size_t>(i)] = -v->c[static_cast<size_t>(i)];
  }
  return v;
}

std::optional<Value> Evaluator::apply_binary(const ast::Expr& e, const ast::Binary& b, const Value& l,
                                             const Value& r) {
  const NumKind kind = std::max(l.kind, r.kind);
  const int size = kind == NumKind::Colour ? 5 : std::max(l.size, r.size);
  const Value a = promote(l, size, kind);
  const Value c = promote(r, size, kind);
  Value out = a;
  for (size_t i = 0; i < static_cast<size_t>(size); ++i) {
    switch (b.op) {
      case '+': out.c[i] = a.c[i] + c.c[i]; break;
      case '-': out.c[i] = a.c[i] - c.c[i]; break;
      case '*': out.c[i] = a.c[i] * c.c[i]; break;
      case '/':
        if (c.c[i] == 0) {
          diags_.error(e.range, "division by zero").with_note(b.rhs->range, "this divisor is zero");
          return std::nullopt;
        }
        out.c[i] = a.c[i] / c.c[i];
        break;
      default: diags_.error(e.range, fmt::format("unknown operator '{}'", b.op)); return std::nullopt;
    }
  }
  if (!check_finite(out, e.range)) return std::nullopt;
  return out;
}

std::optional<Value> Evaluator::eval_binary(const ast::Expr& e, const ast::Binary& b,
                                            std::string_view expected) {
  if (!b.lhs || !b.rhs) return std::nullopt;
  if (!std::holds_alternative<ast::Binary>(b.lhs->node)) {  // the common case: one operator
    auto l = eval(*b.lhs, expected);
    auto r = eval(*b.rhs, expected);
    if (!l || !r) return std::nullopt;
    return apply_binary(e, b, *l, *r);
  }
  // `a + b + c + ...` is a left-deep tree as long as the expression: walk its left spine with a
  // loop, not with recursion, so that no length of expression exhausts the stack.
  std::vector<const ast::Expr*> chain;  // the binary nodes, outermost first
  const ast::Expr* leaf = &e;
  while (const auto* link = std::get_if<ast::Binary>(&leaf->node)) {
    if (!link->lhs || !link->rhs) return std::nullopt;
    chain.push_back(leaf);
    leaf = link->lhs.get();
  }
  const size_t reported_before = diags_.all().size();
  std::optional<Value> acc = eval(*leaf, expected);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const ast::Binary& link = std::get<ast::Binary>((*it)->node);
    // After a failure the right operands are still evaluated, for their own errors, but a huge
    // expression full of errors stops at a hundred of them.
    if (!acc && diags_.all().size() - reported_before >= 100) return std::nullopt;
    std::optional<Value> r = eval(*link.rhs, expected);
    acc = acc && r ? apply_binary(**it, link, *acc, *r) : std::nullopt;
  }
  return acc;
}

std::optional<Value> Evaluator::eval_call(const ast::Expr& e, const ast::Call& c) {
  const FunctionInfo* f = find_function(c.function);
  if (!f) {
    std::vector<std::string> names;
    for (const FunctionInfo& k : kFunctions) names.emplace_back(k.name);
    const SourceRange where{e.range.file, e.range.begin,
                            e.range.begin + static_cast<uint32_t>(c.function.size())};
    Diagnostic& d = diags_.error(where, fmt::format("unknown function '{}'", c.function));
    const std::string s = nearest_name(c.function, names);
    if (!s.empty()) d.with_help(fmt::format("did you mean '{}'?", s));
    return std::nullopt;
  }
  const int n = static_cast<int>(c.args.size());
  if (n < f->min_args || (f->max_args >= 0 && n > f->max_args)) {
    std::string wanted;
    if (f->max_args < 0) {
      wanted = fmt::format("at least {} argument{}", f->min_args, f->min_args == 1 ? "" : "s");
    } else {
      wanted = fmt::format("{} argument{}", f->min_args, f->min_args == 1 ? "" : "s");
    }
    diags_.error(e.range, fmt::format("'{}' takes {} but {} {} given", c.function, wanted, n,
                                      n == 1 ? "was" : "were"));
    return std::nullopt;
  }
  std::vector<double> a;
  bool ok = true;
  for (const ast::ExprPtr& arg : c.args) {
    std::optional<double> v = arg ? scalar(*arg) : std::nullopt;
    ok = ok && v.has_value();
    a.push_back(v.value_or(0));
  }
  if (!ok) return std::nullopt;

  auto domain = [&](const std::string& message) -> std::optional<Value> {
    diags_.error(e.range, message);
    return std::nullopt;
  };
  const std::string_view name = c.function;
  double r = 0;
  if (name == "abs") {
    r = std::fabs(a[0]);
  } else if (name == "sqrt") {
    if (a[0] < 0) return domain(fmt::format("sqrt of a negative number ({})", a[0]));
    r = std::sqrt(a[0]);
  } else if (name == "sqr") {
    r = a[0] * a[0];
  } else if (name == "pow") {
    if (a[0] == 0 && a[1] < 0) return domain("pow of zero to a negative power");
    if (a[0] < 0 && a[1] != std::floor(a[1]))
      return domain(fmt::format("pow of a negative number ({}) to a non-integer power ({})", a[0], a[1]));
    r = std::pow(a[0], a[1]);
  } else if (name == "sin") {
    r = std::sin(a[0]);
  } else if (name == "cos") {
    r = std::cos(a[0]);
  } else if (name == "tan") {
    r = std::tan(a[0]);
  } else if (name == "asin" || name == "acos") {
    if (a[0] < -1 || a[0] > 1)
      return domain(fmt::format("{} is defined only on [-1, 1], not {}", name, a[0]));
    r = name == "asin" ? std::asin(a[0]) : std::acos(a[0]);
  } else if (name == "atan") {
    r = std::atan(a[0]);
  } else if (name == "atan2") {
    if (a[0] == 0 && a[1] == 0) return domain("atan2(0, 0) is undefined");
    r = std::atan2(a[0], a[1]);
  } else if (name == "min") {
    r = *std::min_element(a.begin(), a.end());
  } else if (name == "max") {
    r = *std::max_element(a.begin(), a.end());
  } else if (name == "radians") {
    r = a[0] * kPi / 180.0;
  } else if (name == "degrees") {
    r = a[0] * 180.0 / kPi;
  } else if (name == "floor") {
    r = std::floor(a[0]);
  } else if (name == "ceil") {
    r = std::ceil(a[0]);
  } else if (name == "int") {
    r = std::trunc(a[0]);
  } else if (name == "mod") {
    if (a[1] == 0) return domain("mod by zero");
    r = std::fmod(a[0], a[1]);
  } else if (name == "div") {
    if (a[1] == 0) return domain("division by zero");
    r = std::trunc(a[0] / a[1]);
  } else if (name == "exp") {
    r = std::exp(a[0]);
  } else if (name == "log" || name == "ln") {
    // POV-Ray's log is base 10; ln is the natural logarithm.
    if (a[0] <= 0) return domain(fmt::format("{} of a number that is not positive ({})", name, a[0]));
    r = name == "log" ? std::log10(a[0]) : std::log(a[0]);
  }
  Value out = Value::of_float(r);
  if (!check_finite(out, e.range)) return std::nullopt;
  return out;
}

std::optional<Value> Evaluator::eval_vector_literal(const ast::Expr& e, const ast::VectorLiteral& v) {
  const size_t n = v.components.size();
  if (n < 2 || n > 5) {
    diags_.error(e.range, fmt::format("a vector has 2 to 5 components but this one has {}", n));
    return std::nullopt;
  }
  Value out;
  out.kind = NumKind::Vector;
  out.size = static_cast<int>(n);
  bool ok = true;
  for (size_t i = 0; i < n; ++i) {
    if (v.components[i] && signed_number(*v.components[i], out.c[i])) continue;
    std::optional<double> c = v.components[i] ? scalar(*v.components[i]) : std::nullopt;
    if (c) {
      out.c[i] = *c;
    } else {
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<Value> Evaluator::eval_member(const ast::Expr& e, const ast::Member&, std::string_view) {
  // `e.x.y...` is a left-deep chain: a loop, as for binary chains.
  std::vector<const ast::Expr*> chain;  // the member nodes, outermost first
  const ast::Expr* base = &e;
  while (const auto* m = std::get_if<ast::Member>(&base->node)) {
    if (!m->object) return std::nullopt;
    chain.push_back(base);
    base = m->object.get();
  }
  std::optional<Value> v = eval(*base, "a vector or a colour");
  for (auto it = chain.rbegin(); it != chain.rend() && v; ++it) v = apply_member(**it, *v);
  return v;
}

std::optional<Value> Evaluator::apply_member(const ast::Expr& e, const Value& v) {
  const ast::Member& m = std::get<ast::Member>(e.node);
  const auto index = member_index(m.member);
  if (!index) {
    diags_.error(e.range, fmt::format("unknown component '.{}'", m.member))
        .with_help(
            "components are .x .y .z .t (.u .v) of a vector, .red .green .blue .filter .transmit .gray "
            "of a colour");
    return std::nullopt;
  }
  if (v.kind == NumKind::Float) {
    diags_.error(e.range, fmt::format("'.{}' needs a vector or a colour but this is a float", m.member));
    return std::nullopt;
  }
  if (*index < 0) {
    // POV-Ray's grey value of a colour.
    return Value::of_float(0.297 * v.c[0] + 0.589 * v.c[1] + 0.114 * v.c[2]);
  }
  if (*index >= v.size) {
    diags_.error(e.range,
                 fmt::format("'.{}' is out of range: this vector has {} components", m.member, v.size));
    return std::nullopt;
  }
  return Value::of_float(v.c[static_cast<size_t>(*index)]);
}

std::optional<Value> Evaluator::eval_color_literal(const ast::Expr&, const ast::ColorLiteral& c) {
  if (!c.value) return std::nullopt;
  if (Vec3 rgb; c.form == ast::ColorForm::Rgb && literal_vector3(*c.value, rgb)) {  // `rgb <r, g, b>`
    return Value::of_colour({rgb.x, rgb.y, rgb.z, 0, 0});
  }
  auto v = eval(*c.value, "a vector");
  if (!v) return std::nullopt;
  // Which channels the operand's components fill, in order.
  static constexpr int kRgb[] = {0, 1, 2}, kRgbf[] = {0, 1, 2, 3}, kRgbt[] = {0, 1, 2, 4},
                       kRgbft[] = {0, 1, 2, 3, 4};
  std::span<const int> slots;
  switch (c.form) {
    case ast::ColorForm::Rgb: slots = kRgb; break;
    case ast::ColorForm::Rgbf: slots = kRgbf; break;
    case ast::ColorForm::Rgbt: slots = kRgbt; break;
    case ast::ColorForm::Rgbft: slots = kRgbft; break;
  }
  const int want = static_cast<int>(slots.size());
  const char* kw = form_keyword(c.form);
  Value out;
  out.kind = NumKind::Colour;
  out.size = 5;
  if (v->size == 1) {
    for (int s : slots) out.c[static_cast<size_t>(s)] = v->c[0];
  } else if (v->kind == NumKind::Colour || v->size > want) {
    // POV-Ray warns and keeps every component as it is.
    diags_.warning(
        c.value->range,
        fmt::format(
            "suspicious expression after '{}': {} where {} components are "
            "expected; all five channels are taken from it",
            kw, v->kind == NumKind::Colour ? std::string("a colour") : fmt::format("{} components", v->size),
            want));
    out.c = promote(*v, 5, NumKind::Colour).c;
  } else {
    for (int i = 0; i < v->size; ++i)
      out.c[static_cast<size_t>(slots[static_cast<size_t>(i)])] = v->c[static_cast<size_t>(i)];
    if (v->size < want) {
      static constexpr const char* kChannel[] = {"red", "green", "blue", "filter", "transmit"};
      std::string missing;
      for (int i = v->size; i < want; ++i) {
        if (!missing.empty()) missing += i + 1 == want ? " and " : ", ";
        missing += kChannel[slots[static_cast<size_t>(i)]];
      }
      diags_.warning(c.value->range,
                     fmt::format("'{}' expects {} components but this vector has {}; {} {} 0", kw, want,
                                 v->size, missing, want - v->size == 1 ? "is" : "are"));
    }
  }
  return out;
}

std::optional<Value> Evaluator::eval_color_channels(const ast::Expr&, const ast::ColorChannels& c) {
  Colour col;
  bool ok = true;
  if (c.base) {
    auto b = colour(*c.base);
    if (b) {
      col = *b;
    } else {
      ok = false;
    }
  }
  for (const ast::ChannelValue& ch : c.channels) {
    std::optional<double> v = ch.value ? scalar(*ch.value) : std::nullopt;
    if (!v) {
      ok = false;
      continue;
    }
    switch (ch.channel) {
      case ast::Channel::Red: col.r = *v; break;
      case ast::Channel::Green: col.g = *v; break;
      case ast::Channel::Blue: col.b = *v; break;
      case ast::Channel::Filter: col.f = *v; break;
      case ast::Channel::Transmit: col.t = *v; break;
    }
  }
  if (!ok) return std::nullopt;
  return Value::of_colour(col);
}

}  // namespace povc::lower
