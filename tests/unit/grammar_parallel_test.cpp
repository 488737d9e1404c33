// grammar/parser: a large scene is parsed in runs of whole statements on several threads; the
// AST and the diagnostics must be exactly those of a one-thread parse.
#include <doctest/doctest.h>

#include <memory>
#include <sstream>
#include <string>

#include "ast/printer.h"
#include "grammar/parser.h"

using namespace povc;

namespace {

struct Result {
  std::string dump;
  std::string errors;
};

Result parse_with(const std::string& text, unsigned threads) {
  Diagnostics diags;
  auto file = std::make_shared<const SourceFile>("big.pov", text);
  const auto scene = grammar::parse(file, diags, threads);
  std::ostringstream err;
  diags.print(err);
  return {scene ? ast::print_text(*scene, *file) : std::string(), err.str()};
}

// About 6 MB (over the size at which the parser splits), with comments, strings of braces in
// comments, declarations with and without ';', and nested objects.
std::string big_scene(const std::string& tail_slip = "") {
  std::string s = "#version 3.7;\n#declare R = 0.5;\n/* { a comment with braces } */\n";
  for (int i = 0; i < 40000; ++i) {
    s += "sphere { <" + std::to_string(i) + ", 0, 1>, R pigment { rgb <1, 0, 0> } } // } {\n";
    s += "#declare P" + std::to_string(i % 7) + " = pigment { color red 1 };\n";
    s += "object { box { -1, 1 } translate x*" + std::to_string(i) + " }\n";
    if (i == 30000) s += tail_slip;
  }
  return s;
}

}  // namespace

TEST_CASE("parallel parse: the same AST as one thread") {
  const std::string text = big_scene();
  REQUIRE(text.size() > (size_t{4} << 20));
  // The text really is cut, each cut just after a top-level '}' (or its ';').
  const auto cuts = grammar::detail::split_points(text, 4);
  REQUIRE(cuts.size() == 3);
  for (const char* c : cuts) CHECK((c[-1] == '}' || c[-1] == ';'));
  const Result one = parse_with(text, 1);
  const Result four = parse_with(text, 4);
  CHECK(one.errors.empty());
  CHECK(!one.dump.empty());
  CHECK(four.dump == one.dump);
}

TEST_CASE("parallel parse: no cut where the braces do not balance") {
  CHECK(grammar::detail::split_points("sphere { 0, 1 } } sphere { 0, 1 }", 2).empty());
  CHECK(grammar::detail::split_points("sphere { 0, 1 /* } */", 2).empty());
}

TEST_CASE("parallel parse: errors late in the file are the same as one thread's") {
  // A number too large early on and a slip three quarters in: both reported, in file order.
  const std::string text = "#declare Huge = 1e999;\n" + big_scene("sphere { <0, 0, 0> 1 }\n");
  const Result one = parse_with(text, 1);
  const Result four = parse_with(text, 4);
  CHECK(one.dump.empty());
  CHECK(one.errors.find("does not fit in a double") != std::string::npos);
  CHECK(one.errors.find("expected ',' between the center and the radius of a sphere") != std::string::npos);
  CHECK(four.errors == one.errors);
}
