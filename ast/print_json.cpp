// The JSON form of --dump-ast: one object per node with "kind", "loc" {begin, end} as
// "line:col", its attributes and its children as fields.
#include <fmt/format.h>

#include <vector>

#include "ast/printer.h"
#include "ast/tree_writer.h"

namespace povc::ast {

namespace {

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

class JsonWriter final : public TreeWriter {
 public:
  explicit JsonWriter(const SourceFile& file) : file_(file) {}

  void open(std::string_view label, std::string_view kind, SourceRange range) override {
    key(label);
    out_ += '{';
    first_.push_back(true);
    key("kind");
    out_ += quoted(kind);
    if (range.end > range.begin) {
      const LineCol b = file_.locate(range.begin);
      const LineCol e = file_.locate(range.end);
      key("loc");
      out_ += fmt::format(R"({{"begin": "{}:{}", "end": "{}:{}"}})", b.line, b.col, e.line, e.col);
    }
  }
  void attr(std::string_view k, std::string_view value) override {
    key(k);
    out_ += quoted(value);
  }
  void attr(std::string_view k, double value) override {
    key(k);
    out_ += fmt::format("{}", value);
  }
  void attr(std::string_view k, bool value) override {
    key(k);
    out_ += value ? "true" : "false";
  }
  void list_open(std::string_view label) override {
    key(label);
    out_ += '[';
    first_.push_back(true);
  }
  void list_close() override { end(']'); }
  void close() override { end('}'); }

  std::string take() { return std::move(out_) + "\n"; }

 private:
  // Starts the next member of the innermost object (with its key) or element of a list.
  void key(std::string_view k) {
    if (first_.empty()) return;
    if (!first_.back()) out_ += ',';
    first_.back() = false;
    newline();
    if (!k.empty()) out_ += quoted(k) + ": ";
  }
  void end(char bracket) {
    const bool empty = first_.back();
    first_.pop_back();
    if (!empty) newline();
    out_ += bracket;
  }
  void newline() {
    out_ += '\n';
    out_.append(2 * first_.size(), ' ');
  }

  const SourceFile& file_;
  std::string out_;
  std::vector<bool> first_;
};

}  // namespace

std::string print_json(const Scene& scene, const SourceFile& file) {
  JsonWriter w(file);
  walk(scene, w);
  return w.take();
}

}  // namespace povc::ast
