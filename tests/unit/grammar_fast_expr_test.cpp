// grammar/fast_expr.h against the full expression grammar it stands in for: on every text, the
// same AST (nodes, values, ranges) and the same errors, whether the quick reader takes an
// expression or leaves it to the grammar.
#include <doctest/doctest.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "ast/printer.h"
#include "grammar/runs.h"

using namespace povc;

namespace {

struct Outcome {
  std::string ast;     // JSON, with every node's range
  std::string errors;  // the bad numbers, then the syntax error (where, and which message)
};

Outcome parse_text(const SourceFile& file, bool quick) {
  const std::string_view text = file.text();
  grammar::ParsedRun run{grammar::Builder(0, text.data())};
  run.builder.quick_exprs = quick;
  grammar::parse_run(text.data(), text.data() + text.size(), file.path(), run);
  Outcome o;
  for (const Diagnostic& d : run.builder.reported)
    o.errors += std::to_string(d.range.begin) + "-" + std::to_string(d.range.end) + " " + d.message + "\n";
  if (run.error)
    o.errors +=
        "syntax at " + std::to_string(run.error->at - text.data()) + ": " + run.error->info->message + "\n";
  else
    o.ast = ast::print_json(run.builder.scene, file);
  return o;
}

// Checks one scene text; returns whether the full grammar accepted it.
bool same_both_ways(const std::string& text) {
  const SourceFile file("t.pov", text);
  const Outcome quick = parse_text(file, true), full = parse_text(file, false);
  CHECK_MESSAGE(quick.ast == full.ast, text);
  CHECK_MESSAGE(quick.errors == full.errors, text);
  return full.errors.empty();
}

// Pieces that expressions are made of, the quick reader's and others, right and wrong.
const std::vector<std::string> kNumbers = {"0",   "1",    "84.729", ".5",    "5.",  "2.5e-3",
                                           "1E3", "1e+2", "007",    "1e",    "1e+", "12abc",
                                           "1.x", "1..2", "1e400",  "0.000", "3"};
const std::vector<std::string> kGaps = {"",    " ", "  ", "\n", "\t", "/* c */", " // c\n", "/* /* n */ */",
                                        "\r\n"};
const std::vector<std::string> kAfter = {"",   " ",   "*2", " + 1",  "-1",  " - 1", "/2",
                                         ".x", " .y", ".5", "/*c*/", "/ 2", "x",    "(1)"};

}  // namespace

TEST_CASE("fast_expr: hand-picked expressions give the grammar's AST and errors") {
  const std::vector<std::string> exprs = {"0.279",
                                          "-84.729",
                                          "+ 5",
                                          "- /* c */ 5",
                                          "--5",
                                          "-<1,2,3>",
                                          "<1,2,3>",
                                          "< 1 , 2 , 3 >",
                                          "<-1,-2,-3>",
                                          "<1>",
                                          "<>",
                                          "<1,>",
                                          "<,1>",
                                          "<1 2>",
                                          "<1,2,3",
                                          "<1,2,3>.x",
                                          "<1,2,3> * 2",
                                          "<1,2,3>-<1,1,1>",
                                          "<<1,2>,3>",
                                          "<1,<2>>",
                                          "<1,2+3,4>",
                                          "<x,1,2>",
                                          "<1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16>",
                                          "<1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17>",
                                          "rgb <1,0,0>",
                                          "rgb<1,0,0>",
                                          "rgbf <1,0,0,0.5>",
                                          "rgbt <1,0,0,0.5>",
                                          "rgbft <1,0,0,0.5,0.1>",
                                          "rgb 1",
                                          "rgb -1",
                                          "rgbx <1,2,3>",
                                          "rgb_name",
                                          "rgb",
                                          "rgb <1,0,0> * 0.5",
                                          "rgb <1,0,0>.red",
                                          "rgb /* c */ <1,0,0>",
                                          "rgb <1,0,0> filter 0.5",
                                          "1e400",
                                          "<1e400, -1e999, 2>",
                                          "sqrt(2)",
                                          "pi",
                                          "(1)",
                                          "(<1,2,3>)",
                                          "1 /* unterminated",
                                          "<1, /* unterminated",
                                          "rgb rgb <1,0,0>",
                                          "5 5",
                                          "<1,2,3>,",
                                          "1.5.3",
                                          "- 1e+",
                                          "<1,-1e,2>"};
  int accepted = 0;
  for (const std::string& e : exprs) {
    accepted += same_both_ways("#declare A = " + e + ";\n");
    same_both_ways("sphere { " + e + ", " + e + " pigment { rgb " + e + " } finish { phong " + e + " } }\n");
    same_both_ways("cone { " + e + ", 1, <0,1,0>, " + e + " translate " + e + " }");
    same_both_ways("camera { location " + e + " look_at " + e + "}");
    same_both_ways("light_source { " + e + " color " + e + " }");
    same_both_ways("background { " + e + " }");
    same_both_ways("#declare A = " + e);  // the text ends with the expression
    same_both_ways("#declare B = pow(" + e + ", " + e + ");");
    same_both_ways("#declare C = (" + e + ") * " + e + ";\r\n// " + e + "\r\n");
    same_both_ways("object { Thing translate " + e + " scale " + e + " rotate " + e + " }");
  }
  CHECK(accepted > 20);  // both kinds are really exercised
  CHECK(accepted < static_cast<int>(exprs.size()) - 10);
}

TEST_CASE("fast_expr: nesting at the depth limit is refused at the same place") {
  for (int depth = 250; depth <= 258; ++depth)
    for (const std::string& e : {std::string("<1,2,3>"), std::string("-<1,-2,3>"), std::string("-1"),
                                 std::string("rgb <1,-2,3>"), std::string("1")})
      same_both_ways("#declare A = " + std::string(static_cast<size_t>(depth), '(') + e +
                     std::string(static_cast<size_t>(depth), ')') + ";");
}

TEST_CASE("fast_expr: 5,000 random expressions from numbers, signs, gaps and operators") {
  std::mt19937 rng(1213);
  auto pick = [&](const std::vector<std::string>& v) { return v[rng() % v.size()]; };
  // Appended piece by piece (GCC 12 warns wrongly about `"a" + string` chains here).
  auto scalar = [&] {
    std::string s;
    if (rng() % 3 == 0) {
      s += rng() % 2 ? '-' : '+';
      s += pick(kGaps);
    }
    s += pick(kNumbers);
    s += pick(kGaps);
    return s;
  };
  int accepted = 0;
  for (int i = 0; i < 5000; ++i) {
    std::string e;
    if (rng() % 4 == 0) {
      e += rng() % 2 ? "rgb" : "rgbft";
      e += pick(kGaps);
      if (rng() % 2) e += ' ';
    }
    if (rng() % 2 == 0) {
      e += scalar();
    } else {
      e += '<';
      e += pick(kGaps);
      const int n = 1 + static_cast<int>(rng() % 5);
      for (int k = 0; k < n; ++k) {
        if (k) {
          e += ',';
          e += pick(kGaps);
        }
        e += scalar();
      }
      e += '>';
      e += pick(kGaps);
    }
    e += pick(kAfter);
    accepted += same_both_ways("sphere { " + e + ", 1 pigment { " + e + " } }");
  }
  CHECK(accepted > 1000);
  CHECK(accepted < 4500);
}

TEST_CASE("fast_expr: its nodes' heights are the grammar's (the limit on tall expressions)") {
  // A sum of n bracketed terms stands (n - 1) above its first term: where the limit of 1,000
  // levels strikes depends on each term's own height, which the quick reader sets.
  int refused = 0;
  for (const std::string& term : {std::string("(<1,-2,3>)"), std::string("(-1)"), std::string("(1)"),
                                  std::string("(rgb <1,-2,3>)"), std::string("(<1,2>)")})
    for (int n = 995; n <= 1001; ++n) {
      std::string e = term;
      for (int k = 1; k < n; ++k) {
        e += '+';
        e += term;
      }
      refused += same_both_ways("#declare A = " + e + ";") ? 0 : 1;
    }
  CHECK(refused > 5);  // the limit is reached, at places that differ by term
  CHECK(refused < 30);
}
