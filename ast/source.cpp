#include "ast/source.h"

#include <algorithm>
#include <cstring>

namespace povc {

SourceFile::SourceFile(std::string path, std::string_view text)
    : path_(std::move(path)), text_(std::make_unique_for_overwrite<char[]>(text.size())), size_(text.size()) {
  std::memcpy(text_.get(), text.data(), text.size());
  index_lines();
}

SourceFile::SourceFile(std::string path, std::unique_ptr<char[]> text, size_t size)
    : path_(std::move(path)), text_(std::move(text)), size_(text_ ? size : 0) {
  index_lines();
}

void SourceFile::index_lines() {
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
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  const auto line = static_cast<uint32_t>(it - line_starts_.begin());
  return {line, offset - line_starts_[line - 1] + 1};
}

std::string_view SourceFile::line_text(uint32_t line) const {
  if (line == 0 || line > line_starts_.size()) return {};
  const uint32_t begin = line_starts_[line - 1];
  uint32_t end = line < line_starts_.size() ? line_starts_[line] : static_cast<uint32_t>(size_);
  std::string_view s(text_.get() + begin, end - begin);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace povc
