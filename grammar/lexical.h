// Lexical rules: white space and comments, numbers, names, keywords as whole words, punctuation.
// Every token rule is `padded<R>`: R, then any white space, so actions on R see the token alone.
#pragma once

#include <tao/pegtl.hpp>

#include "grammar/keywords.h"
#include "grammar/syntax_error.h"

namespace povc::grammar {

namespace pegtl = tao::pegtl;

// The end of the block comment opening at `p` ("/*"): just past its "*/", or null if it is
// never closed. Comments nest (POV-Ray allows `/* /* */ */`); scanned in a loop, not by
// recursion, so deep nesting cannot exhaust the stack. `nested` tells whether a "/*" was inside.
inline const char* block_comment_end(const char* p, const char* end, bool* nested = nullptr) {
  size_t depth = 1;
  p += 2;
  while (p < end && depth > 0) {
    if (p + 1 < end && p[0] == '/' && p[1] == '*') {
      ++depth;
      if (nested) *nested = true;
      p += 2;
    } else if (p + 1 < end && p[0] == '*' && p[1] == '/') {
      --depth;
      p += 2;
    } else {
      ++p;
    }
  }
  return depth > 0 ? nullptr : p;
}

// A block comment; an unterminated one is an error.
struct block_comment {
  using rule_t = block_comment;
  using subs_t = pegtl::type_list<>;
  static const ErrorInfo unterminated;
  static const ErrorInfo unterminated_nested;  // one with a '/*' inside it

  template <typename ParseInput>
  static bool match(ParseInput& in) {
    if (in.size(2) < 2 || in.peek_char(0) != '/' || in.peek_char(1) != '*') return false;
    bool nested = false;
    const char* after = block_comment_end(in.current(), in.end(), &nested);
    if (!after) throw SyntaxError{in.current(), nested ? &unterminated_nested : &unterminated};
    in.bump(static_cast<size_t>(after - in.current()));
    return true;
  }
};

struct line_comment : pegtl::seq<pegtl::two<'/'>, pegtl::until<pegtl::sor<pegtl::eol, pegtl::eof>>> {};
struct sep : pegtl::star<pegtl::sor<pegtl::plus<pegtl::space>, line_comment, block_comment>> {};

template <typename R>
struct padded : pegtl::seq<R, sep> {};

template <char C>
struct punct : padded<pegtl::one<C>> {};

struct comma : punct<','> {};
struct semicolon : punct<';'> {};

// A word [A-Za-z_][A-Za-z0-9_]*: a name when it is not a reserved word, else a reserved word.
template <bool Reserved>
struct word_text {
  using rule_t = word_text;
  using subs_t = pegtl::type_list<>;

  template <typename ParseInput>
  static bool match(ParseInput& in) {
    const char* p = in.current();
    const char* end = in.end();
    if (p == end || !(std::isalpha(static_cast<unsigned char>(*p)) || *p == '_')) return false;
    const char* q = p + 1;
    while (q < end && (std::isalnum(static_cast<unsigned char>(*q)) || *q == '_')) ++q;
    if (is_reserved(std::string_view(p, static_cast<size_t>(q - p))) != Reserved) return false;
    in.bump(static_cast<size_t>(q - p));
    return true;
  }
};
struct identifier_text : word_text<false> {};
struct reserved_word : word_text<true> {};
struct identifier : padded<identifier_text> {};

// Numbers: `1`, `.5`, `1.`, `2.5e-3`, `1E3`. The sign is a unary operator. fast_expr.h reads the
// same numbers (and `sep`) by hand: a change here needs the same change there (its tests compare
// the two).
struct digits : pegtl::plus<pegtl::digit> {};
struct exponent : pegtl::seq<pegtl::one<'e', 'E'>, pegtl::opt<pegtl::one<'+', '-'>>, digits> {};
struct number_digits
    : pegtl::seq<pegtl::sor<pegtl::seq<digits, pegtl::opt<pegtl::one<'.'>, pegtl::opt<digits>>>,
                            pegtl::seq<pegtl::one<'.'>, digits>>,
                 pegtl::opt<exponent>> {};
struct number_text : pegtl::seq<number_digits, pegtl::not_at<pegtl::identifier_other>> {};
// A number run into letters (`12abc`, `1e`, `1.x`): reported as a malformed number (errors.h).
struct malformed_number : pegtl::failure {};
struct bad_number : pegtl::seq<pegtl::at<number_digits, pegtl::identifier_other>, malformed_number> {};
struct number : padded<number_text> {};

// A keyword as a whole word: `sphere` does not match the start of `spheres`.
#define POVC_KW(name, word)                        \
  struct name##_word : TAO_PEGTL_KEYWORD(word) {}; \
  struct name : padded<name##_word> {              \
    static constexpr const char* text = word;      \
  }

}  // namespace povc::grammar
