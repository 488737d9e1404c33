#include "ast/source.h"

#include <algorithm>
#include <cstring>

namespace povc {

SourceFile::SourceFile(std::string path, std::string_view text)
    : path_(std::move(path)), text_(std::make_unique_for_overwrite<char[]>(text.size())), size_(text.size()) {
  if (!text.empty()) std::memcpy(text_.get(), text.data(), text.size());
}

SourceFile::SourceFile(std::string path, std::unique_ptr<char[]> text, size_t size)
    : path_(std::move(path)), text_(std::move(text)), size_(text_ ? size : 0) {}

const std::vector<uint32_t>& SourceFile::line_starts() const {
  std::call_once(indexed_, [this] { index_lines(); });
  return line_starts_;
}

void SourceFile::index_lines() const {
  line_starts_.push_back(0);
  // memchr rather than a loop over every byte: a 25 MB scene's lines are found in a few ms.
  const char* begin = text_.get();
  const char* end = begin + size_;
  for (const char* p = begin; (p = static_cast<const char*>(std::memchr(p, '\n', end - p))) != nullptr;) {
    ++p;
    line_starts_.push_back(static_cast<uint32_t>(p - begin));
  }
}

LineCol SourceFile::locate(uint32_t offset) const {
  offset = std::min<uint32_t>(offset, static_cast<uint32_t>(size_));
  const std::vector<uint32_t>& starts = line_starts();
  auto it = std::upper_bound(starts.begin(), starts.end(), offset);
  const auto line = static_cast<uint32_t>(it - starts.begin());
  return {line, offset - starts[line - 1] + 1};
}

std::string_view SourceFile::line_text(uint32_t line) const {
  const std::vector<uint32_t>& starts = line_starts();
  if (line == 0 || line > starts.size()) return {};
  const uint32_t begin = starts[line - 1];
  uint32_t end = line < starts.size() ? starts[line] : static_cast<uint32_t>(size_);
  std::string_view s(text_.get() + begin, end - begin);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace povc
