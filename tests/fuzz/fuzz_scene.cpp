// A libFuzzer target over the whole pipeline: any bytes as a scene file, taken through what
// `povc --dump-ast`, `--check` and `--render` do (the syntax tree's printers, the lexing in
// runs and the interpreter with its directives, the diagnostics' formatting, then a small
// render). Whatever the input, it must end in diagnostics or a picture: never a crash, a
// sanitizer report or an endless loop (the scene's loops are bounded here). Built only with
// clang (tests/fuzz/CMakeLists.txt); tools/fuzz.sh builds and runs it.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>

#include "ast/printer.h"
#include "ast/source.h"
#include "grammar/lexer.h"
#include "lower/compile.h"
#include "trace/render.h"

namespace {

// Prints and drops the diagnostics, so that their formatting (source line, caret) runs too.
void print(const povc::Diagnostics& diags) {
  std::ostringstream out;
  diags.print(out);
}

void dump_ast(const std::shared_ptr<const povc::SourceFile>& file) {
  povc::Diagnostics diags;
  const uint32_t id = diags.add_file(file);
  auto tokens = povc::grammar::lex_file(file, id, diags);
  print(diags);
  if (!tokens) return;
  (void)povc::ast::print_text(*tokens);
  (void)povc::ast::print_json(*tokens);
}

void check_and_render(std::string_view text, povc::ir::Compat compat) {
  povc::Diagnostics diags;
  povc::lower::CompileOptions options;
  options.compat = compat;
  options.threads = 2;
  options.run_bytes = 256;  // many runs even in a small input: their seams are tested too
  // Loops stop after 10,000 steps in all: a sample scene's loop over image_width x image_height
  // (as big as the render's image, below) runs well under the fuzzer's timeout at that.
  options.max_loop_steps = 10000;
  options.image_width = 12;
  options.image_height = 9;
  // Whatever a mutated #fopen writes goes nowhere: no folder is writable.
  options.output_folder = "/nonexistent-povc-fuzz-output";
  std::ostringstream debug;
  options.debug_stream = &debug;
  auto result = povc::lower::compile_text("fuzz.pov", text, options, diags);
  print(diags);
  if (!result.scene || diags.has_errors()) return;
  const povc::ir::Scene& ir = *result.scene;
  povc::trace::RenderOptions render;
  render.width = 12;
  render.height = 9;
  render.threads = 2;
  povc::trace::render_rows(
      ir, render, [](const povc::trace::Rows&) {}, nullptr);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = std::make_shared<const povc::SourceFile>(
      "fuzz.pov", std::string_view(reinterpret_cast<const char*>(data), size));
  dump_ast(file);
  check_and_render(file->text(), povc::ir::Compat::Assignment);
  check_and_render(file->text(), povc::ir::Compat::Povray37);
  return 0;
}
