// A scene's text and the map from byte offsets to line:col, so that every stage can point at it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace povc {

// A half-open byte range [begin, end) in one source file.
struct SourceRange {
  uint32_t file = 0;
  uint32_t begin = 0;
  uint32_t end = 0;
};

struct LineCol {
  uint32_t line = 1;  // 1-based
  uint32_t col = 1;   // 1-based, in bytes
};

class SourceFile {
 public:
  SourceFile(std::string path, std::string_view text);
  // Takes `size` bytes at `text` (a file read straight into memory that nothing zeroed first).
  SourceFile(std::string path, std::unique_ptr<char[]> text, size_t size);

  const std::string& path() const { return path_; }
  std::string_view text() const { return {text_.get(), size_}; }
  LineCol locate(uint32_t offset) const;
  // The text of a 1-based line, without its line terminator.
  std::string_view line_text(uint32_t line) const;
  uint32_t line_count() const { return static_cast<uint32_t>(line_starts().size()); }

 private:
  // Where each line starts, found the first time a position is asked for (a scene without a
  // diagnostic never needs it; a 25 MB one takes a few ms to index, before parsing could start).
  const std::vector<uint32_t>& line_starts() const;
  void index_lines() const;

  std::string path_;
  std::unique_ptr<char[]> text_;
  size_t size_ = 0;
  mutable std::once_flag indexed_;
  mutable std::vector<uint32_t> line_starts_;
};

}  // namespace povc
