// #fopen, #fclose, #read and #write, with a rule a user can trust: a scene reads only from its
// own folder, the library paths and --allow-io's folders, and writes only beside the output
// image or in --allow-io's folders.
#include <fmt/format.h>

#include <filesystem>

#include "grammar/keywords.h"
#include "grammar/lexer.h"
#include "lower/files.h"
#include "lower/interp.h"

namespace povc::lower {

using grammar::kw;
namespace fs = std::filesystem;

void Interpreter::run_fopen() {
  const Tok hash = take_directive();
  const Tok handle = next();
  if (!handle.is(ast::TokenKind::Identifier))
    fail(handle.range,
         fmt::format("expected the name of a file handle after '#fopen' but found {}", describe(handle)),
         "#fopen Handle \"file name\" read | write | append");
  const Tok name_tok = peek();
  const std::string name = builtins::to_c_string(read_string("the name of the file to open (a string)"));
  const Tok mode = next();
  if (!mode.is_kw(kw("read")) && !mode.is_kw(kw("write")) && !mode.is_kw(kw("append")))
    fail(mode.range,
         fmt::format("expected read, write or append after the file name but found {}", describe(mode)));
  const std::string key(handle.text);
  if (open_files_.count(key)) fail(handle.range, fmt::format("the file handle '{}' is already open", key));
  const fs::path scene_folder = fs::path(diags_.file(frames_.front().file->file).path()).parent_path();
  OpenFile f;
  if (mode.is_kw(kw("read"))) {
    std::vector<fs::path> tried;
    auto path = find_include(name, diags_.file(frames_.back().file->file).path(), options_, tried);
    if (!path) fail(name_tok.range, fmt::format("cannot find the file '{}' to read", name));
    if (!may_read(*path, scene_folder, options_)) {
      fail(name_tok.range, fmt::format("povc does not let a scene read '{}'", path->string()),
           "a scene reads from its own folder and the library paths; --allow-io DIR adds a folder");
    }
    std::string problem;
    auto source = read_file(path->string(), problem);
    if (!source) fail(name_tok.range, fmt::format("cannot read '{}': {}", path->string(), problem));
    const uint32_t id = diags_.add_file(source);
    f.tokens = grammar::lex_file(source, id, diags_);
    if (!f.tokens) throw StatementFailed{};
    f.path = path->string();
    inputs_.push_back(*path);
  } else {
    fs::path path = fs::path(name).is_absolute() ? fs::path(name) : options_.output_folder / name;
    if (!may_write(path, options_)) {
      fail(name_tok.range, fmt::format("povc does not let a scene write '{}'", path.string()),
           "a scene writes beside the output image; --allow-io DIR adds a folder");
    }
    std::vector<fs::path> read_so_far = inputs_;
    read_so_far.emplace_back(diags_.file(frames_.front().file->file).path());  // the scene itself
    for (const fs::path& input : read_so_far) {
      std::error_code ec;
      if (fs::equivalent(input, path, ec))
        fail(name_tok.range,
             fmt::format("'{}' is a file this scene reads; povc does not let the scene overwrite it",
                         path.string()));
    }
    f.writing = true;
    f.path = path.string();
    f.out = std::make_unique<std::ofstream>(path, mode.is_kw(kw("append")) ? std::ios::app : std::ios::trunc);
    if (!*f.out) fail(name_tok.range, fmt::format("cannot open '{}' for writing", path.string()));
  }
  open_files_.emplace(key, std::move(f));
  Symbol s;
  s.kind = Kind::File;
  s.declared = handle.range;
  symbols_.declare(handle.text, s, false);  // a file handle is global
  (void)hash;
}

void Interpreter::run_fclose() {
  take_directive();
  const Tok handle = next();
  auto it = open_files_.find(std::string(handle.text));
  if (it == open_files_.end()) {
    // POV-Ray closes a file read to its end itself: closing it again is no error.
    return;
  }
  if (it->second.out) it->second.out->close();
  open_files_.erase(it);
  symbols_.undef(handle.text);
}

void Interpreter::run_read() {
  const Tok hash = take_directive();
  expect_punct('(', "expected '(' after '#read': #read (Handle, Name, ...)");
  const Tok handle = next();
  auto it = open_files_.find(std::string(handle.text));
  if (it == open_files_.end() || it->second.writing)
    fail(handle.range, fmt::format("'{}' is not a file opened for reading", handle.text));
  OpenFile& f = it->second;
  const auto& t = f.tokens->tokens;
  bool at_end = false;
  // The commas between the names are optional, as in POV-Ray.
  while (accept_punct(',') || peek().is(ast::TokenKind::Identifier)) {
    const Tok var = next();
    if (!var.is(ast::TokenKind::Identifier))
      fail(var.range,
           fmt::format("expected the name of a variable to read into but found {}", describe(var)));
    // The next item of the file: a string, a number (with its sign) or a vector literal.
    auto punct = [&](uint32_t i, char c) { return t[i].kind == ast::TokenKind::Punct && t[i].id == c; };
    if (f.pos < t.size() && punct(f.pos, ',')) ++f.pos;
    if (t[f.pos].kind == ast::TokenKind::End) {
      at_end = true;
      break;
    }
    Symbol value;
    value.declared = var.range;
    auto number = [&]() -> double {
      double sign = 1;
      while (punct(f.pos, '-') || punct(f.pos, '+')) sign *= punct(f.pos++, '-') ? -1 : 1;
      if (t[f.pos].kind != ast::TokenKind::Number)
        fail(f.tokens->range(t[f.pos]), "#read expects strings, numbers and vectors separated by commas");
      return sign * t[f.pos++].number;
    };
    if (t[f.pos].kind == ast::TokenKind::String) {
      value.kind = Kind::String;
      value.value = f.tokens->string(t[f.pos++]);
    } else if (punct(f.pos, '<')) {
      ++f.pos;
      Value v;
      v.kind = NumKind::Vector;
      v.size = 0;
      for (;;) {
        if (v.size == 5) fail(f.tokens->range(t[f.pos]), "a vector in a #read file has at most 5 components");
        v.c[static_cast<size_t>(v.size++)] = number();
        if (punct(f.pos, ',')) {
          ++f.pos;
          continue;
        }
        if (!punct(f.pos, '>'))
          fail(f.tokens->range(t[f.pos]), "expected ',' or '>' in a vector of the #read file");
        ++f.pos;
        break;
      }
      value.kind = Kind::Vector;
      value.value = v;
    } else {
      value.kind = Kind::Float;
      value.value = Value::of_float(number());
    }
    symbols_.declare(var.text, std::move(value), false);
  }
  expect_punct(')', "expected ',' or ')' in '#read (...)'");
  if (at_end || t[f.pos].kind == ast::TokenKind::End) {
    // At the end of the file the handle is undefined: `#while (defined(Handle))` ends.
    open_files_.erase(it);
    symbols_.undef(handle.text);
  }
  (void)hash;
}

void Interpreter::run_write() {
  const Tok hash = take_directive();
  expect_punct('(', "expected '(' after '#write': #write (Handle, Item, ...)");
  const Tok handle = next();
  auto it = open_files_.find(std::string(handle.text));
  if (it == open_files_.end() || !it->second.writing)
    fail(handle.range, fmt::format("'{}' is not a file opened for writing", handle.text));
  std::string text;
  // The commas between the items are optional, as in POV-Ray: `#write (F "text")`.
  while (!at_punct(')')) {
    accept_punct(',');
    if (at_punct(')')) break;
    const Tok k = peek();
    int binary_bytes = 0;
    bool little = false, is_signed = false;
    if (k.is(ast::TokenKind::Keyword)) {
      switch (k.id) {
        case kw("uint8"): binary_bytes = 1; break;
        case kw("sint8"):
          binary_bytes = 1;
          is_signed = true;
          break;
        case kw("uint16be"): binary_bytes = 2; break;
        case kw("uint16le"):
          binary_bytes = 2;
          little = true;
          break;
        case kw("sint16be"):
          binary_bytes = 2;
          is_signed = true;
          break;
        case kw("sint16le"):
          binary_bytes = 2;
          is_signed = true;
          little = true;
          break;
        case kw("sint32be"):
          binary_bytes = 4;
          is_signed = true;
          break;
        case kw("sint32le"):
          binary_bytes = 4;
          is_signed = true;
          little = true;
          break;
        default: break;
      }
    }
    if (binary_bytes) {
      skip();
      // The values up to the next comma, each as a binary integer (rounded, clamped to the range).
      const Value v = read_numeric("a value to write");
      const double lo = is_signed ? -std::ldexp(1.0, 8 * binary_bytes - 1) : 0;
      const double hi =
          is_signed ? std::ldexp(1.0, 8 * binary_bytes - 1) - 1 : std::ldexp(1.0, 8 * binary_bytes) - 1;
      for (int i = 0; i < v.size; ++i) {
        const auto n = static_cast<int64_t>(std::clamp(std::round(v.c[static_cast<size_t>(i)]), lo, hi));
        for (int b = 0; b < binary_bytes; ++b) {
          const int shift = 8 * (little ? b : binary_bytes - 1 - b);
          text += static_cast<char>((static_cast<uint64_t>(n) >> shift) & 0xff);
        }
      }
      continue;
    }
    const Expr e = read_expression("a value to write (a float, a vector or a string)");
    if (e.is_string) {
      text += builtins::to_c_string(e.str);
    } else if (e.num.kind == NumKind::Float) {
      text += fmt::format("{:g}", e.num.c[0]);  // printf's %g, as POV-Ray writes them
    } else {
      text += '<';
      for (int i = 0; i < e.num.size; ++i)
        text += fmt::format("{}{:g}", i ? "," : "", e.num.c[static_cast<size_t>(i)]);
      text += '>';
    }
  }
  expect_punct(')', "expected ',' or ')' in '#write (...)'");
  *it->second.out << text;
  (void)hash;
}

}  // namespace povc::lower
