// A libFuzzer target over the whole pipeline: any bytes as a scene file, taken through what
// `povc --dump-ast`, `--check` and `--render` do (the AST printers, the streamed parse and
// lowering, the diagnostics' formatting, then a small render). Whatever the input, it must end
// in diagnostics or a picture: never a crash, a sanitizer report or an endless loop. Built only
// with clang (tests/fuzz/CMakeLists.txt); tools/fuzz.sh builds and runs it.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>

#include "ast/printer.h"
#include "ast/source.h"
#include "grammar/parser.h"
#include "lower/lower.h"
#include "trace/render.h"

namespace {

// Prints and drops the diagnostics, so that their formatting (source line, caret) runs too.
void print(const povc::Diagnostics& diags) {
  std::ostringstream out;
  diags.print(out);
}

void dump_ast(const std::shared_ptr<const povc::SourceFile>& file) {
  povc::Diagnostics diags;
  auto scene = povc::grammar::parse(file, diags, 1);
  print(diags);
  if (!scene) return;
  (void)povc::ast::print_text(*scene, *file);
  (void)povc::ast::print_json(*scene, *file);
}

void check_and_render(const std::shared_ptr<const povc::SourceFile>& file, povc::ir::Compat compat) {
  povc::Diagnostics diags;
  povc::lower::Options options;
  options.compat = compat;
  povc::lower::Lowerer lowerer(options, diags);
  lowerer.begin(file->text().size() / 64 + 16);
  povc::grammar::StreamOptions stream;
  stream.threads = 2;
  stream.run_bytes = 256;  // many runs even in a small input: their seams are tested too
  const bool parsed = povc::grammar::parse_streamed(
      file, diags, [&](std::span<const povc::ast::Statement> run) { lowerer.add(run); }, stream);
  std::optional<povc::ir::Scene> ir;
  if (parsed) ir = lowerer.finish();
  print(diags);
  if (!ir || diags.has_errors()) return;
  povc::trace::RenderOptions render;
  render.width = 12;
  render.height = 9;
  render.threads = 2;
  povc::trace::render_rows(
      *ir, render, [](const povc::trace::Rows&) {}, nullptr);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = std::make_shared<const povc::SourceFile>(
      "fuzz.pov", std::string_view(reinterpret_cast<const char*>(data), size));
  dump_ast(file);
  check_and_render(file, povc::ir::Compat::Assignment);
  check_and_render(file, povc::ir::Compat::Povray37);
  return 0;
}
