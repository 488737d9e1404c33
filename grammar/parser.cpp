#include "grammar/parser.h"

#include <algorithm>
#include <exception>
#include <system_error>
#include <thread>

#include "grammar/lexical.h"
#include "grammar/runs.h"

namespace povc::grammar {

const ErrorInfo block_comment::unterminated{"unterminated comment: this '/*' is never closed by '*/'"};
const ErrorInfo block_comment::unterminated_nested{
    "unterminated comment: this '/*' is never closed by '*/'",
    nullptr,
    {},
    "comments nest: each '/*' inside a comment needs its own '*/'"};

namespace {

// Below this size a scene is read and parsed on one thread: starting another costs more than
// it saves.
constexpr size_t kParallelBytes = size_t{4} << 20;

}  // namespace

namespace detail {

std::vector<const char*> split_points(std::string_view text, size_t parts) {
  std::vector<const char*> cuts;
  const char* begin = text.data();
  const char* end = begin + text.size();
  const char* from = begin;
  for (size_t next = 1; next < parts; ++next) {
    const char* cut = run_end(from, begin + next * text.size() / parts, end);
    if (!cut) return {};  // the whole file in one piece reports the error properly
    if (cut == end) break;
    cuts.push_back(cut);
    from = cut;
  }
  return cuts;
}

}  // namespace detail

std::optional<ast::Scene> parse(std::shared_ptr<const SourceFile> file, Diagnostics& diags,
                                unsigned threads) {
  const uint32_t id = diags.add_file(file);
  const std::string_view text = file->text();
  if (threads == 0) threads = std::clamp(std::thread::hardware_concurrency(), 1u, 8u);
  const std::vector<const char*> cuts = text.size() >= kParallelBytes && threads > 1
                                            ? detail::split_points(text, threads)
                                            : std::vector<const char*>{};

  // The file is cut into runs of whole statements, parsed side by side.
  std::vector<const char*> bounds{text.data()};
  bounds.insert(bounds.end(), cuts.begin(), cuts.end());
  bounds.push_back(text.data() + text.size());
  std::vector<std::unique_ptr<ParsedRun>> runs;
  for (size_t i = 0; i + 1 < bounds.size(); ++i)
    runs.push_back(std::make_unique<ParsedRun>(Builder(id, text.data())));
  // A run that fails (out of memory) is rethrown here once every thread has stopped.
  std::vector<std::exception_ptr> failed(runs.size());
  auto parse_part = [&](size_t i) {
    try {
      parse_run(bounds[i], bounds[i + 1], file->path(), *runs[i]);
    } catch (...) {
      failed[i] = std::current_exception();
    }
  };
  std::vector<std::thread> workers;
  workers.reserve(runs.size());
  for (size_t i = 1; i < runs.size(); ++i) {
    try {
      workers.emplace_back(parse_part, i);
    } catch (const std::system_error&) {
      parse_part(i);  // no thread to be had: this one parses it
    }
  }
  parse_part(0);
  for (auto& w : workers) w.join();
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);

  // Report in file order, up to the first syntax error (a one-pass parse stops there).
  bool ok = true;
  for (auto& run : runs) {
    ok = report_run(run->builder.reported, run->error, run->builder.open, *file, id, diags) && ok;
    if (run->error) return std::nullopt;
  }
  if (!ok) return std::nullopt;
  ast::Scene scene = std::move(runs[0]->builder.scene);
  scene.file = id;
  for (size_t i = 1; i < runs.size(); ++i) {
    auto& more = runs[i]->builder.scene.statements;
    scene.statements.insert(scene.statements.end(), std::make_move_iterator(more.begin()),
                            std::make_move_iterator(more.end()));
  }
  return scene;
}

}  // namespace povc::grammar
