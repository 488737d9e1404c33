#include "ast/diagnostics.h"

#include <fmt/format.h>

#include <algorithm>
#include <ostream>
#include <string_view>
#include <vector>

namespace povc {

uint32_t Diagnostics::add_file(std::shared_ptr<const SourceFile> file) {
  files_.push_back(std::move(file));
  return static_cast<uint32_t>(files_.size() - 1);
}

Diagnostic& Diagnostics::error(SourceRange where, std::string message) {
  list_.push_back({Severity::Error, where, std::move(message), {}, {}});
  return list_.back();
}

Diagnostic& Diagnostics::warning(SourceRange where, std::string message) {
  list_.push_back({Severity::Warning, where, std::move(message), {}, {}});
  return list_.back();
}

Diagnostic& Diagnostics::error_unlocated(std::string message) {
  list_.push_back({Severity::Error, {}, std::move(message), {}, {}, false});
  return list_.back();
}

void Diagnostics::append(Diagnostics&& later) {
  if (list_.empty()) {
    list_ = std::move(later.list_);
  } else {
    list_.insert(list_.end(), std::make_move_iterator(later.list_.begin()),
                 std::make_move_iterator(later.list_.end()));
  }
  later.list_.clear();
}

size_t Diagnostics::error_count() const {
  return static_cast<size_t>(std::count_if(list_.begin(), list_.end(), [&](const Diagnostic& d) {
    return d.severity == Severity::Error || (werror_ && d.severity == Severity::Warning);
  }));
}

size_t Diagnostics::warning_count() const {
  if (werror_) return 0;
  return static_cast<size_t>(std::count_if(
      list_.begin(), list_.end(), [](const Diagnostic& d) { return d.severity == Severity::Warning; }));
}

bool Diagnostics::has_errors() const { return error_count() > 0; }

namespace {

const char* severity_word(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

// The length of the valid UTF-8 sequence starting at s[i], or 0.
size_t utf8_length(std::string_view s, size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  const size_t n = c >= 0xf0 && c < 0xf5 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 && c < 0xe0 ? 2 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return 0;
  }
  return n;
}

// A source line made safe for a terminal: control bytes and invalid UTF-8 become '?', valid
// UTF-8 is kept. `columns[i]` is how many columns byte i takes (0 for the tail of a character),
// so that the caret line stays under the right character.
std::string printable(std::string_view s, std::vector<uint8_t>& columns) {
  std::string out;
  out.reserve(s.size());
  columns.assign(s.size(), 1);
  for (size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == '\t' || (c >= 0x20 && c < 0x7f)) {
      out.push_back(static_cast<char>(c));
    } else if (const size_t n = c >= 0x80 ? utf8_length(s, i) : 0) {
      out.append(s.substr(i, n));
      for (size_t k = 1; k < n; ++k) columns[i + k] = 0;
      i += n - 1;
    } else {
      out.push_back('?');
    }
  }
  return out;
}

// A word (a run of bytes between spaces) this long is shortened when printed: an identifier of
// 10 MB is echoed by several messages, and printed whole each would bury the others.
constexpr size_t kLongWord = 120, kWordHead = 48, kWordTail = 16;

// `text` with each overly long word cut to its head and tail around "...", its length after it;
// the cuts fall between UTF-8 characters.
std::string shortened(std::string_view text) {
  std::string out;
  for (size_t at = 0; at < text.size();) {
    const size_t space = std::min(text.find(' ', at), text.size());
    const std::string_view word = text.substr(at, space - at);
    if (word.size() <= kLongWord) {
      out += word;
    } else {
      auto continuation = [&](size_t i) { return (static_cast<unsigned char>(word[i]) & 0xc0) == 0x80; };
      size_t head = kWordHead, tail = word.size() - kWordTail;
      while (head > 0 && continuation(head)) --head;
      while (tail < word.size() && continuation(tail)) ++tail;
      out += fmt::format("{}...{} ({} bytes)", word.substr(0, head), word.substr(tail), word.size());
    }
    if (space < text.size()) out += ' ';
    at = space + 1;
  }
  return out;
}

}  // namespace

void Diagnostics::format_located(std::string& out, Severity sev, SourceRange range,
                                 const std::string& message, bool located) const {
  if (!located || range.file >= files_.size()) {
    out += fmt::format("povc: {}: {}\n", severity_word(sev), shortened(message));
    return;
  }
  const SourceFile& f = *files_[range.file];
  const LineCol lc = f.locate(range.begin);
  out += fmt::format("{}:{}:{}: {}: {}\n", f.path(), lc.line, lc.col, severity_word(sev), shortened(message));
  const std::string_view full = f.line_text(lc.line);
  std::string_view line = full;
  uint32_t col0 = lc.col - 1;
  // A very long line (minified or binary) is shown as a window around the column.
  constexpr uint32_t kWindow = 60;
  uint32_t from = 0;
  if (full.size() > 2 * kWindow + 40) {
    from = col0 > kWindow ? col0 - kWindow : 0;
    line = full.substr(from, 2 * kWindow);
    col0 -= from;
  }
  const std::string prefix = from > 0 ? "..." : "";
  const char* suffix = from + line.size() < full.size() ? "..." : "";
  std::vector<uint8_t> columns;
  out += fmt::format("{:>5} | {}{}{}\n", lc.line, prefix, printable(line, columns), suffix);
  // Caret under the first character, tildes under the rest of the range on this line.
  std::string marks(prefix.size(), ' ');
  for (uint32_t i = 0; i < col0 && i < line.size(); ++i) {
    if (columns[i]) marks.push_back(line[i] == '\t' ? '\t' : ' ');
  }
  marks.push_back('^');
  const uint32_t len = range.end > range.begin ? range.end - range.begin : 1;
  for (uint32_t i = 1; i < len && col0 + i < line.size(); ++i) {
    if (columns[col0 + i]) marks.push_back('~');
  }
  out += fmt::format("      | {}\n", marks);
}

std::string Diagnostics::format(const Diagnostic& d) const {
  Severity sev = d.severity;
  if (werror_ && sev == Severity::Warning) sev = Severity::Error;
  std::string out;
  format_located(out, sev, d.range, d.message, d.located);
  for (const auto& h : d.help) out += fmt::format("      = help: {}\n", shortened(h));
  for (const auto& n : d.notes) format_located(out, Severity::Note, n.range, n.message, true);
  return out;
}

void Diagnostics::print(std::ostream& out) const {
  for (const auto& d : list_) out << format(d);
}

}  // namespace povc
