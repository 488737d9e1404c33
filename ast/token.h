// The grammar's output: the tokens of one file (or of one run of a large file), in order, with
// the file's structure threaded through them. POV-Ray's language is defined over its token
// stream (a macro body, or an #if branch, may open a block that another one closes), so the
// syntax tree is kept in linear form: every bracket and every structural directive holds the
// index of its partner, and the tree is walked by index. The reader (lower/) executes the
// directives while it reads the tokens; the printers (--dump-ast) show the tree.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ast/source.h"

namespace povc::ast {

enum class TokenKind : uint8_t {
  End,         // the end of the file or run: always the last token
  Number,      // `number` holds its value
  String,      // `link` indexes TokenFile::strings (escapes resolved)
  Identifier,  // a name that is not a reserved word
  Keyword,     // a reserved word: `id` is its keyword id (grammar/keywords.h)
  Punct,       // `id` is the character, or one of the two-character operators below
  Directive,   // `#word`: `id` is its directive id (grammar/keywords.h)
};

// Two-character operators, as punctuation ids past the single characters.
enum : uint16_t { kLessEqual = 256, kGreaterEqual = 257, kNotEqual = 258 };

inline constexpr uint32_t kNoLink = UINT32_MAX;

struct Token {
  TokenKind kind = TokenKind::End;
  // For a directive, the id of the directive that opened its construct (an #else's #if or
  // #switch, an #end's opener), so that the reader knows what it closes without a search.
  uint8_t opener = 0;
  uint16_t id = 0;
  uint32_t begin = 0;  // byte offsets in the source file
  uint32_t end = 0;
  // The partner: an opening bracket's closing one and back (kNoLink when the other is not in
  // the same directive body); an #if's or #elseif's next clause, an #else's or a loop's #end,
  // an #end's opener; a string's index in TokenFile::strings.
  uint32_t link = kNoLink;
  double number = 0;
};

struct TokenFile {
  std::shared_ptr<const SourceFile> source;
  uint32_t file = 0;          // the file's Diagnostics id
  std::vector<Token> tokens;  // the last one is End
  std::vector<std::string> strings;

  SourceRange range(const Token& t) const { return {file, t.begin, t.end}; }
  SourceRange range(uint32_t first, uint32_t last) const {
    return {file, tokens[first].begin, tokens[last].end};
  }
  std::string_view text(const Token& t) const { return source->text().substr(t.begin, t.end - t.begin); }
  const std::string& string(const Token& t) const { return strings[t.link]; }
};

}  // namespace povc::ast
