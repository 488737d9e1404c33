// Where a large scene may be cut into runs that lex alone, as the whole file would: between
// two top-level statements, outside every directive's body.
#include <cstring>

#include "grammar/lexer.h"

namespace povc::grammar::detail {

namespace {

bool is_blank(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }
bool is_word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// Skips white space and comments from p; stops at the first other byte (an unterminated
// comment runs to the end, where the lexer reports it).
const char* skip_blank(const char* p, const char* end) {
  while (p < end) {
    if (is_blank(*p)) {
      ++p;
    } else if (p + 1 < end && p[0] == '/' && p[1] == '/') {
      while (p < end && *p != '\n') ++p;
    } else if (p + 1 < end && p[0] == '/' && p[1] == '*') {
      bool nested = false;
      const char* after = block_comment_end(p, end, nested);
      p = after ? after : end;
    } else {
      break;
    }
  }
  return p;
}

bool word_is(const char* p, const char* end, const char* word) {
  const size_t n = std::strlen(word);
  return static_cast<size_t>(end - p) >= n && std::memcmp(p, word, n) == 0 &&
         (p + n == end || !is_word_char(p[n]));
}

}  // namespace

namespace {

// The bytes the cut scan must look at; any other byte is passed over in the tight loop.
struct Stops {
  bool stop[256] = {};
  Stops() {
    for (unsigned char c : {'{', '}', '(', ')', '"', '/', '#'}) stop[c] = true;
  }
};
const Stops kStops;

}  // namespace

const char* run_end(const char* from, const char* target, const char* end) {
  const char* p = from;
  long braces = 0, parens = 0, directives = 0;
  for (;;) {
    while (p < end && !kStops.stop[static_cast<unsigned char>(*p)]) ++p;
    if (p >= end) break;
    const char c = *p;
    if (c == '/') {
      p = p + 1 < end && (p[1] == '/' || p[1] == '*') ? skip_blank(p, end) : p + 1;
    } else if (c == '"') {
      // A string: to its closing quote, over escapes.
      ++p;
      while (p < end && *p != '"') p += *p == '\\' && p + 1 < end ? 2 : 1;
      if (p >= end) return nullptr;
      ++p;
    } else if (c == '#') {
      const char* w = p + 1;
      while (w < end && (*w == ' ' || *w == '\t')) ++w;
      if (word_is(w, end, "if") || word_is(w, end, "ifdef") || word_is(w, end, "ifndef") ||
          word_is(w, end, "while") || word_is(w, end, "for") || word_is(w, end, "switch") ||
          word_is(w, end, "macro")) {
        ++directives;
      } else if (word_is(w, end, "end")) {
        if (--directives < 0) return nullptr;
      }
      p = w;
    } else if (c == '{') {
      ++braces;
      ++p;
    } else if (c == '(') {
      ++parens;
      ++p;
    } else if (c == ')') {
      if (--parens < 0) return nullptr;
      ++p;
    } else {  // '}'
      if (--braces < 0) return nullptr;
      ++p;
      if (braces == 0 && parens == 0 && directives == 0 && p >= target) {
        const char* q = skip_blank(p, end);
        if (q < end && *q == ';') q = skip_blank(q + 1, end);
        if (word_is(q, end, "texture")) continue;  // a layered texture goes on
        return q;
      }
    }
  }
  return end;
}

}  // namespace povc::grammar::detail
