// lower/: the expression evaluator. Precedence is the parser's job, so the trees are built by hand.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <string>

#include "ast/diagnostics.h"
#include "ast/expr.h"
#include "lower/eval.h"
#include "lower/symbols.h"
#include "lower_test_ast.h"

using namespace povc;
using namespace povc::lower;
using namespace povc::test_ast;

namespace {

constexpr double kPi = 3.14159265358979323846;

ast::ExprPtr neg(ast::ExprPtr a, SourceRange r = {}) { return make({r, ast::Unary{'-', std::move(a)}}); }
ast::ExprPtr bin(char op, ast::ExprPtr a, ast::ExprPtr b, SourceRange r = {}) {
  return make({r, ast::Binary{op, std::move(a), std::move(b)}});
}
template <class... A>
ast::ExprPtr call(std::string_view fn, SourceRange r, A... args) {  // fn: a literal
  ast::Call c;
  c.function = fn;
  (c.args.push_back(std::move(args)), ...);
  return make({r, std::move(c)});
}
ast::ExprPtr member(ast::ExprPtr o, std::string_view m, SourceRange r = {}) {  // m: a literal
  return make({r, ast::Member{std::move(o), m}});
}
ast::ExprPtr colour_lit(ast::ColorForm f, ast::ExprPtr v, SourceRange r = {}) {
  return make({r, ast::ColorLiteral{f, r, std::move(v)}});
}

struct Env {
  Diagnostics diags;
  Symbols symbols;
  Evaluator ev{symbols, diags};
  Env() { diags.add_file(std::make_shared<SourceFile>("test.pov", std::string(400, ' '))); }

  void declare(const std::string& n, Value v, SourceRange r = {}) { symbols.declare(n, {kind_of(v), r, v}); }
  size_t errors() const { return diags.error_count(); }
  size_t warnings() const { return diags.warning_count(); }
  const Diagnostic& last() const { return diags.all().back(); }
};

void check_colour(const Colour& c, double r, double g, double b, double f, double t) {
  CHECK(c.r == doctest::Approx(r));
  CHECK(c.g == doctest::Approx(g));
  CHECK(c.b == doctest::Approx(b));
  CHECK(c.f == doctest::Approx(f));
  CHECK(c.t == doctest::Approx(t));
}

void check_vec(const Vec3& v, double x, double y, double z) {
  CHECK(v.x == doctest::Approx(x));
  CHECK(v.y == doctest::Approx(y));
  CHECK(v.z == doctest::Approx(z));
}

}  // namespace

TEST_CASE("lower eval: float arithmetic") {
  Env env;
  // 1 + 2 * 3 = 7
  CHECK(env.ev.scalar(*bin('+', num(1), bin('*', num(2), num(3)))) == doctest::Approx(7));
  // (1 + 2) * 3 = 9
  CHECK(env.ev.scalar(*bin('*', bin('+', num(1), num(2)), num(3))) == doctest::Approx(9));
  // -(4 - 10) / 4 = 1.5
  CHECK(env.ev.scalar(*bin('/', neg(bin('-', num(4), num(10))), num(4))) == doctest::Approx(1.5));
  CHECK(env.ev.scalar(*name("pi")) == doctest::Approx(kPi));
  CHECK(env.errors() == 0);
  CHECK(env.warnings() == 0);
}

TEST_CASE("lower eval: vectors promote floats and per-component arithmetic") {
  Env env;
  check_vec(*env.ev.vector(*bin('*', num(2), name("x"))), 2, 0, 0);
  check_vec(*env.ev.vector(*neg(name("y"))), 0, -1, 0);
  check_vec(*env.ev.vector(*bin('*', vec(1, 2, 3), num(0.5))), 0.5, 1, 1.5);
  check_vec(*env.ev.vector(*bin('+', vec(1, 2, 3), num(1))), 2, 3, 4);
  check_vec(*env.ev.vector(*bin('*', vec(1, 2, 3), vec(2, 3, 4))), 2, 6, 12);
  check_vec(*env.ev.vector(*bin('/', vec(2, 6, 12), vec(2, 3, 4))), 1, 2, 3);
  // A float in a vector place is <f, f, f>.
  check_vec(*env.ev.vector(*num(3)), 3, 3, 3);
  // A 2-vector plus a 3-vector: the missing z is 0 (POV-Ray: <1,2> + <1,1,1> = <2,3,1>).
  check_vec(*env.ev.vector(*bin('+', vec(1, 2), vec(1, 1, 1))), 2, 3, 1);
  CHECK(env.errors() == 0);
  CHECK(env.warnings() == 0);
}

TEST_CASE("lower eval: a 2-component vector in a 3-vector place gets z = 0 and a warning") {
  Env env;
  auto v = env.ev.vector(*vec(1, 2));
  REQUIRE(v);
  check_vec(*v, 1, 2, 0);
  CHECK(env.errors() == 0);
  REQUIRE(env.warnings() == 1);
  CHECK(env.last().severity == Severity::Warning);
}

TEST_CASE("lower eval: wrong sizes and kinds are errors") {
  Env env;
  CHECK_FALSE(env.ev.vector(*vec(1, 2, 3, 4)));
  CHECK(env.last().message == "expected a 3-component vector but this one has 4 components");
  CHECK_FALSE(env.ev.scalar(*vec(1, 2, 3)));
  CHECK(env.last().message == "expected a float but this is a vector");
  CHECK_FALSE(env.ev.vector(*colour_lit(ast::ColorForm::Rgb, num(1))));
  CHECK(env.last().message == "expected a vector but this is a colour");
  CHECK(env.errors() == 3);
}

TEST_CASE("lower eval: colour literals fill their channels") {
  Env env;
  check_colour(*env.ev.colour(*colour_lit(ast::ColorForm::Rgb, num(1))), 1, 1, 1, 0, 0);
  check_colour(*env.ev.colour(*colour_lit(ast::ColorForm::Rgb, vec(1, 0.5, 0.25))), 1, 0.5, 0.25, 0, 0);
  check_colour(*env.ev.colour(*colour_lit(ast::ColorForm::Rgbf, vec(1, 0.5, 0.25, 0.9))), 1, 0.5, 0.25, 0.9,
               0);
  // rgbt's fourth component is transmit; a float fills r g b and t (POV-Ray: rgbt 0.5 = <.5,.5,.5,0,.5>).
  check_colour(*env.ev.colour(*colour_lit(ast::ColorForm::Rgbt, vec(1, 0.5, 0.25, 0.9))), 1, 0.5, 0.25, 0,
               0.9);
  check_colour(*env.ev.colour(*colour_lit(ast::ColorForm::Rgbt, num(0.5))), 0.5, 0.5, 0.5, 0, 0.5);
  check_colour(*env.ev.colour(*colour_lit(ast::ColorForm::Rgbft, vec(0.1, 0.2, 0.3, 0.4, 0.5))), 0.1, 0.2,
               0.3, 0.4, 0.5);
  check_colour(*env.ev.colour(*colour_lit(ast::ColorForm::Rgbft, num(0.5))), 0.5, 0.5, 0.5, 0.5, 0.5);
  CHECK(env.errors() == 0);
  CHECK(env.warnings() == 0);
}

TEST_CASE("lower eval: rgbf with three components gets filter 0 and a warning") {
  Env env;
  auto c = env.ev.colour(*colour_lit(ast::ColorForm::Rgbf, vec(1, 0.5, 0.25)));
  REQUIRE(c);
  check_colour(*c, 1, 0.5, 0.25, 0, 0);
  CHECK(env.errors() == 0);
  REQUIRE(env.warnings() == 1);
  CHECK(env.last().message == "'rgbf' expects 4 components but this vector has 3; filter is 0");
}

TEST_CASE("lower eval: rgb of a longer expression keeps every component, with a warning (as POV-Ray)") {
  Env env;
  // rgb <1,2,3> + <1,1,1,1>: POV-Ray gives <2,3,4,1,0> and "Suspicious expression after rgb".
  auto c = env.ev.colour(*colour_lit(ast::ColorForm::Rgb, bin('+', vec(1, 2, 3), vec(1, 1, 1, 1))));
  REQUIRE(c);
  check_colour(*c, 2, 3, 4, 1, 0);
  CHECK(env.warnings() == 1);
  CHECK(env.errors() == 0);
}

TEST_CASE("lower eval: colour arithmetic promotes floats to all five channels") {
  Env env;
  env.declare("Gray20", Value::of_colour({0.2, 0.2, 0.2, 0, 0}));
  env.declare("White", Value::of_colour({1, 1, 1, 0, 0}));
  // POV-Ray: Gray20 + 1 = <1.2, 1.2, 1.2, 1, 1>.
  check_colour(*env.ev.colour(*bin('+', name("Gray20"), num(1))), 1.2, 1.2, 1.2, 1, 1);
  check_colour(*env.ev.colour(*bin('*', name("White"), num(0.5))), 0.5, 0.5, 0.5, 0, 0);
  // (rgb 1) - Gray20 = <0.8, 0.8, 0.8, 0, 0>.
  check_colour(*env.ev.colour(*bin('-', colour_lit(ast::ColorForm::Rgb, num(1)), name("Gray20"))), 0.8, 0.8,
               0.8, 0, 0);
  // A colour with a vector: the vector's missing f and t are 0.
  check_colour(*env.ev.colour(*bin('*', name("White"), vec(1, 0.5, 0.25))), 1, 0.5, 0.25, 0, 0);
  CHECK(env.errors() == 0);
}

TEST_CASE("lower eval: colour context takes floats, vectors and colours") {
  Env env;
  // POV-Ray: `color 0.5` is rgbft <.5,.5,.5,.5,.5>.
  check_colour(*env.ev.colour(*num(0.5)), 0.5, 0.5, 0.5, 0.5, 0.5);
  check_colour(*env.ev.colour(*vec(1, 0.5, 0.25)), 1, 0.5, 0.25, 0, 0);
  check_colour(*env.ev.colour(*vec(1, 2, 3, 4)), 1, 2, 3, 4, 0);
  check_colour(*env.ev.colour(*vec(1, 2, 3, 4, 5)), 1, 2, 3, 4, 5);
  // ambient/reflection: a float is grey.
  check_vec(*env.ev.grey_or_colour(*num(0.3)), 0.3, 0.3, 0.3);
  CHECK(env.errors() == 0);
}

TEST_CASE("lower eval: colour channels start from black or the base") {
  Env env;
  env.declare("Red", Value::of_colour({1, 0, 0, 0, 0}));
  {
    ast::ColorChannels cc;
    cc.channels.push_back({ast::Channel::Red, {}, num(0.5)});
    cc.channels.push_back({ast::Channel::Transmit, {}, num(0.25)});
    check_colour(*env.ev.colour(ast::Expr{{}, std::move(cc)}), 0.5, 0, 0, 0, 0.25);
  }
  {
    ast::ColorChannels cc;
    cc.base = name("Red");
    cc.channels.push_back({ast::Channel::Filter, {}, num(0.5)});
    cc.channels.push_back({ast::Channel::Blue, {}, num(0.75)});
    check_colour(*env.ev.colour(ast::Expr{{}, std::move(cc)}), 1, 0, 0.75, 0.5, 0);
  }
  CHECK(env.errors() == 0);
}

TEST_CASE("lower eval: members") {
  Env env;
  CHECK(*env.ev.scalar(*member(vec(1, 2, 3), "x")) == 1);
  CHECK(*env.ev.scalar(*member(vec(1, 2, 3), "y")) == 2);
  CHECK(*env.ev.scalar(*member(vec(1, 2, 3), "z")) == 3);
  CHECK(*env.ev.scalar(*member(vec(1, 2, 3), "u")) == 1);
  CHECK(*env.ev.scalar(*member(vec(1, 2, 3), "v")) == 2);
  // POV-Ray: .t is the fourth component, .transmit the fifth.
  CHECK(*env.ev.scalar(*member(vec(1, 2, 3, 4, 5), "t")) == 4);
  CHECK(*env.ev.scalar(*member(vec(1, 2, 3, 4, 5), "filter")) == 4);
  CHECK(*env.ev.scalar(*member(vec(1, 2, 3, 4, 5), "transmit")) == 5);
  CHECK(*env.ev.scalar(*member(bin('+', name("x"), name("y")), "red")) == 1);
  CHECK(*env.ev.scalar(*member(colour_lit(ast::ColorForm::Rgbft, vec(0.1, 0.2, 0.3, 0.4, 0.5)), "blue")) ==
        doctest::Approx(0.3));
  CHECK(env.errors() == 0);

  CHECK_FALSE(env.ev.scalar(*member(vec(1, 2), "z", at(10, 16))));
  CHECK(env.last().message == "'.z' is out of range: this vector has 2 components");
  CHECK(env.last().range.begin == 10);
  CHECK_FALSE(env.ev.scalar(*member(num(1), "x")));
  CHECK(env.last().message == "'.x' needs a vector or a colour but this is a float");
  CHECK(env.errors() == 2);
}

TEST_CASE("lower eval: functions") {
  Env env;
  auto f = [&](ast::ExprPtr e) { return *env.ev.scalar(*e); };
  CHECK(f(call("abs", {}, num(-3))) == 3);
  CHECK(f(call("sqrt", {}, num(16))) == 4);
  CHECK(f(call("pow", {}, num(2), num(10))) == 1024);
  CHECK(f(call("sin", {}, bin('/', name("pi"), num(2)))) == doctest::Approx(1));
  CHECK(f(call("cos", {}, name("pi"))) == doctest::Approx(-1));
  CHECK(f(call("tan", {}, bin('/', name("pi"), num(4)))) == doctest::Approx(1));
  CHECK(f(call("asin", {}, num(1))) == doctest::Approx(kPi / 2));
  CHECK(f(call("acos", {}, num(-1))) == doctest::Approx(kPi));
  CHECK(f(call("atan2", {}, num(1), num(1))) == doctest::Approx(kPi / 4));
  CHECK(f(call("atan2", {}, num(1), num(0))) == doctest::Approx(kPi / 2));
  CHECK(f(call("min", {}, num(3), num(1), num(2))) == 1);
  CHECK(f(call("max", {}, num(1), num(5), num(3))) == 5);
  CHECK(f(call("min", {}, num(3))) == 3);
  CHECK(f(call("radians", {}, num(180))) == doctest::Approx(kPi));
  CHECK(f(call("degrees", {}, name("pi"))) == doctest::Approx(180));
  CHECK(f(call("floor", {}, num(-1.5))) == -2);
  CHECK(f(call("ceil", {}, num(1.2))) == 2);
  CHECK(f(call("mod", {}, num(7), num(3))) == 1);
  CHECK(f(call("mod", {}, num(-7), num(3))) == -1);  // as POV-Ray: fmod
  CHECK(f(call("exp", {}, num(0))) == 1);
  CHECK(f(call("exp", {}, num(1))) == doctest::Approx(2.718281828459045));
  CHECK(f(call("log", {}, num(100))) == doctest::Approx(2));  // POV-Ray's log is base 10
  CHECK(f(call("ln", {}, num(std::exp(2.0)))) == doctest::Approx(2));
  CHECK(f(call("pow", {}, num(-2), num(3))) == -8);
  CHECK(env.errors() == 0);
}

TEST_CASE("lower eval: domain errors point at the call") {
  Env env;
  CHECK_FALSE(env.ev.scalar(*call("sqrt", at(5, 13), num(-1))));
  CHECK(env.last().message == "sqrt of a negative number (-1)");
  CHECK(env.last().range.begin == 5);
  CHECK(env.last().range.end == 13);
  CHECK_FALSE(env.ev.scalar(*call("log", at(20, 26), num(0))));
  CHECK(env.last().message == "log of a number that is not positive (0)");
  CHECK(env.last().range.begin == 20);
  CHECK_FALSE(env.ev.scalar(*call("asin", {}, num(2))));
  CHECK(env.last().message == "asin is defined only on [-1, 1], not 2");
  CHECK_FALSE(env.ev.scalar(*call("atan2", {}, num(0), num(0))));
  CHECK(env.last().message == "atan2(0, 0) is undefined");
  CHECK_FALSE(env.ev.scalar(*call("mod", {}, num(1), num(0))));
  CHECK(env.last().message == "mod by zero");
  CHECK_FALSE(env.ev.scalar(*call("pow", {}, num(-8), bin('/', num(1), num(3)))));
  CHECK_FALSE(env.ev.scalar(*call("exp", at(30, 40), num(1000))));
  CHECK(env.last().message == "the value of this expression overflows (it is not a finite number)");
  CHECK(env.last().range.begin == 30);
  CHECK(env.errors() == 7);
}

TEST_CASE("lower eval: arity, unknown functions and vector arguments") {
  Env env;
  CHECK_FALSE(env.ev.scalar(*call("pow", at(0, 6), num(2))));
  CHECK(env.last().message == "'pow' takes 2 arguments but 1 was given");
  CHECK_FALSE(env.ev.scalar(*call("sqrt", {}, num(1), num(2))));
  CHECK(env.last().message == "'sqrt' takes 1 argument but 2 were given");
  CHECK_FALSE(env.ev.scalar(*call("max", {})));
  CHECK(env.last().message == "'max' takes at least 1 argument but 0 were given");
  CHECK_FALSE(env.ev.scalar(*call("sqrtt", at(50, 58), num(4))));
  CHECK(env.last().message == "unknown function 'sqrtt'");
  CHECK(env.last().range.begin == 50);
  CHECK(env.last().range.end == 55);  // the function's name
  REQUIRE(env.last().help.size() == 1);
  CHECK(env.last().help[0] == "did you mean 'sqrt'?");
  CHECK_FALSE(env.ev.scalar(*call("abs", {}, name("x"))));
  CHECK(env.last().message == "expected a float but 'x' is a vector");
  CHECK(env.errors() == 5);
}

TEST_CASE("lower eval: division by zero is an error at the division") {
  Env env;
  CHECK_FALSE(env.ev.scalar(*bin('/', num(1), num(0, at(4, 5)), at(0, 5))));
  CHECK(env.last().message == "division by zero");
  CHECK(env.last().range.begin == 0);
  CHECK(env.last().range.end == 5);
  REQUIRE(env.last().notes.size() == 1);
  CHECK(env.last().notes[0].range.begin == 4);
  // Per component: <1,2,3> / <1,0,1>.
  CHECK_FALSE(env.ev.vector(*bin('/', vec(1, 2, 3), vec(1, 0, 1))));
  CHECK(env.errors() == 2);
}

TEST_CASE("lower eval: overflow and non-finite numbers") {
  Env env;
  CHECK_FALSE(env.ev.scalar(*bin('*', num(1e300), num(1e300), at(7, 20))));
  CHECK(env.last().range.begin == 7);
  CHECK_FALSE(env.ev.scalar(*num(INFINITY)));
  CHECK(env.last().message == "this number does not fit a double");
  CHECK(env.errors() == 2);
}

TEST_CASE("lower eval: declared names, undeclared names and names of the wrong kind") {
  Env env;
  env.declare("Size", Value::of_float(2));
  env.declare("Offset", Value::of_vector({1, 2, 3}));
  CHECK(*env.ev.scalar(*bin('*', name("Size"), num(3))) == 6);
  check_vec(*env.ev.vector(*bin('+', name("Offset"), name("Size"))), 3, 4, 5);

  CHECK_FALSE(env.ev.scalar(*name("Sise", at(12, 16))));
  CHECK(env.last().message == "undeclared identifier 'Sise'");
  CHECK(env.last().range.begin == 12);
  REQUIRE(env.last().help.size() == 1);
  CHECK(env.last().help[0] == "did you mean 'Size'?");

  CHECK_FALSE(env.ev.scalar(*name("Completely_Different")));
  CHECK(env.last().help.empty());

  Symbol fin;
  fin.kind = Kind::Finish;
  fin.declared = at(100, 102);
  fin.value = FinishValue{};
  env.symbols.declare("F1", fin);
  CHECK_FALSE(env.ev.colour(*name("F1", at(40, 42))));
  CHECK(env.last().message == "expected a colour but 'F1' is a finish");
  REQUIRE(env.last().notes.size() == 1);
  CHECK(env.last().notes[0].range.begin == 100);

  CHECK_FALSE(env.ev.scalar(*name("Offset")));
  CHECK(env.last().message == "expected a float but 'Offset' is a vector");

  // A name whose declaration failed is not reported again.
  env.symbols.declare("Broken", Symbol{});
  const size_t before = env.errors();
  CHECK_FALSE(env.ev.scalar(*bin('+', name("Broken"), num(1))));
  CHECK(env.errors() == before);
  CHECK(env.errors() == 4);
}

TEST_CASE("lower eval: every error in an expression is reported") {
  Env env;
  // sqrt(-1) + Nope * (1/0): three errors.
  auto e = bin('+', call("sqrt", at(0, 8), num(-1)),
               bin('*', name("Nope", at(11, 15)), bin('/', num(1), num(0), at(19, 22))));
  CHECK_FALSE(env.ev.scalar(*e));
  CHECK(env.errors() == 3);
}

TEST_CASE("lower eval: matrix needs 12 numbers") {
  Env env;
  auto m = env.ev.matrix(*vec(1, 0, 0, 0, 1, 0, 0, 0, 1, 4, 5, 6));
  REQUIRE(m);
  CHECK((*m)[9] == 4);
  CHECK((*m)[11] == 6);
  CHECK_FALSE(env.ev.matrix(*vec(1, 2, 3)));
  CHECK(env.last().message == "a matrix needs 12 numbers but this one has 3");
}

TEST_CASE("lower eval: nearest-name suggestions") {
  CHECK(name_distance("kitten", "sitting") == 3);
  CHECK(name_distance("Red", "red") == 0);
  CHECK(nearest_name("Red_Pig", {"Blue_Pig", "Red_Pigment", "red_pig"}) == "red_pig");
  CHECK(nearest_name("Glass", {"Glas", "Brass"}) == "Glas");
  CHECK(nearest_name("ab", {"xyz"}).empty());
}

TEST_CASE("lower eval: a very long left-deep chain is evaluated without recursion") {
  Env env;
  // 1 + 1 + ... + 1 (200,000 terms) and <1,2,3>.x.x...: built and dismantled with loops.
  constexpr int kTerms = 200000;
  ast::ExprPtr sum = num(1);
  for (int i = 1; i < kTerms; ++i) sum = bin('+', std::move(sum), num(1));
  CHECK(*env.ev.scalar(*sum) == kTerms);
  while (auto* b = std::get_if<ast::Binary>(&sum->node)) {
    ast::ExprPtr lhs = std::move(b->lhs);
    sum = std::move(lhs);
  }
  ast::ExprPtr chain = vec(1, 2, 3);
  for (int i = 0; i < kTerms; ++i) chain = member(std::move(chain), "x");
  CHECK_FALSE(env.ev.scalar(*chain));
  CHECK(env.errors() == 1);  // the second .x, on a float
  while (auto* m = std::get_if<ast::Member>(&chain->node)) {
    ast::ExprPtr inner = std::move(m->object);
    chain = std::move(inner);
  }
}
