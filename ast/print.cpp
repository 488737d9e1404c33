// Both forms of --dump-ast walk the linked tokens the same way (TreeWalk), so they cannot
// drift apart: a block is a word followed by a '{' that has its '}'; a structural directive's
// body runs to its next clause; any other tokens are leaves.
#include <fmt/format.h>

#include "ast/printer.h"

namespace povc::ast {

namespace {

bool is_structural(const Token& t, const TokenFile& f) {
  if (t.kind != TokenKind::Directive) return false;
  const std::string_view w = f.text(t);
  // The directive's word is its text after '#' and any blanks.
  const std::string_view word = w.substr(w.find_first_not_of("# \t"));
  return word == "if" || word == "ifdef" || word == "ifndef" || word == "elseif" || word == "else" ||
         word == "while" || word == "for" || word == "switch" || word == "case" || word == "range" ||
         word == "macro";
}

bool is_end(const Token& t, const TokenFile& f) {
  if (t.kind != TokenKind::Directive) return false;
  const std::string_view w = f.text(t);
  return w.substr(w.find_first_not_of("# \t")) == "end";
}

bool opens_block(const TokenFile& f, uint32_t i) {
  const Token& t = f.tokens[i];
  return t.kind == TokenKind::Punct && t.id == '{' && t.link != kNoLink;
}

// Calls the visitor for the nodes of tokens [begin, end): leaf(i), block(word, open) ...
// children ... block_end(), directive(i) ... body ... directive_end().
template <class Visitor>
void walk(const TokenFile& f, uint32_t begin, uint32_t end, Visitor& v) {
  uint32_t i = begin;
  while (i < end && f.tokens[i].kind != TokenKind::End) {
    const Token& t = f.tokens[i];
    const bool word = t.kind == TokenKind::Keyword || t.kind == TokenKind::Identifier;
    if (word && i + 1 < end && opens_block(f, i + 1)) {
      v.block(i, i + 1);
      walk(f, i + 2, f.tokens[i + 1].link, v);
      v.block_end();
      i = f.tokens[i + 1].link + 1;
    } else if (opens_block(f, i)) {
      v.block(kNoLink, i);
      walk(f, i + 1, t.link, v);
      v.block_end();
      i = t.link + 1;
    } else if (is_structural(t, f) && t.link != kNoLink && t.link < end) {
      v.directive(i);
      walk(f, i + 1, t.link, v);
      v.directive_end();
      i = t.link;  // the next clause, or the #end
    } else {
      v.leaf(i, is_end(t, f));
      ++i;
    }
  }
}

class TextPrinter {
 public:
  explicit TextPrinter(const TokenFile& f) : f_(f) {}

  void leaf(uint32_t i, bool end_directive) {
    const Token& t = f_.tokens[i];
    const uint32_t line = f_.source->locate(t.begin).line;
    // Tokens stay on one output line while they are on one source line, and a directive
    // (#declare, #end ...) starts a line of its own.
    if (!group_.empty() && (line != group_line_ || t.kind == TokenKind::Directive || end_directive)) flush();
    if (group_.empty()) {
      group_begin_ = t.begin;
      group_line_ = line;
    } else {
      group_ += ' ';
    }
    group_ += f_.text(t);
  }
  void block(uint32_t word, uint32_t open) {
    flush();
    const uint32_t at = word == kNoLink ? f_.tokens[open].begin : f_.tokens[word].begin;
    line(fmt::format("{}{{}}", word == kNoLink ? std::string() : std::string(f_.text(f_.tokens[word])) + " "),
         at);
    ++depth_;
  }
  void block_end() {
    flush();
    --depth_;
  }
  void directive(uint32_t i) {
    flush();
    line(std::string(f_.text(f_.tokens[i])), f_.tokens[i].begin);
    ++depth_;
  }
  void directive_end() {
    flush();
    --depth_;
  }

  std::string take() {
    flush();
    return std::move(out_);
  }

 private:
  void flush() {
    if (group_.empty()) return;
    line(group_, group_begin_);
    group_.clear();
  }
  void line(const std::string& text, uint32_t at) {
    const LineCol lc = f_.source->locate(at);
    out_ += fmt::format("{:{}}{} @{}:{}\n", "", 2 * depth_ + 2, text, lc.line, lc.col);
  }

  const TokenFile& f_;
  std::string out_, group_;
  uint32_t group_begin_ = 0, group_line_ = 0;
  int depth_ = 0;
};

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          out += fmt::format("\\u{:04x}", c);
        } else {
          out.push_back(static_cast<char>(c));
        }
    }
  }
  return out + "\"";
}

const char* kind_name(TokenKind k) {
  switch (k) {
    case TokenKind::End: return "end";
    case TokenKind::Number: return "number";
    case TokenKind::String: return "string";
    case TokenKind::Identifier: return "identifier";
    case TokenKind::Keyword: return "keyword";
    case TokenKind::Punct: return "punct";
    case TokenKind::Directive: return "directive";
  }
  return "token";
}

class JsonPrinter {
 public:
  explicit JsonPrinter(const TokenFile& f) : f_(f) {}

  void leaf(uint32_t i, bool) {
    const Token& t = f_.tokens[i];
    item();
    out_ += fmt::format(R"({{"kind": "{}", "loc": {}, "text": {})", kind_name(t.kind), loc(t.begin, t.end),
                        quoted(f_.text(t)));
    if (t.kind == TokenKind::Number) out_ += fmt::format(R"(, "value": {})", t.number);
    if (t.kind == TokenKind::String) out_ += fmt::format(R"(, "value": {})", quoted(f_.string(t)));
    out_ += '}';
  }
  void block(uint32_t word, uint32_t open) {
    item();
    const uint32_t begin = word == kNoLink ? f_.tokens[open].begin : f_.tokens[word].begin;
    const uint32_t end = f_.tokens[f_.tokens[open].link].end;
    out_ += fmt::format(R"({{"kind": "block", "loc": {})", loc(begin, end));
    if (word != kNoLink) out_ += fmt::format(R"(, "keyword": {})", quoted(f_.text(f_.tokens[word])));
    open_children();
  }
  void block_end() { close_children(); }
  void directive(uint32_t i) {
    item();
    const Token& t = f_.tokens[i];
    out_ += fmt::format(R"({{"kind": "directive", "loc": {}, "text": {})", loc(t.begin, t.end),
                        quoted(f_.text(t)));
    open_children();
  }
  void directive_end() { close_children(); }

  std::string take(const std::string& path) {
    return fmt::format("{{\"kind\": \"file\", \"path\": {}, \"children\": [{}\n]}}\n", quoted(path), out_);
  }

 private:
  void item() {
    if (!first_) out_ += ',';
    first_ = false;
    out_ += fmt::format("\n{:{}}", "", 2 * depth_ + 2);
  }
  void open_children() {
    out_ += R"(, "children": [)";
    ++depth_;
    first_ = true;
  }
  void close_children() {
    --depth_;
    if (!first_) out_ += fmt::format("\n{:{}}", "", 2 * depth_ + 2);
    out_ += "]}";
    first_ = false;
  }
  std::string loc(uint32_t begin, uint32_t end) const {
    const LineCol b = f_.source->locate(begin), e = f_.source->locate(end);
    return fmt::format(R"({{"begin": "{}:{}", "end": "{}:{}"}})", b.line, b.col, e.line, e.col);
  }

  const TokenFile& f_;
  std::string out_;
  int depth_ = 0;
  bool first_ = true;
};

}  // namespace

std::string print_text(const TokenFile& file) {
  TextPrinter p(file);
  walk(file, 0, static_cast<uint32_t>(file.tokens.size()), p);
  return std::string(file.source->path()) + "\n" + p.take();
}

std::string print_json(const TokenFile& file) {
  JsonPrinter p(file);
  walk(file, 0, static_cast<uint32_t>(file.tokens.size()), p);
  return p.take(file.source->path());
}

}  // namespace povc::ast
