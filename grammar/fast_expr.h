// The expressions most scenes are made of: a number, a signed number, or a vector of them, such
// as `0.279` or `<-84.729, 0.282, -83.985>`, possibly after a colour form (`rgb <1, 0.5, 0>`),
// followed by anything but an operator. fast_expr reads exactly these by hand, in one pass over
// the text, and builds the nodes the grammar's rules and actions would (same nodes, ranges and
// heights); anything else, or anything wrong, it leaves untouched for the full expression
// grammar, which parses it (and reports it) as always. Leaving an expression to the grammar is
// always correct, so every doubt does. In a generated scene of 200,000 objects nearly every
// expression is of this form, and reading them through the general rules was most of the parse.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "grammar/builder.h"
#include "grammar/lexical.h"

namespace povc::grammar {

namespace fast {

inline bool is_space(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }
inline bool is_digit(char c) { return c >= '0' && c <= '9'; }
inline bool is_word(char c) {
  return is_digit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

// `sep`: white space and comments. Null for an unterminated block comment (which the grammar
// reports).
inline const char* skip_sep(const char* p, const char* end) {
  for (;;) {
    while (p < end && is_space(*p)) ++p;
    if (end - p < 2 || p[0] != '/') return p;
    if (p[1] == '/') {
      while (p < end && *p != '\n') ++p;  // the line's end, taken as white space next round
    } else if (p[1] == '*') {
      p = block_comment_end(p, end);
      if (!p) return nullptr;
    } else {
      return p;
    }
  }
}

// `number_text`: digits [. [digits]] | . digits, then [(e|E) [+|-] digits], not run into a word.
// Returns its end, or null.
inline const char* scan_number(const char* p, const char* end) {
  const char* q = p;
  while (q < end && is_digit(*q)) ++q;
  const bool whole = q > p;
  if (q < end && *q == '.') {
    const char* f = q + 1;
    while (f < end && is_digit(*f)) ++f;
    if (!whole && f == q + 1) return nullptr;  // a lone '.'
    q = f;
  } else if (!whole) {
    return nullptr;
  }
  if (q < end && (*q == 'e' || *q == 'E')) {
    const char* e = q + 1;
    if (e < end && (*e == '+' || *e == '-')) ++e;
    const char* d = e;
    while (d < end && is_digit(*d)) ++d;
    if (d == e) return nullptr;  // `1e`: a malformed number
    q = d;
  }
  if (q < end && is_word(*q)) return nullptr;  // `12abc`: a malformed number
  return q;
}

// One scalar: an optional sign (and its padding), then a number. Positions as read.
struct Scalar {      // no initialisers: an array of them is filled only as far as it is used
  const char* sign;  // null: no sign
  const char* begin;
  const char* end;
};

// A scalar at p, then its padding; returns what follows, or null.
inline const char* scan_scalar(const char* p, const char* end, Scalar& s) {
  s.sign = nullptr;
  if (p < end && (*p == '-' || *p == '+')) {
    s.sign = p;
    p = skip_sep(p + 1, end);
    if (!p) return nullptr;
  }
  s.begin = p;
  s.end = scan_number(p, end);
  if (!s.end) return nullptr;
  return skip_sep(s.end, end);
}

// A colour form's word: its ast::ColorForm as an int, or -1.
inline int color_form(std::string_view word) {
  if (word == "rgb") return static_cast<int>(ast::ColorForm::Rgb);
  if (word == "rgbf") return static_cast<int>(ast::ColorForm::Rgbf);
  if (word == "rgbt") return static_cast<int>(ast::ColorForm::Rgbt);
  if (word == "rgbft") return static_cast<int>(ast::ColorForm::Rgbft);
  return -1;
}

inline constexpr int kMaxComponents = 16;  // a longer vector goes the general way

}  // namespace fast

struct fast_expr {
  using rule_t = fast_expr;
  using subs_t = pegtl::type_list<>;

  template <pegtl::apply_mode A, pegtl::rewind_mode M, template <typename...> class Action,
            template <typename...> class Control, typename ParseInput>
  static bool match(ParseInput& in, Builder& b) {
    if (!b.quick_exprs) return false;
    const char* const start = in.current();
    const char* const end = in.end();
    fast::Scalar parts[fast::kMaxComponents];
    int n = 0;
    const char* open = nullptr;   // the vector's '<', or null for a scalar
    const char* close = nullptr;  // its '>'
    const char* p = start;
    // `rgb`, `rgbf`, `rgbt` or `rgbft` before the operand: a colour literal.
    const char* form_end = nullptr;
    if (end - p > 3 && p[0] == 'r' && p[1] == 'g' && p[2] == 'b') {
      form_end = p + 3;
      while (form_end < end && fast::is_word(*form_end)) ++form_end;
      if (fast::color_form(std::string_view(p, static_cast<size_t>(form_end - p))) < 0) return false;
      p = fast::skip_sep(form_end, end);
      if (!p) return false;
    }
    // Each level the grammar would count: the colour literal, the vector, a signed component.
    const int levels = (form_end ? 1 : 0) + (p < end && *p == '<' ? 2 : 1);
    if (b.depth + levels > kMaxNesting) return false;
    if (p < end && *p == '<') {
      open = p;
      p = fast::skip_sep(p + 1, end);
      for (;;) {
        if (!p || n == fast::kMaxComponents) return false;
        p = fast::scan_scalar(p, end, parts[n++]);
        if (!p || p == end) return false;
        if (*p == '>') break;
        if (*p != ',') return false;  // an operator or anything else: the general way
        p = fast::skip_sep(p + 1, end);
      }
      close = p;
      p = fast::skip_sep(p + 1, end);
    } else {
      p = fast::scan_scalar(p, end, parts[n++]);
    }
    // The expression must end here: an operator or a member would continue it.
    if (!p || (p < end && (*p == '.' || *p == '*' || *p == '/' || *p == '+' || *p == '-'))) return false;
    if constexpr (A == pegtl::apply_mode::action) build(b, parts, n, start, open, close, form_end);
    in.bump(static_cast<size_t>(p - start));
    return true;
  }

 private:
  // The nodes number_text's, signed_unary's, vector_close's and color_literal's actions would
  // push (fast_expr.cpp). form_end: the end of the colour form's word, or null for none.
  static void build(Builder& b, const fast::Scalar* parts, int n, const char* start, const char* open,
                    const char* close, const char* form_end);
};

}  // namespace povc::grammar
