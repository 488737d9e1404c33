// ast/diagnostics: the clang-style form every stage prints (file:line:col, the source line, a
// caret and underline, help lines, notes), checked against strings written by hand; and the
// parser's syntax errors in that form.
#include <doctest/doctest.h>

#include <memory>
#include <sstream>
#include <string>

#include "ast/diagnostics.h"
#include "ast/source.h"
#include "lower/compile.h"

using namespace povc;

namespace {

struct Fixture {
  explicit Fixture(std::string text, std::string path = "t.pov")
      : file(std::make_shared<const SourceFile>(std::move(path), std::move(text))),
        id(diags.add_file(file)) {}
  SourceRange at(uint32_t begin, uint32_t end) const { return {id, begin, end}; }

  Diagnostics diags;
  std::shared_ptr<const SourceFile> file;
  uint32_t id;
};

// All diagnostics of a compile that fails, as printed.
std::string parse_errors(const std::string& path, const std::string& text) {
  Diagnostics diags;
  const auto result = lower::compile_text(path, text, lower::CompileOptions{}, diags);
  CHECK_FALSE(result.scene.has_value());
  std::ostringstream out;
  diags.print(out);
  return out.str();
}

}  // namespace

TEST_CASE("Diagnostics: an error with its line and an underline under the whole range and a help") {
  Fixture f("sphere { 0, 1\n  finsh { phong 0.5 }\n}\n");
  // "sphere { 0, 1\n" is 14 bytes: 'finsh' is bytes 16 to 21.
  const Diagnostic& d =
      f.diags.error(f.at(16, 21), "unknown keyword 'finsh' in sphere").with_help("did you mean 'finish'?");
  CHECK(f.diags.format(d) ==
        "t.pov:2:3: error: unknown keyword 'finsh' in sphere\n"
        "    2 |   finsh { phong 0.5 }\n"
        "      |   ^~~~~\n"
        "      = help: did you mean 'finish'?\n");
}

TEST_CASE("Diagnostics: a note is a located entry of its own after the helps") {
  Fixture f("sphere { 0, 1\n");
  const Diagnostic& d =
      f.diags.error(f.at(14, 14), "unexpected end of file: expected '}' to close the sphere")
          .with_help("first help")
          .with_help("second help")
          .with_note(f.at(7, 8), "the sphere was opened here");
  CHECK(f.diags.format(d) ==
        "t.pov:2:1: error: unexpected end of file: expected '}' to close the sphere\n"
        "    2 | \n"
        "      | ^\n"
        "      = help: first help\n"
        "      = help: second help\n"
        "t.pov:1:8: note: the sphere was opened here\n"
        "    1 | sphere { 0, 1\n"
        "      |        ^\n");
}

TEST_CASE("Diagnostics: an empty range gets a caret alone and a range past the line end stops there") {
  Fixture f("box { 0, 1 }\nnext\n");
  CHECK(f.diags.format(f.diags.error(f.at(4, 4), "empty")) ==
        "t.pov:1:5: error: empty\n"
        "    1 | box { 0, 1 }\n"
        "      |     ^\n");
  // From '0' (offset 6) into the next line: the underline ends with the line.
  CHECK(f.diags.format(f.diags.error(f.at(6, 16), "long")) ==
        "t.pov:1:7: error: long\n"
        "    1 | box { 0, 1 }\n"
        "      |       ^~~~~~\n");
}

TEST_CASE("Diagnostics: warnings and --werror turning them into errors") {
  Fixture f("rgbf <1, 0, 0>\n");
  f.diags.warning(f.at(0, 4), "rgbf with three components: filter is 0");
  CHECK(f.diags.warning_count() == 1);
  CHECK(f.diags.error_count() == 0);
  CHECK_FALSE(f.diags.has_errors());
  CHECK(f.diags.format(f.diags.all()[0]) ==
        "t.pov:1:1: warning: rgbf with three components: filter is 0\n"
        "    1 | rgbf <1, 0, 0>\n"
        "      | ^~~~\n");
  f.diags.set_werror(true);
  CHECK(f.diags.warning_count() == 0);
  CHECK(f.diags.error_count() == 1);
  CHECK(f.diags.has_errors());
  CHECK(f.diags.format(f.diags.all()[0]) ==
        "t.pov:1:1: error: rgbf with three components: filter is 0\n"
        "    1 | rgbf <1, 0, 0>\n"
        "      | ^~~~\n");
}

TEST_CASE("Diagnostics: an unlocated error names povc instead of a position") {
  Diagnostics diags;
  CHECK(diags.format(diags.error_unlocated("cannot open 'x.pov': no such file")) ==
        "povc: error: cannot open 'x.pov': no such file\n");
}

TEST_CASE("Diagnostics: tabs are kept so the caret lines up and control bytes print as '?'") {
  Fixture f(
      "\tbox\na\x01"
      "b\x1b[2J\n");
  CHECK(f.diags.format(f.diags.error(f.at(1, 4), "tab")) ==
        "t.pov:1:2: error: tab\n"
        "    1 | \tbox\n"
        "      | \t^~~\n");
  // Line 2 starts at offset 5: 'b' is offset 7.
  CHECK(f.diags.format(f.diags.error(f.at(7, 8), "control")) ==
        "t.pov:2:3: error: control\n"
        "    2 | a?b?[2J\n"
        "      |   ^\n");
}

TEST_CASE("Diagnostics: line numbers are right-aligned in five columns") {
  std::string text;
  for (int i = 1; i < 12; ++i) text += "line\n";
  Fixture f(text);
  // Line 11 starts at offset 50.
  CHECK(f.diags.format(f.diags.error(f.at(50, 54), "eleven")) ==
        "t.pov:11:1: error: eleven\n"
        "   11 | line\n"
        "      | ^~~~\n");
}

TEST_CASE("Diagnostics: a long line is shown as a window around the column") {
  // 149 'a', the 'X' at column 150, then 50 'b': 200 bytes, more than 2 * 60 + 40.
  Fixture f(std::string(149, 'a') + "X" + std::string(50, 'b') + "\n");
  CHECK(f.diags.format(f.diags.error(f.at(149, 150), "here")) ==
        "t.pov:1:150: error: here\n"
        "    1 | ..." +
            std::string(60, 'a') + "X" + std::string(50, 'b') + "\n" + "      | " + std::string(63, ' ') +
            "^\n");
  // With more after the window, it ends in "..." too.
  Fixture g(std::string(149, 'a') + "X" + std::string(150, 'b'));
  CHECK(g.diags.format(g.diags.error(g.at(149, 150), "here")) ==
        "t.pov:1:150: error: here\n"
        "    1 | ..." +
            std::string(60, 'a') + "X" + std::string(59, 'b') + "...\n" + "      | " + std::string(63, ' ') +
            "^\n");
}

TEST_CASE("Diagnostics: print writes every diagnostic in the order reported") {
  Fixture f("a b\n");
  f.diags.error(f.at(0, 1), "first");
  f.diags.warning(f.at(2, 3), "second");
  std::ostringstream out;
  f.diags.print(out);
  CHECK(out.str() ==
        "t.pov:1:1: error: first\n"
        "    1 | a b\n"
        "      | ^\n"
        "t.pov:1:3: warning: second\n"
        "    1 | a b\n"
        "      |   ^\n");
}

TEST_CASE("parse: the example of LANGUAGE.md character for character") {
  CHECK(
      parse_errors("bad.pov", "sphere {\n  <0, 0, 0>, 1\n  pigment { rgb 1 }\n  finsh { phong 0.5 }\n}\n") ==
      "bad.pov:4:3: error: unknown keyword 'finsh' in sphere\n"
      "    4 |   finsh { phong 0.5 }\n"
      "      |   ^~~~~\n"
      "      = help: did you mean 'finish'?\n");
}

TEST_CASE("parse: the assignment's sphere { 1 ... } is told it needs a center and a radius") {
  CHECK(parse_errors("a.pov", "sphere{ 1\npigment{ rgbf<1.0,1.0,1.0,0.5> }\ninterior {ior 1.5}\n}\n") ==
        "a.pov:2:1: error: expected the radius of the sphere (a float)\n"
        "    2 | pigment{ rgbf<1.0,1.0,1.0,0.5> }\n"
        "      | ^~~~~~~\n"
        "      = help: a sphere needs a center and a radius: sphere { <x, y, z>, radius }\n");
}

TEST_CASE("parse: an unclosed brace at the end of the file gets a note at the brace") {
  CHECK(parse_errors("u.pov", "camera {\n  location <0, 0, -5>\n\n") ==
        "u.pov:2:22: error: unexpected end of file: expected '}' to close the camera\n"
        "    2 |   location <0, 0, -5>\n"
        "      |                      ^\n"
        "u.pov:1:8: note: the camera was opened here\n"
        "    1 | camera {\n"
        "      |        ^\n");
}

TEST_CASE("parse: every number too large for a double is reported in one run") {
  CHECK(parse_errors("n.pov", "#declare A = 1e999;\n#declare B = 2e999;\n") ==
        "n.pov:1:14: error: number '1e999' does not fit in a double\n"
        "    1 | #declare A = 1e999;\n"
        "      |              ^~~~~\n"
        "      = help: the largest number is about 1.8e308\n"
        "n.pov:2:14: error: number '2e999' does not fit in a double\n"
        "    2 | #declare B = 2e999;\n"
        "      |              ^~~~~\n"
        "      = help: the largest number is about 1.8e308\n");
}

TEST_CASE("parse: 200000 nested parentheses are an error and not a stack overflow") {
  const std::string text =
      "#declare A = " + std::string(200000, '(') + "1" + std::string(200000, ')') + ";\n";
  const std::string out = parse_errors("deep.pov", text);
  // The 257th '(' is at column 13 + 257.
  CHECK(out.rfind("deep.pov:1:270: error: nesting is too deep (more than 256 levels)\n", 0) == 0);
}

TEST_CASE("parse: 200000 nested vectors are an error and not a stack overflow") {
  std::string text = "#declare A = ";
  for (int i = 0; i < 200000; ++i) text += "<1,";
  const std::string out = parse_errors("deep.pov", text + "\n");
  CHECK(out.find("nested too deeply") != std::string::npos);
}

TEST_CASE("Diagnostics: UTF-8 in the line is kept and the caret stays under its character") {
  // "é" is two bytes: the caret for byte column 13 sits at display column 11.
  Fixture f("/* \xc3\xa9t\xc3\xa9 */ sphre { }\n");
  f.diags.error(f.at(12, 17), "unknown keyword 'sphre' at top level");
  CHECK(f.diags.format(f.diags.all()[0]) ==
        "t.pov:1:13: error: unknown keyword 'sphre' at top level\n"
        "    1 | /* \xc3\xa9t\xc3\xa9 */ sphre { }\n"
        "      |           ^~~~~\n");
}

TEST_CASE("Diagnostics: invalid UTF-8 and control bytes print as '?'") {
  Fixture f("a \xff\xc3 b\x01 c\n");
  f.diags.error(f.at(8, 9), "here");
  CHECK(f.diags.format(f.diags.all()[0]) ==
        "t.pov:1:9: error: here\n"
        "    1 | a ?? b? c\n"
        "      |         ^\n");
}

TEST_CASE("Diagnostics: an overly long word of a message or help is printed cut, with its length") {
  // A 10 MB name would be echoed whole by each message that names it.
  const std::string name(10'000'000, 'a');
  Fixture f("#declare X = " + name + ";\n");
  f.diags.error(f.at(13, 13 + 10'000'000), "undeclared identifier '" + name + "'")
      .with_help("declare it: #declare " + name + " = ...");
  f.diags.error_unlocated("cannot open '" + name + "'");
  std::ostringstream out;
  f.diags.print(out);
  const std::string cut = std::string(47, 'a') + "..." + std::string(15, 'a') + "' (10000002 bytes)";
  CHECK(out.str().find("t.pov:1:14: error: undeclared identifier '" + cut + "\n") != std::string::npos);
  CHECK(out.str().find("= help: declare it: #declare " + std::string(48, 'a') + "..." + std::string(16, 'a') +
                       " (10000000 bytes) = ...\n") != std::string::npos);
  CHECK(out.str().find("povc: error: cannot open '" + cut + "\n") != std::string::npos);
  CHECK(out.str().size() < 1000);
  // Words up to 120 bytes are kept whole; a cut never splits a UTF-8 character.
  Fixture g("x\n");
  const std::string kept(120, 'k');
  std::string wide = "'";
  wide.append(47, 'e').append("\xc3\xa9").append(200, 'e').append("'");
  g.diags.error(g.at(0, 1), kept + " " + wide);
  const std::string printed = g.diags.format(g.diags.all()[0]);
  CHECK(printed.find(kept + " '" + std::string(47, 'e') + "...") != std::string::npos);
}
