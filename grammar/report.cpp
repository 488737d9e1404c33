#include "grammar/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "grammar/keywords.h"

namespace povc::grammar {

namespace {

enum class TokenKind { End, Word, Number, Byte, Punct };

struct Token {
  TokenKind kind;
  uint32_t begin, end;
  std::string_view text;
};

bool word_char(unsigned char c) { return std::isalnum(c) || c == '_'; }

Token token_at(std::string_view text, uint32_t at) {
  const auto size = static_cast<uint32_t>(text.size());
  if (at >= size) {
    // Point just past the last token rather than at trailing blank lines.
    uint32_t e = size;
    while (e > 0 && std::isspace(static_cast<unsigned char>(text[e - 1]))) --e;
    return {TokenKind::End, e, e, {}};
  }
  const auto c = static_cast<unsigned char>(text[at]);
  uint32_t e = at + 1;
  TokenKind kind = TokenKind::Punct;
  if (std::isalpha(c) || c == '_') {
    while (e < size && word_char(static_cast<unsigned char>(text[e]))) ++e;
    kind = TokenKind::Word;
  } else if (std::isdigit(c) ||
             (c == '.' && at + 1 < size && std::isdigit(static_cast<unsigned char>(text[at + 1])))) {
    // Digits, letters and '.', and an exponent's sign (`2.5e-3`).
    while (e < size && (word_char(static_cast<unsigned char>(text[e])) || text[e] == '.' ||
                        ((text[e] == '-' || text[e] == '+') && (text[e - 1] == 'e' || text[e - 1] == 'E') &&
                         e + 1 < size && std::isdigit(static_cast<unsigned char>(text[e + 1]))))) {
      ++e;
    }
    kind = TokenKind::Number;
  } else if (c < 0x20 || c >= 0x7f) {
    kind = TokenKind::Byte;
  } else if (c == '/' && at + 1 < size && text[at + 1] == '*') {
    e = at + 2;  // a comment opener
  }
  return {kind, at, e, std::string_view(text).substr(at, e - at)};
}

bool contains(std::span<const std::string_view> list, std::string_view w) {
  return std::find(list.begin(), list.end(), w) != list.end();
}

// Where a keyword that is not allowed here does belong, if that is a common slip.
const char* belongs_hint(std::string_view w) {
  if (contains(keywords::kFinish, w)) return "'{}' is a finish item: write it inside finish {{ ... }}";
  if (contains(keywords::kColor, w))
    return "colours go inside pigment {{ ... }}, as in pigment {{ color rgb <1, 0, 0> }}";
  if (contains(keywords::kObjectModifier, w))
    return "'{}' modifies an object: write it inside the object's braces";
  if (w == "open") return "'open' applies only to a cylinder or a cone";
  if (contains(keywords::kStatement, w)) return "'{}' starts a statement of its own: close this block first";
  return nullptr;
}

std::string place(const ErrorInfo& info) {
  return info.context ? fmt::format("in {}", info.context) : std::string("at top level");
}

}  // namespace

void report_syntax_error(const SyntaxError& error, const std::vector<OpenBracket>& open,
                         const SourceFile& file, uint32_t file_id, Diagnostics& diags) {
  const ErrorInfo& info = *error.info;
  const Token tok = token_at(file.text(), error.offset);
  SourceRange where{file_id, tok.begin, tok.end};
  std::string expected = info.context ? fmt::format(fmt::runtime(info.message), info.context) : info.message;
  const bool is_directive = info.context && std::string_view(info.context) == "directive";
  const bool is_function = info.context && std::string_view(info.context) == "function";
  const bool is_number = info.context && std::string_view(info.context) == "number";

  std::string message;
  std::vector<std::string> help;
  if (tok.kind == TokenKind::End) {
    message = "unexpected end of file: " + expected;
  } else if (tok.kind == TokenKind::Byte) {
    message = fmt::format("unexpected byte 0x{:02x}: {}", static_cast<unsigned char>(tok.text[0]), expected);
    const std::string_view head = std::string_view(file.text()).substr(0, 4096);
    if (head.find('\0') != std::string_view::npos)
      help.push_back("this file looks binary, not like a POV-Ray scene");
  } else if (tok.kind == TokenKind::Word && !info.keywords.empty()) {
    const std::string w(tok.text);
    if (contains(keywords::kLater, w)) {
      message = fmt::format("'{}{}' is not supported by povc yet", is_directive ? "#" : "", w);
      help.push_back("povc reads the subset of the POV-Ray language listed in its README");
    } else if (is_directive) {
      message = fmt::format("unknown directive '#{}'", w);
      if (auto k = nearest_keyword(w, keywords::kDirective)) {
        help.push_back(fmt::format("did you mean '#{}'?", *k));
      } else if (auto later = nearest_keyword(w, keywords::kLaterDirective)) {
        help.push_back(fmt::format("did you mean '#{}'? (povc does not support it yet)", *later));
      }
    } else if (is_function) {
      message = fmt::format("unknown function '{}'", w);
      if (auto k = nearest_keyword(w, info.keywords)) {
        help.push_back(fmt::format("did you mean '{}'?", *k));
      } else {
        std::string list;
        for (auto k : info.keywords) list += (list.empty() ? "" : ", ") + std::string(k);
        help.push_back(fmt::format("the functions are {}", list));
      }
    } else if (contains(info.keywords, w)) {
      // A keyword of this block, but not at this point (a second colour in a background).
      message = fmt::format("unexpected '{}' {}: {}", w, place(info), expected);
    } else if (is_reserved(w)) {
      message = fmt::format("'{}' is not allowed {}", w, place(info));
      if (const char* hint = belongs_hint(w)) help.push_back(fmt::format(fmt::runtime(hint), w));
    } else if (auto k = nearest_keyword(w, info.keywords)) {
      message = fmt::format("unknown keyword '{}' {}", w, place(info));
      help.push_back(fmt::format("did you mean '{}'?", *k));
    } else if (!info.context) {
      message = fmt::format("unexpected name '{}' at top level: {}", w, expected);
      help.push_back(fmt::format("to place a declared object, write object {{ {} }}", w));
    } else {
      message = fmt::format("unknown keyword '{}' {}", w, place(info));
      std::string list;
      for (auto k : info.keywords) list += (list.empty() ? "" : ", ") + std::string(k);
      help.push_back(fmt::format("allowed here: {}", list));
    }
  } else if (is_number) {
    message = fmt::format("malformed number '{}'", tok.text);
  } else if (open.empty() && tok.text == "}") {
    message = "unexpected '}' at top level: there is no open block to close";
  } else {
    message = expected;
  }
  if (info.help) help.push_back(info.help);
  // A directive is shown from its '#' (`# declare` may have white space after the '#').
  if (is_directive && tok.kind == TokenKind::Word) {
    uint32_t hash = tok.begin;
    while (hash > 0 && std::isspace(static_cast<unsigned char>(file.text()[hash - 1]))) --hash;
    if (hash > 0 && file.text()[hash - 1] == '#') where.begin = hash - 1;
  }

  Diagnostic& d = diags.error(where, message);
  for (auto& h : help) d.with_help(h);
  // Point at the bracket this error leaves open: at the end of the file, or when a closing
  // bracket was what was missing (before another token, or before the next statement).
  if (!open.empty()) {
    const OpenBracket& o = open.back();
    const bool next_statement = tok.kind == TokenKind::Word && contains(keywords::kStatement, tok.text);
    if (tok.kind == TokenKind::End || (info.closes && (tok.kind != TokenKind::Word || next_statement))) {
      const SourceRange at{file_id, o.offset, o.offset + 1};
      if (o.bracket == '{' && o.context) {
        d.with_note(at, fmt::format("the {} was opened here", o.context));
      } else {
        d.with_note(at, fmt::format("to match this '{}'", o.bracket));
      }
    }
  }
}

}  // namespace povc::grammar
