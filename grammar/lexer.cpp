// The lexical grammar: white space and comments, numbers, strings, words (reserved or names),
// directives and punctuation, as PEGTL rules whose actions append tokens. The rules that see
// every byte of a scene (blank runs, words, numbers) match by hand, as PEGTL custom rules.
#include "grammar/lexer.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <tao/pegtl.hpp>

#include "grammar/decimal.h"
#include "grammar/keywords.h"
#include "grammar/structure.h"

namespace povc::grammar {

namespace pegtl = tao::pegtl;

namespace {

// A lexical error stops the file: where, what, and an optional hint.
struct LexError {
  const char* at;
  std::string message;
  std::string help;
  uint32_t length = 1;
};

struct LexState {
  ast::TokenFile& out;
  const char* base;  // the start of the whole file's text: token offsets are from here
  Diagnostics& diags;
  bool ok = true;  // no non-fatal error (a number out of range) was reported

  uint32_t offset(const char* p) const { return static_cast<uint32_t>(p - base); }
  ast::Token& push(ast::TokenKind kind, const char* begin, const char* end, uint16_t id = 0) {
    ast::Token& t = out.tokens.emplace_back();
    t.kind = kind;
    t.id = id;
    t.begin = offset(begin);
    t.end = offset(end);
    return t;
  }
};

bool is_word_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_word_char(char c) { return is_word_start(c) || (c >= '0' && c <= '9'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_blank(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

const char* word_end(const char* p, const char* end) {
  while (p < end && is_word_char(*p)) ++p;
  return p;
}

// ---- rules ------------------------------------------------------------------------------------

// White space, `// ...` to the end of the line and `/* ... */` comments, any number of them.
struct sep {
  using rule_t = sep;
  using subs_t = pegtl::type_list<>;

  template <pegtl::apply_mode, pegtl::rewind_mode, template <typename...> class, template <typename...> class,
            typename ParseInput, typename... States>
  static bool match(ParseInput& in, States&&...) {
    const char* p = in.current();
    const char* const end = in.end();
    while (p < end) {
      if (is_blank(*p)) {
        ++p;
      } else if (*p == '/' && p + 1 < end && p[1] == '/') {
        while (p < end && *p != '\n') ++p;
      } else if (*p == '/' && p + 1 < end && p[1] == '*') {
        bool nested = false;
        const char* after = detail::block_comment_end(p, end, nested);
        if (!after) {
          throw LexError{p, "unterminated comment: this '/*' is never closed by '*/'",
                         nested ? "comments nest: each '/*' inside a comment needs its own '*/'" : "", 2};
        }
        p = after;
      } else {
        break;
      }
    }
    in.bump(static_cast<size_t>(p - in.current()));
    return true;
  }
};

// A word: a reserved word, or a name.
struct word {
  using rule_t = word;
  using subs_t = pegtl::type_list<>;

  template <pegtl::apply_mode, pegtl::rewind_mode, template <typename...> class, template <typename...> class,
            typename ParseInput>
  static bool match(ParseInput& in, LexState& st) {
    const char* p = in.current();
    if (p == in.end() || !is_word_start(*p)) return false;
    const char* q = word_end(p + 1, in.end());
    const std::string_view w(p, static_cast<size_t>(q - p));
    if (auto id = find_keyword(w)) {
      st.push(ast::TokenKind::Keyword, p, q, *id);
    } else {
      st.push(ast::TokenKind::Identifier, p, q);
    }
    in.bump(w.size());
    return true;
  }
};

// A number: `1`, `.5`, `1.`, `2.5e-3`, `1E3` (its sign is an operator). One run into letters
// (`12abc`, `1e`, `1.x`) is an error.
struct number {
  using rule_t = number;
  using subs_t = pegtl::type_list<>;

  template <pegtl::apply_mode, pegtl::rewind_mode, template <typename...> class, template <typename...> class,
            typename ParseInput>
  static bool match(ParseInput& in, LexState& st) {
    const char* const begin = in.current();
    const char* const end = in.end();
    const char* p = begin;
    while (p < end && is_digit(*p)) ++p;
    const bool leading = p > begin;
    if (p < end && *p == '.') {
      const char* q = p + 1;
      while (q < end && is_digit(*q)) ++q;
      if (!leading && q == p + 1) return false;  // a lone '.': punctuation
      p = q;
    } else if (!leading) {
      return false;
    }
    if (p < end && (*p == 'e' || *p == 'E')) {
      const char* q = p + 1;
      if (q < end && (*q == '+' || *q == '-')) ++q;
      if (q < end && is_digit(*q)) {
        while (q < end && is_digit(*q)) ++q;
        p = q;
      }
    }
    if (p < end && is_word_char(*p)) {
      const char* bad = word_end(p, end);
      throw LexError{begin, fmt::format("malformed number '{}'", std::string_view(begin, bad - begin)),
                     "numbers are written like 1, .5, 1., 2.5e-3 or 1E3", static_cast<uint32_t>(bad - begin)};
    }
    const std::string_view text(begin, static_cast<size_t>(p - begin));
    double value = 0;
    const auto [ptr, ec] = read_decimal(text, value);
    if (ec == std::errc::result_out_of_range) {
      // from_chars does not say which way it went out of range; strtod does.
      const std::string copy(text);
      value = std::strtod(copy.c_str(), nullptr);
      if (std::isinf(value)) {
        st.diags
            .error({st.out.file, st.offset(begin), st.offset(p)},
                   fmt::format("number '{}' does not fit in a double", copy))
            .with_help("the largest number is about 1.8e308");
        st.ok = false;
        value = 0;
      }
    }
    st.push(ast::TokenKind::Number, begin, p).number = value;
    in.bump(text.size());
    return true;
  }
};

// A string literal, its escapes resolved (POV-Ray's: \a \b \f \n \r \t \v \0 \\ \' \" and
// \uNNNN). It may run over several lines.
struct string_literal {
  using rule_t = string_literal;
  using subs_t = pegtl::type_list<>;

  template <pegtl::apply_mode, pegtl::rewind_mode, template <typename...> class, template <typename...> class,
            typename ParseInput>
  static bool match(ParseInput& in, LexState& st) {
    const char* const begin = in.current();
    const char* const end = in.end();
    if (begin == end || *begin != '"') return false;
    std::string value;
    const char* p = begin + 1;
    for (;;) {
      if (p == end) throw LexError{begin, "unterminated string: this '\"' is never closed", ""};
      const char c = *p;
      if (c == '"') break;
      if (c != '\\') {
        value += c;
        ++p;
        continue;
      }
      if (p + 1 == end) throw LexError{begin, "unterminated string: this '\"' is never closed", ""};
      const char e = p[1];
      p += 2;
      switch (e) {
        case 'a': value += '\a'; break;
        case 'b': value += '\b'; break;
        case 'f': value += '\f'; break;
        case 'n': value += '\n'; break;
        case 'r': value += '\r'; break;
        case 't': value += '\t'; break;
        case 'v': value += '\v'; break;
        case '0': value += '\0'; break;
        case '\\': value += '\\'; break;
        case '\'': value += '\''; break;
        case '"': value += '"'; break;
        case 'u': {
          unsigned code = 0;
          for (int i = 0; i < 4; ++i, ++p) {
            const char h = p < end ? *p : '\0';
            const int d = is_digit(h)              ? h - '0'
                          : (h >= 'a' && h <= 'f') ? h - 'a' + 10
                          : (h >= 'A' && h <= 'F') ? h - 'A' + 10
                                                   : -1;
            if (d < 0) {
              throw LexError{p - 2 - i, "'\\u' must be followed by four hexadecimal digits", "", 2};
            }
            code = code * 16 + static_cast<unsigned>(d);
          }
          append_utf8(value, code);
          break;
        }
        default:
          throw LexError{
              p - 2, fmt::format("unknown escape '\\{}' in a string", e),
              "write '\\\\' for a backslash (a Windows path: \"C:\\\\fonts\\\\a.ttf\", or use '/')", 2};
      }
    }
    ++p;
    ast::Token& t = st.push(ast::TokenKind::String, begin, p);
    t.link = static_cast<uint32_t>(st.out.strings.size());
    st.out.strings.push_back(std::move(value));
    in.bump(static_cast<size_t>(p - begin));
    return true;
  }

  static void append_utf8(std::string& out, unsigned c) {
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else if (c < 0x800) {
      out += static_cast<char>(0xc0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3f));
    } else {
      out += static_cast<char>(0xe0 | (c >> 12));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3f));
      out += static_cast<char>(0x80 | (c & 0x3f));
    }
  }
};

// `#word`, with optional blanks after the '#'.
struct directive {
  using rule_t = directive;
  using subs_t = pegtl::type_list<>;

  template <pegtl::apply_mode, pegtl::rewind_mode, template <typename...> class, template <typename...> class,
            typename ParseInput>
  static bool match(ParseInput& in, LexState& st) {
    const char* const begin = in.current();
    const char* const end = in.end();
    if (begin == end || *begin != '#') return false;
    const char* p = begin + 1;
    while (p < end && (*p == ' ' || *p == '\t')) ++p;
    const char* q = word_end(p, end);
    if (q == p) {
      // POV-Ray passes over a '#' that starts no directive.
      st.diags
          .warning({st.out.file, st.offset(begin), st.offset(begin) + 1},
                   "a '#' without a directive is ignored")
          .with_help("directives are written #declare, #if, #include ...");
      in.bump(1);
      return true;
    }
    const std::string_view w(p, static_cast<size_t>(q - p));
    const auto id = find_directive(w);
    if (!id) {
      std::string help;
      if (auto k = nearest_keyword(w, all_directives())) help = fmt::format("did you mean '#{}'?", *k);
      throw LexError{begin, fmt::format("unknown directive '#{}'", w), help,
                     static_cast<uint32_t>(q - begin)};
    }
    st.push(ast::TokenKind::Directive, begin, q, *id);
    in.bump(static_cast<size_t>(q - begin));
    return true;
  }
};

// Punctuation: the two-character operators first.
struct punctuation {
  using rule_t = punctuation;
  using subs_t = pegtl::type_list<>;

  template <pegtl::apply_mode, pegtl::rewind_mode, template <typename...> class, template <typename...> class,
            typename ParseInput>
  static bool match(ParseInput& in, LexState& st) {
    const char* const p = in.current();
    if (p == in.end()) return false;
    if (p + 1 < in.end() && p[1] == '=' && (*p == '<' || *p == '>' || *p == '!')) {
      const uint16_t id = *p == '<' ? ast::kLessEqual : *p == '>' ? ast::kGreaterEqual : ast::kNotEqual;
      st.push(ast::TokenKind::Punct, p, p + 2, id);
      in.bump(2);
      return true;
    }
    switch (*p) {
      case '{':
      case '}':
      case '(':
      case ')':
      case '[':
      case ']':
      case '<':
      case '>':
      case ',':
      case ';':
      case '=':
      case '+':
      case '-':
      case '*':
      case '/':
      case '.':
      case '?':
      case ':':
      case '!':
      case '&':
      case '|':
        st.push(ast::TokenKind::Punct, p, p + 1, static_cast<uint16_t>(*p));
        in.bump(1);
        return true;
      default: return false;
    }
  }
};

// Anything else is an error: a byte that starts no token.
struct stray {
  using rule_t = stray;
  using subs_t = pegtl::type_list<>;

  template <pegtl::apply_mode, pegtl::rewind_mode, template <typename...> class, template <typename...> class,
            typename ParseInput>
  static bool match(ParseInput& in, LexState&) {
    const char* p = in.current();
    if (p == in.end()) return false;
    const auto c = static_cast<unsigned char>(*p);
    if (c < 0x20 || c >= 0x7f) throw LexError{p, fmt::format("unexpected byte 0x{:02x}", c), ""};
    throw LexError{p, fmt::format("unexpected character '{}'", static_cast<char>(c)), ""};
  }
};

// One token, its rule chosen by its first byte: the same as trying word, number, string_literal,
// directive, punctuation and stray in turn (their first bytes do not overlap, but for '.', which
// starts a number only before a digit), without trying each.
struct token {
  using rule_t = token;
  using subs_t = pegtl::type_list<word, number, string_literal, directive, punctuation, stray>;

  template <pegtl::apply_mode A, pegtl::rewind_mode M, template <typename...> class Action,
            template <typename...> class Control, typename ParseInput>
  static bool match(ParseInput& in, LexState& st) {
    if (in.empty()) return false;
    const char c = in.peek_char();
    if (is_word_start(c)) return word::match<A, M, Action, Control>(in, st);
    if (is_digit(c) || (c == '.' && in.size(2) >= 2 && is_digit(in.peek_char(1))))
      return number::match<A, M, Action, Control>(in, st);
    if (c == '"') return string_literal::match<A, M, Action, Control>(in, st);
    if (c == '#') return directive::match<A, M, Action, Control>(in, st);
    return punctuation::match<A, M, Action, Control>(in, st) || stray::match<A, M, Action, Control>(in, st);
  }
};
struct tokens : pegtl::seq<sep, pegtl::star<token, sep>, pegtl::eof> {};

}  // namespace

std::shared_ptr<const ast::TokenFile> lex(std::shared_ptr<const SourceFile> source, uint32_t file_id,
                                          const char* begin, const char* end, Diagnostics& diags) {
  auto out = std::make_shared<ast::TokenFile>();
  out->source = source;
  out->file = file_id;
  const char* const base = source->text().data();
  // A scene has about one token in four bytes of text; growing by doubling copies them again.
  out->tokens.reserve(static_cast<size_t>(end - begin) / 4 + 16);
  if (begin == base && end - begin >= 3 && std::string_view(begin, 3) == "\xEF\xBB\xBF") begin += 3;
  LexState st{*out, base, diags};
  pegtl::memory_input<pegtl::tracking_mode::lazy> in(begin, end, source->path());
  try {
    pegtl::parse<tokens>(in, st);
  } catch (const LexError& e) {
    Diagnostic& d = diags.error({file_id, st.offset(e.at), st.offset(e.at) + e.length}, e.message);
    if (!e.help.empty()) d.with_help(e.help);
    const std::string_view head = source->text().substr(0, 4096);
    if (e.message.starts_with("unexpected byte") && head.find('\0') != std::string_view::npos)
      d.with_help("this file looks binary, not like a POV-Ray scene");
    return nullptr;
  }
  ast::Token& last = out->tokens.emplace_back();
  last.kind = ast::TokenKind::End;
  last.begin = last.end = st.offset(end);
  if (!link_structure(*out, diags) || !st.ok) return nullptr;
  return out;
}

std::shared_ptr<const ast::TokenFile> lex_file(std::shared_ptr<const SourceFile> source, uint32_t file_id,
                                               Diagnostics& diags) {
  const char* begin = source->text().data();
  const char* end = begin + source->text().size();
  return lex(std::move(source), file_id, begin, end, diags);
}

namespace detail {

const char* block_comment_end(const char* p, const char* end, bool& nested) {
  size_t depth = 1;
  p += 2;
  while (p < end && depth > 0) {
    if (p + 1 < end && p[0] == '/' && p[1] == '*') {
      ++depth;
      nested = true;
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

}  // namespace detail

}  // namespace povc::grammar
