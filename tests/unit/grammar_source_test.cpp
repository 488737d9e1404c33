// ast/source: byte offsets to 1-based line:col (columns in bytes) and the text of a line.
#include <doctest/doctest.h>

#include <string>

#include "ast/source.h"

using povc::LineCol;
using povc::SourceFile;

namespace {

std::string at(const SourceFile& f, uint32_t offset) {
  const LineCol lc = f.locate(offset);
  return std::to_string(lc.line) + ":" + std::to_string(lc.col);
}

}  // namespace

TEST_CASE("SourceFile::locate: lines and byte columns") {
  // Offsets: a=0 b=1 \n=2 | c=3 d=4 \r=5 \n=6 | \n=7 | x=8 y=9 z=10 | end=11
  const SourceFile f("t.pov", "ab\ncd\r\n\nxyz");
  CHECK(at(f, 0) == "1:1");
  CHECK(at(f, 1) == "1:2");
  CHECK(at(f, 2) == "1:3");  // the newline belongs to the line it ends
  CHECK(at(f, 3) == "2:1");
  CHECK(at(f, 5) == "2:3");  // '\r' is a byte of its line
  CHECK(at(f, 6) == "2:4");
  CHECK(at(f, 7) == "3:1");  // an empty line
  CHECK(at(f, 8) == "4:1");
  CHECK(at(f, 10) == "4:3");
  CHECK(at(f, 11) == "4:4");    // just past the last byte
  CHECK(at(f, 1000) == "4:4");  // past the end: clamped to the end
  CHECK(f.line_count() == 4);
}

TEST_CASE("SourceFile::locate: a tab and a multi-byte character count as their bytes") {
  const SourceFile f("t.pov", "\tbox // caf\xc3\xa9 x");
  CHECK(at(f, 1) == "1:2");    // 'b' after one tab byte
  CHECK(at(f, 14) == "1:15");  // 'x' after the two bytes of 'é'
}

TEST_CASE("SourceFile::line_text: without the line terminator") {
  const SourceFile f("t.pov", "ab\ncd\r\n\nxyz");
  CHECK(f.line_text(1) == "ab");
  CHECK(f.line_text(2) == "cd");  // "\r\n" is stripped whole
  CHECK(f.line_text(3) == "");
  CHECK(f.line_text(4) == "xyz");
  CHECK(f.line_text(0) == "");  // no line 0
  CHECK(f.line_text(5) == "");  // nor past the last
}

TEST_CASE("SourceFile: an empty file has one empty line") {
  const SourceFile f("empty.pov", "");
  CHECK(f.line_count() == 1);
  CHECK(at(f, 0) == "1:1");
  CHECK(f.line_text(1) == "");
}

TEST_CASE("SourceFile: a final newline starts an empty last line") {
  const SourceFile f("t.pov", "a\n");
  CHECK(f.line_count() == 2);
  CHECK(at(f, 2) == "2:1");
  CHECK(f.line_text(1) == "a");
  CHECK(f.line_text(2) == "");
}
