// The indented-tree form of --dump-ast: `label: kind key=value @line:col`, children indented.
#include <fmt/format.h>

#include "ast/printer.h"
#include "ast/tree_writer.h"

namespace povc::ast {

namespace {

class TextWriter final : public TreeWriter {
 public:
  explicit TextWriter(const SourceFile& file) : file_(file) {}

  void open(std::string_view label, std::string_view kind, SourceRange range) override {
    end_line();
    line_ = std::string(2 * depth_, ' ');
    if (!label.empty()) line_ += fmt::format("{}: ", label);
    line_ += kind;
    if (range.end > range.begin) {
      const LineCol lc = file_.locate(range.begin);
      loc_ = fmt::format(" @{}:{}", lc.line, lc.col);
    } else {
      loc_.clear();
    }
    ++depth_;
  }
  void attr(std::string_view key, std::string_view value) override {
    line_ += fmt::format(" {}={}", key, value);
  }
  void attr(std::string_view key, double value) override { line_ += fmt::format(" {}={}", key, value); }
  void attr(std::string_view key, bool value) override { line_ += fmt::format(" {}={}", key, value); }
  void list_open(std::string_view) override {}
  void list_close() override {}
  void close() override {
    end_line();
    --depth_;
  }

  std::string take() {
    end_line();
    return std::move(out_);
  }

 private:
  void end_line() {
    if (line_.empty()) return;
    out_ += line_;
    out_ += loc_;
    out_ += '\n';
    line_.clear();
    loc_.clear();
  }

  const SourceFile& file_;
  std::string out_, line_, loc_;
  int depth_ = 0;
};

}  // namespace

std::string print_text(const Scene& scene, const SourceFile& file) {
  TextWriter w(file);
  walk(scene, w);
  return w.take();
}

}  // namespace povc::ast
