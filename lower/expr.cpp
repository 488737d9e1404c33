// Expressions, read from the token stream and evaluated as they are read, as POV-Ray does: a
// macro called inside an expression pastes its body there (`Two()*3` with a body `1+1` is 3).
// Precedence: unary + - ! above * / above + -; comparisons, & | and ?: only inside parentheses
// (at the top level `<` starts the next vector: `box { <0,0,0> <1,1,1> }`).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "grammar/keywords.h"
#include "lower/interp.h"
#include "trace/function.h"

namespace povc::lower {

using grammar::kw;

namespace {

// Brackets, vectors and signs nested deeper than this are an error, not a stack overflow (the
// grammar already allows brackets only 256 deep).
constexpr int kMaxExprDepth = 300;
constexpr double kPi = 3.1415926535897932384626;

const char* num_phrase(const Value& v) {
  switch (v.kind) {
    case NumKind::Float: return "a float";
    case NumKind::Vector: return "a vector";
    case NumKind::Colour: return "a colour";
  }
  return "a value";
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

}  // namespace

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

namespace {

SourceRange span(SourceRange a, SourceRange b) {
  if (a.file != b.file) return a;
  return {a.file, std::min(a.begin, b.begin), std::max(a.end, b.end)};
}

// Sets what the value being read is meant to be, for as long as it is read.
struct Expecting {
  std::string_view& slot;
  std::string_view saved;
  Expecting(std::string_view& s, std::string_view what) : slot(s), saved(s) { slot = what; }
  ~Expecting() { slot = saved; }
};

// Guards the reader's recursion: 200,000 nested parentheses get a diagnostic, not a crash.
struct DepthGuard {
  int& depth;
  explicit DepthGuard(int& d) : depth(d) { ++depth; }
  ~DepthGuard() { --depth; }
};

}  // namespace

// ---- entry points ----------------------------------------------------------------------------

bool Interpreter::starts_expression(const Tok& t) const {
  switch (t.kind) {
    case ast::TokenKind::Number:
    case ast::TokenKind::String:
    case ast::TokenKind::Identifier: return true;
    case ast::TokenKind::Punct:
      return t.id == '(' || t.id == '<' || t.id == '-' || t.id == '+' || t.id == '!';
    case ast::TokenKind::Keyword:
      return grammar::is_colour_form_keyword(t.id) || is_function_keyword(t.id) ||
             const_cast<Interpreter*>(this)->builtin_constant(t).has_value();
    default: return false;
  }
}

Interpreter::Expr Interpreter::read_expression(What what, std::string_view help) {
  if (const Tok t = peek(); !starts_expression(t)) {
    if (t.is(ast::TokenKind::Keyword) && raw_next_is_punct('('))
      fail(t.range, fmt::format("unknown function '{}'", t.text), function_suggestion(t.text));
    fail_expected(fmt::format("expected {}", what.str()), help);
  }
  return additive();
}

void Interpreter::fail_other(const Expr& e, std::string_view expected) {
  if (e.other->kind == Kind::Invalid) throw StatementFailed{};  // its declaration was reported
  Diagnostic& d =
      error(e.range, fmt::format("expected {} but '{}' is {}", expected, e.name, kind_phrase(e.other->kind)));
  d.with_note(e.other->declared, fmt::format("'{}' is declared here", e.name));
  throw StatementFailed{};
}

bool Interpreter::optional_float_follows() {
  const Tok t = peek();
  if (t.is(ast::TokenKind::Identifier)) {
    const Symbol* s = symbols_.find(t.text);
    return s && s->kind == Kind::Float;
  }
  return starts_expression(t);
}

double Interpreter::number_of(const Expr& e, What what) {
  if (e.other) fail_other(e, "a float");
  if (e.is_string) fail(e.range, fmt::format("expected {} but this is a string", what.str()));
  if (e.num.kind != NumKind::Float) {
    // POV-Ray takes a vector's first component where a float is wanted only in a few places;
    // elsewhere it is a slip.
    fail(e.range, fmt::format("expected {} but this is {}", what.str(), num_phrase(e.num)));
  }
  return e.num.c[0];
}

Value Interpreter::read_numeric(What what) {
  const Expr e = read_expression(what);
  if (e.other) fail_other(e, expected_ == "a value" ? "a float, a vector or a colour" : expected_);
  if (e.is_string) fail(e.range, fmt::format("expected {} but this is a string", what.str()));
  return e.num;
}

// The quick reading of the commonest expressions: a number or a vector of numbers (each
// optionally signed), written plainly and followed by a token that cannot continue them. What
// they mean is certain from the tokens alone; anything else takes the full reader.
namespace {

bool continues_expression(const ast::Token& t) {
  if (t.kind == ast::TokenKind::Directive || t.kind == ast::TokenKind::End) return true;  // not known yet
  if (t.kind != ast::TokenKind::Punct) return false;
  return t.id == '+' || t.id == '-' || t.id == '*' || t.id == '/' || t.id == '.';
}

// A signed number at tokens[i]: its value, and i past it.
bool signed_number(const std::vector<ast::Token>& t, uint32_t& i, uint32_t end, double& out) {
  double sign = 1;
  if (i < end && t[i].kind == ast::TokenKind::Punct && t[i].id == '-') {
    sign = -1;
    ++i;
  }
  if (i >= end || t[i].kind != ast::TokenKind::Number) return false;
  out = sign * t[i++].number;
  return true;
}

}  // namespace

bool Interpreter::quick_float(double& out) {
  const Frame& f = frames_.back();
  const auto& t = f.file->tokens;
  uint32_t i = f.pos;
  if (!signed_number(t, i, f.end, out) || i >= f.end || continues_expression(t[i])) return false;
  last_range_ = {f.file->file, t[i - 1].begin, t[i - 1].end};
  frames_.back().pos = i;
  return true;
}

bool Interpreter::quick_vector(Vec3& out) {
  const Frame& f = frames_.back();
  const auto& t = f.file->tokens;
  uint32_t i = f.pos;
  auto punct = [&](uint16_t c) { return i < f.end && t[i].kind == ast::TokenKind::Punct && t[i].id == c; };
  if (!punct('<')) return false;
  ++i;
  for (int k = 0; k < 3; ++k) {
    if (!signed_number(t, i, f.end, out[k])) return false;
    if (!punct(k < 2 ? ',' : '>')) return false;
    ++i;
  }
  if (i >= f.end || continues_expression(t[i])) return false;
  last_range_ = {f.file->file, t[i - 1].begin, t[i - 1].end};
  frames_.back().pos = i;
  return true;
}

double Interpreter::read_float(What what, std::string_view help) {
  if (double quick; quick_float(quick)) return quick;
  Expecting expecting(expected_, "a float");
  const Expr e = read_expression(what, help);
  if (e.other) fail_other(e, "a float");
  if (e.is_string) fail(e.range, fmt::format("expected {} but this is a string", what.str()));
  if (e.num.kind != NumKind::Float)
    fail(e.range, fmt::format("expected {} but this is {}", what.str(), num_phrase(e.num)));
  return e.num.c[0];
}

Vec3 Interpreter::read_vector(What what, std::string_view help) {
  if (Vec3 quick; quick_vector(quick)) return quick;
  if (double quick; quick_float(quick)) return Vec3(quick);
  Expecting expecting(expected_, "a vector");
  const Expr e = read_expression(what, help);
  if (e.other) fail_other(e, "a vector");
  if (e.is_string) fail(e.range, fmt::format("expected {} but this is a string", what.str()));
  return to_vector(e.num, e.range);
}

Vec3 Interpreter::to_vector(const Value& v, SourceRange where) {
  if (v.kind == NumKind::Colour) fail(where, "expected a vector but this is a colour");
  if (v.size == 1) return Vec3(v.c[0]);
  if (v.size == 2) {
    warning(where, "a 2-component vector where a 3-component vector is expected; its z is 0");
  } else if (v.size > 3) {
    fail(where, fmt::format("expected a 3-component vector but this one has {} components", v.size));
  }
  return Vec3(v.c[0], v.c[1], v.c[2]);
}

Colour Interpreter::to_colour(const Value& v) {
  // A float sets all five channels (POV-Ray: `color 0.5` is rgbft <.5,.5,.5,.5,.5>); a vector
  // fills r g b [f [t]] and leaves the rest 0.
  return promote(v, 5, NumKind::Colour).channels();
}

std::string Interpreter::read_string(What what) {
  Expecting expecting(expected_, "a string");
  const Expr e = read_expression(what);
  if (e.other) fail_other(e, "a string");
  if (!e.is_string) fail(e.range, fmt::format("expected {} but this is {}", what.str(), num_phrase(e.num)));
  return e.str;
}

Interpreter::Expr Interpreter::read_condition(What what) {
  const Tok open = peek();
  if (!open.is_punct('(')) fail_expected(fmt::format("expected {}", what.str()));
  skip();
  Expr e = full_expression();
  const Tok close = expect_punct(')', "expected ')' to close the condition");
  e.range = span(open.range, close.range);
  return e;
}

// ---- colours ---------------------------------------------------------------------------------

namespace {

int channel_of(const Tok& t) {
  if (t.kind != ast::TokenKind::Keyword) return -1;
  switch (t.id) {
    case kw("red"): return 0;
    case kw("green"): return 1;
    case kw("blue"): return 2;
    case kw("filter"): return 3;
    case kw("transmit"): return 4;
    default: return -1;
  }
}

}  // namespace

Colour Interpreter::read_colour(What what, bool float_is_grey) {
  Expecting expecting(expected_, "a colour");
  const bool keyword = accept_kw(kw("color")) || accept_kw(kw("colour"));
  Colour c;
  Tok t = peek();
  Vec3 rgb;
  double grey = 0;
  if (float_is_grey && quick_float(grey)) {
    c = {grey, grey, grey, grey, grey};
  } else if (t.is_kw(kw("rgb")) && (++frames_.back().pos, quick_vector(rgb))) {
    c = {rgb.x, rgb.y, rgb.z, 0, 0};
  } else if (channel_of(t) < 0) {
    if (t.is_kw(kw("rgb"))) --frames_.back().pos;  // the quick reading did not take it
    if (keyword && (t.is_punct('}') || t.is_end()))
      fail_expected("expected a colour after 'color' (such as rgb <1, 0, 0>)");
    const Expr e = read_expression(what);
    if (e.other) fail_other(e, "a colour");
    if (e.is_string) fail(e.range, fmt::format("expected {} but this is a string", what.str()));
    c = to_colour(e.num);
    if (e.num.kind == NumKind::Float && e.num.c[0] != 0 && !float_is_grey) {
      warning(e.range,
              fmt::format("a float used as a colour sets all five channels, filter and transmit too: "
                          "this is rgbft <{0}, {0}, {0}, {0}, {0}>",
                          e.num.c[0]))
          .with_help(fmt::format("write 'rgb {}' for a grey", e.num.c[0]));
    }
  }
  read_channels(c);
  return c;
}

void Interpreter::read_channels(Colour& c) {
  // `red 1 green 0.5 ...`, after a base colour or alone.
  for (int ch; (ch = channel_of(peek())) >= 0;) {
    const Tok name = next();
    const double v = read_float({"a value after '{}'", name.text});
    double* slots[] = {&c.r, &c.g, &c.b, &c.f, &c.t};
    *slots[ch] = v;
  }
}

namespace {

// The channels `rgb`, `rgbf` ... fill, and whether they are sRGB.
std::span<const int> colour_slots(uint16_t id, bool& srgb) {
  static constexpr int kRgb[] = {0, 1, 2}, kRgbf[] = {0, 1, 2, 3}, kRgbt[] = {0, 1, 2, 4},
                       kRgbft[] = {0, 1, 2, 3, 4};
  srgb = id == kw("srgb") || id == kw("srgbf") || id == kw("srgbt") || id == kw("srgbft");
  if (id == kw("rgb") || id == kw("srgb")) return kRgb;
  if (id == kw("rgbf") || id == kw("srgbf")) return kRgbf;
  if (id == kw("rgbt") || id == kw("srgbt")) return kRgbt;
  return kRgbft;
}

}  // namespace

Value Interpreter::colour_keyword_value(uint16_t id, const Value& v) {
  bool srgb = false;
  const std::span<const int> slots = colour_slots(id, srgb);
  Value out;
  out.kind = NumKind::Colour;
  out.size = 5;
  if (v.size == 1) {
    for (int s : slots) out.c[static_cast<size_t>(s)] = v.c[0];
  } else if (v.kind == NumKind::Colour || v.size > static_cast<int>(slots.size())) {
    out.c = promote(v, 5, NumKind::Colour).c;  // every component as it is
  } else {
    for (int i = 0; i < v.size; ++i)
      out.c[static_cast<size_t>(slots[static_cast<size_t>(i)])] = v.c[static_cast<size_t>(i)];
  }
  if (srgb) {
    // POV-Ray 3.7 decodes sRGB to its linear working space.
    for (int i = 0; i < 3; ++i) {
      double& c = out.c[static_cast<size_t>(i)];
      c = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    }
  }
  return out;
}

// `rgb e`, `rgbf e`, `rgbt e`, `rgbft e`, `srgb...`: the whole (additive) expression after the
// keyword fills the channels.
Interpreter::Expr Interpreter::colour_keyword_form(const Tok& k) {
  if (!starts_expression(peek()))
    fail_expected({"expected a colour value after '{}' (a vector such as <1, 0, 0>, or a float)", k.text});
  Expr operand = additive();
  if (operand.other) fail_other(operand, "a colour value");
  if (operand.is_string) fail(operand.range, fmt::format("expected a colour value after '{}'", k.text));
  bool srgb = false;
  const std::span<const int> slots = colour_slots(k.id, srgb);
  const Value& v = operand.num;
  const int want = static_cast<int>(slots.size());
  if (v.size > 1 && (v.kind == NumKind::Colour || v.size > want)) {
    // POV-Ray warns and keeps every component as it is.
    warning(operand.range,
            fmt::format(
                "suspicious expression after '{}': {} where {} components are expected; all five "
                "channels are taken from it",
                k.text,
                v.kind == NumKind::Colour ? std::string("a colour") : fmt::format("{} components", v.size),
                want));
  } else if (v.size > 1 && v.size < want) {
    static constexpr const char* kChannel[] = {"red", "green", "blue", "filter", "transmit"};
    std::string missing;
    for (int i = v.size; i < want; ++i) {
      if (!missing.empty()) missing += i + 1 == want ? " and " : ", ";
      missing += kChannel[slots[static_cast<size_t>(i)]];
    }
    warning(operand.range, fmt::format("'{}' expects {} components but this vector has {}; {} {} 0", k.text,
                                       want, v.size, missing, want - v.size == 1 ? "is" : "are"));
  }
  Expr out;
  out.range = span(k.range, operand.range);
  out.num = colour_keyword_value(k.id, v);
  record_step(ExprTrace::Op::ColourForm, k.id);
  return out;
}

// ---- the grammar of expressions ------------------------------------------------------------------

namespace {

bool is_relational(uint16_t op) {
  return op == '<' || op == '>' || op == '=' || op == ast::kLessEqual || op == ast::kGreaterEqual ||
         op == ast::kNotEqual;
}

}  // namespace

// Inside parentheses: comparisons over sums, & and | over them, then ?:. The common case, a sum
// alone, costs one look at the token after it.
Interpreter::Expr Interpreter::full_expression_read() {
  Expr e = additive();
  const Tok t = peek();
  if (t.kind != ast::TokenKind::Punct || !(is_relational(t.id) || t.id == '&' || t.id == '|' || t.id == '?'))
    return e;
  Expr cond = logical(relational(std::move(e)));
  if (!at_punct('?')) return cond;
  skip();
  record_unusable();  // one branch is read, the other passed over
  const bool pick = to_bool(number_of(cond, "a condition before '?'"));
  Expr a = full_expression();
  expect_punct(':', "expected ':' in the conditional expression (C ? A : B)");
  Expr b = full_expression();
  Expr out = pick ? a : b;
  out.range = span(cond.range, b.range);
  return out;
}

Interpreter::Expr Interpreter::logical(Expr l) {
  while (at_punct('&') || at_punct('|')) {
    const Tok op = next();
    Expr r = relational(additive());
    const bool a = to_bool(number_of(l, "a float before the logical operator"));
    const bool b = to_bool(number_of(r, "a float after the logical operator"));
    Expr out;
    out.num = Value::of_float(op.id == '&' ? (a && b) : (a || b));
    out.range = span(l.range, r.range);
    record_step(ExprTrace::Op::Logical, op.id);
    l = out;
  }
  return l;
}

Interpreter::Expr Interpreter::relational(Expr l) {
  for (;;) {
    const Tok op = peek();
    if (op.kind != ast::TokenKind::Punct || !is_relational(op.id)) return l;
    skip();
    Expr r = additive();
    l = binary(l, op.id, r, span(l.range, r.range));
  }
}

Interpreter::Expr Interpreter::additive_read() {
  Expr l = term();
  // A string has no arithmetic: nothing after it is looked at, as in POV-Ray (looking would run
  // the directives that follow `#debug "..."` before it prints).
  if (l.is_string || l.other) return l;
  while (at_punct('+') || at_punct('-')) {
    const Tok op = next();
    if (!starts_expression(peek())) fail_expected({"expected an expression after '{}'", op.text});
    Expr r = term();
    l = binary(l, op.id, r, span(l.range, r.range));
  }
  return l;
}

Interpreter::Expr Interpreter::term() {
  Expr l = unary();
  if (l.is_string || l.other) return l;
  while (at_punct('*') || at_punct('/')) {
    const Tok op = next();
    if (!starts_expression(peek())) fail_expected({"expected an expression after '{}'", op.text});
    Expr r = unary();
    l = binary(l, op.id, r, span(l.range, r.range));
  }
  return l;
}

Interpreter::Expr Interpreter::unary() {
  const Tok t = peek();
  if (t.is_punct('-') || t.is_punct('+') || t.is_punct('!')) {
    skip();
    DepthGuard guard(expr_depth_);
    if (expr_depth_ > kMaxExprDepth) fail(t.range, "this expression has too many signs in a row");
    check_stack(t.range);
    if (!starts_expression(peek())) fail_expected("expected an expression after the sign");
    Expr e = unary();
    if (e.other) fail_other(e, "a float, a vector or a colour");
    if (e.is_string) fail(e.range, fmt::format("'{}' cannot apply to a string", t.text));
    if (t.id == '-') {
      for (int i = 0; i < e.num.size; ++i) e.num.c[static_cast<size_t>(i)] = -e.num.c[static_cast<size_t>(i)];
      record_step(ExprTrace::Op::Negate);
    } else if (t.id == '!') {
      for (int i = 0; i < e.num.size; ++i)
        e.num.c[static_cast<size_t>(i)] = to_bool(e.num.c[static_cast<size_t>(i)]) ? 0.0 : 1.0;
      record_step(ExprTrace::Op::Not);
    }
    e.range = span(t.range, e.range);
    return e;
  }
  return postfix();
}

Interpreter::Expr Interpreter::postfix() {
  Expr e = primary();
  if (e.is_string || e.other) return e;
  while (at_punct('.')) {
    const Tok dot = next();
    const Tok m = next();
    const SourceRange where = span(e.range, m.range);
    const auto index = (m.is(ast::TokenKind::Keyword) || m.is(ast::TokenKind::Identifier))
                           ? member_index(m.text)
                           : std::nullopt;
    if (!index) {
      fail(where, fmt::format("unknown component '.{}'", m.text),
           "components are .x .y .z .t (.u .v) of a vector, .red .green .blue .filter .transmit .gray of a "
           "colour");
    }
    if (!e.is_string && e.num.kind == NumKind::Float && unsupported_sink_ && *unsupported_sink_) {
      continue;  // the float stands in for a value povc cannot make yet: the statement is reported so
    }
    if (e.is_string || e.num.kind == NumKind::Float) {
      fail(where, fmt::format("'.{}' needs a vector or a colour but this is {}", m.text,
                              e.is_string ? "a string" : "a float"));
    }
    Expr out;
    out.range = where;
    record_step(ExprTrace::Op::Member, 0, *index < 0 ? ExprTrace::kGrey : static_cast<uint32_t>(*index));
    if (*index < 0) {
      out.num = Value::of_float(0.297 * e.num.c[0] + 0.589 * e.num.c[1] + 0.114 * e.num.c[2]);
    } else if (*index >= e.num.size) {
      fail(where, fmt::format("'.{}' is out of range: this vector has {} components", m.text, e.num.size));
    } else {
      out.num = Value::of_float(e.num.c[static_cast<size_t>(*index)]);
    }
    e = out;
    (void)dot;
  }
  return e;
}

Interpreter::Expr Interpreter::primary() {
  const Tok t = peek();
  if (!starts_expression(t) || t.is_punct('-') || t.is_punct('+') || t.is_punct('!')) {
    // Nothing is taken, so that the block around goes on from here.
    if (t.is(ast::TokenKind::Keyword) && raw_next_is_punct('('))
      fail(t.range, fmt::format("unknown function '{}'", t.text), function_suggestion(t.text));
    fail_expected(t.is_end() ? What("expected an expression")
                             : What("expected an expression but found {}", describe(t)));
  }
  skip();
  Expr e;
  e.range = t.range;
  switch (t.kind) {
    case ast::TokenKind::Number:
      e.num = Value::of_float(t.number);
      record_constant(e.num);
      return e;
    case ast::TokenKind::String:
      record_unusable();
      e.is_string = true;
      e.str = *t.str;
      return e;
    case ast::TokenKind::Identifier: return identifier_value(t);
    case ast::TokenKind::Keyword: {
      if (grammar::is_colour_form_keyword(t.id)) return colour_keyword_form(t);
      if (auto v = builtin_constant(t)) {
        e.num = *v;
        if (t.id == kw("now") || t.id == kw("version")) {
          record_unusable();  // they change as the scene runs
        } else {
          record_constant(e.num);
        }
        return e;
      }
      return builtin_call(t);
    }
    default: break;
  }
  if (t.id == '(') {
    DepthGuard guard(expr_depth_);
    if (expr_depth_ > kMaxExprDepth)
      fail(t.range, "this expression is nested too deeply (more than 300 levels of brackets)",
           "split it into parts with #declare");
    check_stack(t.range);
    if (at_punct(')')) fail_expected("expected an expression after '('");
    Expr inner = full_expression();
    const Tok close = expect_closing(')', t, "expected ')' to close the '('");
    inner.range = span(t.range, close.range);
    return inner;
  }
  return vector_literal(t);  // '<'
}

Interpreter::Expr Interpreter::vector_literal(const Tok& open) {
  DepthGuard guard(expr_depth_);
  if (expr_depth_ > kMaxExprDepth) fail(open.range, "this vector is nested too deeply");
  check_stack(open.range);
  Expr out;
  out.num.kind = NumKind::Vector;
  out.num.size = 0;
  for (;;) {
    if (at_punct(',') || at_punct('>'))
      fail_expected("expected a vector component (a number or an expression)");
    Expecting expecting(expected_, "a float");
    const Expr c = additive();
    if (c.other) fail_other(c, "a float");
    if (c.is_string) fail(c.range, "a vector component must be a float, not a string");
    if (c.num.kind != NumKind::Float) {
      fail(c.range, fmt::format("a vector component must be a float, but this is {}", num_phrase(c.num)));
    }
    if (out.num.size == 5) fail(c.range, "a vector has at most 5 components");
    out.num.c[static_cast<size_t>(out.num.size++)] = c.num.c[0];
    // The commas are optional, as in POV-Ray: `<1 2 3>` is <1, 2, 3> (and `<1 -2>` is <-1>);
    // one before the '>' of 2 to 4 components is passed over, as POV-Ray 3.7 does
    // (`rgb <0.2, 0.1, 0.5,>`; `<1,>` and a fifth component's comma are its errors).
    if (accept_punct(',') && !(at_punct('>') && out.num.size >= 2 && out.num.size <= 4)) continue;
    if (at_punct('>')) {
      const Tok close = next();
      out.range = span(open.range, close.range);
      break;
    }
    if (!starts_expression(peek())) {
      Diagnostic& d = error(
          peek().is_end() ? SourceRange{last_range_.file, last_range_.end, last_range_.end} : peek().range,
          peek().is_end() ? "unexpected end of file: expected ',' or '>' in a vector"
                          : "expected ',' or '>' in a vector");
      d.with_note(open.range, "to match this '<'");
      throw StatementFailed{};
    }
  }
  if (out.num.size < 2) {
    // `<1 -2>` is <1 - 2>, as in POV-Ray: the minus subtracts.
    const std::string_view text =
        diags_.file(out.range.file).text().substr(out.range.begin, out.range.end - out.range.begin);
    fail(out.range, "a vector has 2 to 5 components but this one has 1",
         text.find('-', 1) != std::string_view::npos ? "a '-' between two components subtracts the second "
                                                       "from the first, as in POV-Ray; write a comma "
                                                       "before it: <1, -2>"
                                                     : "");
  }
  record_step(ExprTrace::Op::Vector, 0, static_cast<uint32_t>(out.num.size));
  return out;
}

Interpreter::Expr Interpreter::binary(const Expr& l, uint16_t op, const Expr& r, SourceRange where) {
  Expr out;
  out.range = where;
  const bool relational = is_relational(op);
  if (l.other) fail_other(l, "a float, a vector or a colour");
  if (r.other) fail_other(r, "a float, a vector or a colour");
  if (l.is_string || r.is_string) {
    record_unusable();
    if (!(l.is_string && r.is_string) || !relational) {
      fail(where,
           l.is_string && r.is_string ? "strings cannot be combined with arithmetic operators"
                                      : "a string cannot be combined with a number",
           "concat(...) joins strings; str(F, 0, 3) makes a string of a float");
    }
    const double d = builtins::strcmp(l.str, r.str);
    bool v = false;
    switch (op) {
      case '<': v = d < 0; break;
      case '>': v = d > 0; break;
      case '=': v = d == 0; break;
      case ast::kLessEqual: v = d <= 0; break;
      case ast::kGreaterEqual: v = d >= 0; break;
      default: v = d != 0; break;
    }
    out.num = Value::of_float(v);
    return out;
  }
  out.num = arithmetic(l.num, op, r.num, where);
  record_step(ExprTrace::Op::Arith, op, where.begin, where.end);
  return out;
}

namespace {

// One component of `x op y`; `divided_by_zero` is set when the quotient is one by zero.
double apply_operator(uint16_t op, double x, double y, bool& divided_by_zero) {
  switch (op) {
    case '+': return x + y;
    case '-': return x - y;
    case '*': return x * y;
    case '/': {
      const auto q = builtins::divide(x, y);
      divided_by_zero = divided_by_zero || !q.warning.empty();
      return q.value;
    }
    case '<': return builtins::less(x, y);
    case '>': return builtins::greater(x, y);
    case '=': return builtins::equal(x, y);
    case ast::kLessEqual: return builtins::less_equal(x, y);
    case ast::kGreaterEqual: return builtins::greater_equal(x, y);
    default: return builtins::not_equal(x, y);
  }
}

}  // namespace

Value Interpreter::arithmetic_general(const Value& l, uint16_t op, const Value& r, SourceRange where) {
  bool divided_by_zero = false;
  Value out;
  if (l.size == 1 && r.size == 1 && l.kind == NumKind::Float && r.kind == NumKind::Float) {
    out.c[0] = apply_operator(op, l.c[0], r.c[0], divided_by_zero);  // the commonest case
  } else {
    const NumKind kind = std::max(l.kind, r.kind);
    const int size = kind == NumKind::Colour ? 5 : std::max(l.size, r.size);
    const Value a = promote(l, size, kind);
    const Value c = promote(r, size, kind);
    out = a;
    for (size_t i = 0; i < static_cast<size_t>(size); ++i)
      out.c[i] = apply_operator(op, a.c[i], c.c[i], divided_by_zero);
  }
  if (divided_by_zero) warning(where, "division by zero: the result is infinite, as in POV-Ray");
  return out;
}

// ---- names --------------------------------------------------------------------------------------

std::optional<Value> Interpreter::builtin_constant(const Tok& t) {
  switch (t.id) {
    case kw("pi"): return Value::of_float(kPi);
    case kw("x"): return Value::of_vector({1, 0, 0});
    case kw("y"): return Value::of_vector({0, 1, 0});
    case kw("z"): return Value::of_vector({0, 0, 1});
    case kw("t"): return Value::of_vector({0, 0, 0, 1});
    case kw("u"): return Value::of_vector({1, 0});
    case kw("v"): return Value::of_vector({0, 1});
    case kw("true"):
    case kw("yes"):
    case kw("on"): return Value::of_float(1);
    case kw("false"):
    case kw("no"):
    case kw("off"): return Value::of_float(0);
    case kw("clock"): return Value::of_float(options_.clock);
    case kw("clock_on"): return Value::of_float(options_.clock_on ? 1 : 0);
    case kw("version"): return Value::of_float(version_);
    case kw("now"): return Value::of_float(builtins::now());
    default: return std::nullopt;
  }
}

Interpreter::Expr Interpreter::identifier_value(const Tok& name) {
  Symbol* s = symbols_.find(name.text);
  if (!s || (s->kind != Kind::Float && s->kind != Kind::Vector && s->kind != Kind::Colour)) record_unusable();
  Expr e;
  e.range = name.range;
  if (!s) {
    // The built-in identifiers POV-Ray does not reserve (a scene may declare its own).
    const std::string_view n = name.text;
    const std::pair<std::string_view, double> predeclared[] = {
        {"image_width", options_.image_width},     {"image_height", options_.image_height},
        {"clock_delta", options_.clock_delta},     {"frame_number", options_.frame_number},
        {"initial_frame", options_.initial_frame}, {"final_frame", options_.final_frame},
        {"initial_clock", options_.initial_clock}, {"final_clock", options_.final_clock}};
    for (const auto& [builtin, value] : predeclared) {
      if (n == builtin) {
        e.num = Value::of_float(value);
        return e;
      }
    }
    if (n == "input_file_name") {
      e.is_string = true;
      e.str = diags_.file(frames_.front().file->file).path();
      return e;
    }
    if (raw_is_punct('(')) {
      // `foo(...)`: neither a function of the language nor a declared macro.
      const std::string macro = symbols_.nearest(name.text);
      fail(name.range, fmt::format("unknown function '{}'", name.text),
           macro.empty() ? function_suggestion(name.text) : fmt::format("did you mean '{}'?", macro));
    }
    fail_undeclared(name);
  }
  if (s->kind == Kind::Macro) {
    const auto macro = std::get<std::shared_ptr<const MacroDef>>(s->value);
    call_macro(name, *macro);
    return primary();  // what the body gives: POV-Ray pastes it here
  }
  if (s->kind == Kind::Array) {
    if (Symbol* element = array_element(*s, name, ElementUse::Read)) s = element;  // else the whole array
  }
  if (s->kind == Kind::Function && at_punct('('))
    return call_function(name, *std::get<std::shared_ptr<const ir::Function>>(s->value));
  switch (s->kind) {
    case Kind::Float:
    case Kind::Vector:
    case Kind::Colour:
      e.num = std::get<Value>(s->value);
      e.range = {name.range.file, name.range.begin, last_range_.end};
      record_name(name, e.num);
      return e;
    case Kind::String:
      e.is_string = true;
      e.str = std::get<std::string>(s->value);
      return e;
    case Kind::Invalid: throw StatementFailed{};  // its declaration was reported
    case Kind::Unsupported: {
      const Unsupported& u = std::get<Boxed<Unsupported>>(s->value);
      if (!unsupported_sink_) fail_unsupported_use(name.range, name.text, u);
      if (!*unsupported_sink_) {
        *unsupported_sink_ = u;
        (*unsupported_sink_)->trail.push_back({name.range, fmt::format("'{}' is used here", name.text)});
      }
      // A function's arguments are passed over; the value stands in as 1.
      if (at_punct('(')) skip_balanced();
      e.num = Value::of_float(1);
      return e;
    }
    default:
      e.other = s;
      e.name = name.text;
      e.range = {name.range.file, name.range.begin, last_range_.end};
      return e;
  }
}

void Interpreter::fail_unsupported_use(SourceRange use, std::string_view name, const Unsupported& u) {
  Diagnostic& d = error(
      use, fmt::format("'{}' cannot be used: it needs {}, which povc does not support yet", name, u.feature));
  d.with_note(u.where, "here");
  throw StatementFailed{};
}

// `A[i][j]`: the element, or null when no '[' follows. An unset element is an error, is made
// (ElementUse::Assign), or is null (ElementUse::Test).
Symbol* Interpreter::array_element(Symbol& array, const Tok& name, ElementUse use) {
  ArrayValue& a = *std::get<std::shared_ptr<ArrayValue>>(array.value);
  size_t index = 0;
  for (size_t dim = 0; dim < a.sizes.size(); ++dim) {
    const Tok open = peek();
    if (!open.is_punct('[')) {
      if (dim == 0) return nullptr;
      fail(open.range, fmt::format("'{}' has {} dimensions: name an element with {} indices", name.text,
                                   a.sizes.size(), a.sizes.size()));
    }
    skip();
    const double i = read_float("an array index (a float)");
    const Tok close = expect_punct(']', "expected ']' after the array index");
    const int k = builtins::to_int(i);
    if (k < 0 || k >= a.sizes[dim]) {
      fail(span(open.range, close.range),
           fmt::format("array index {} is out of range: '{}' has {} elements{}", k, name.text, a.sizes[dim],
                       a.sizes.size() > 1 ? fmt::format(" in dimension {}", dim + 1) : std::string()));
    }
    index = index * static_cast<size_t>(a.sizes[dim]) + static_cast<size_t>(k);
  }
  std::shared_ptr<Symbol>& slot = a.elements[index];
  if (!slot) {
    if (use == ElementUse::Test) return nullptr;
    if (use == ElementUse::Read) {
      fail({name.range.file, name.range.begin, last_range_.end},
           fmt::format("this element of '{}' is not set", name.text),
           "an array element must be declared before it is used");
    }
    slot = std::make_shared<Symbol>();
  }
  return slot.get();
}

}  // namespace povc::lower
