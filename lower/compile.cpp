// compile(): read the scene, lex it (a large one in runs, on the lent threads, ahead of the
// reader), interpret its statements into the IR.
#include "lower/compile.h"

#include <chrono>

#include "grammar/lexer.h"
#include "grammar/parser.h"
#include "lower/interp.h"
#include "lower/scene_builder.h"

namespace povc::lower {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

CompileResult run(std::shared_ptr<const SourceFile> file, const CompileOptions& options, Diagnostics& diags,
                  double read_seconds) {
  CompileResult result;
  result.read_seconds = read_seconds;
  result.inputs.emplace_back(file->path());
  const uint32_t id = diags.add_file(file);
  SceneBuilder builder(options);
  // An object takes more than 64 bytes of text in any scene worth sizing for.
  builder.reserve(file->text().size() / 64 + 16);
  Interpreter interp(options, diags, builder);
  double interpret = 0;
  grammar::StreamOptions stream;
  stream.threads = options.threads;
  stream.run_on_threads = options.run_on_threads;
  stream.run_bytes = options.run_bytes;
  const auto t0 = std::chrono::steady_clock::now();
  const bool lexed = grammar::lex_streamed(
      file, id, diags,
      [&](std::shared_ptr<const ast::TokenFile> run) {
        const auto t = std::chrono::steady_clock::now();
        const bool go_on = interp.feed(std::move(run));
        interpret += seconds_since(t);
        return go_on;
      },
      stream);
  const auto t1 = std::chrono::steady_clock::now();
  if (lexed) interp.finish();
  interpret += seconds_since(t1);
  result.read_seconds += seconds_since(t0) - interpret;
  result.interpret_seconds = interpret;
  result.expressions_replayed = interp.expressions_replayed();
  for (const auto& p : interp.inputs()) result.inputs.push_back(p);
  ir::Scene scene = builder.finish();
  if (lexed && !diags.has_errors()) result.scene = std::move(scene);
  return result;
}

}  // namespace

CompileResult compile(const std::string& path, const CompileOptions& options, Diagnostics& diags) {
  const auto t0 = std::chrono::steady_clock::now();
  auto file = grammar::read_source(path, diags);
  if (!file) {
    CompileResult failed;
    failed.unreadable = true;
    return failed;
  }
  CompileResult result = run(std::move(file), options, diags, seconds_since(t0));
  result.inputs.front() = path == "-" ? "/dev/stdin" : path;  // as the caller named it
  return result;
}

CompileResult compile_text(const std::string& name, std::string_view text, const CompileOptions& options,
                           Diagnostics& diags) {
  return run(std::make_shared<const SourceFile>(name, text), options, diags, 0);
}

}  // namespace povc::lower
