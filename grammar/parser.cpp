#include "grammar/parser.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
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

std::shared_ptr<const SourceFile> read_source(const std::string& path, Diagnostics& diags, unsigned threads) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    diags.error_unlocated(fmt::format("cannot open '{}': no such file", path));
    return nullptr;
  }
  if (fs::is_directory(st)) {
    diags.error_unlocated(fmt::format("'{}' is a directory, not a scene file", path));
    return nullptr;
  }
  const uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > (uintmax_t{1} << 31)) {
    diags.error_unlocated(fmt::format("'{}' is larger than 2 GiB; povc reads scenes up to 2 GiB", path));
    return nullptr;
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    diags.error_unlocated(fmt::format("cannot open '{}': {}", path, std::strerror(errno)));
    return nullptr;
  }
  // Read straight into memory that nothing zeroes first, a large file in two halves on two
  // threads: the copy's first touches of fresh memory cost more than the copy on a virtual
  // machine, and they are shared out this way (25.8 MB: one thread idles otherwise).
  const size_t bytes = ec ? 0 : static_cast<size_t>(size);
  auto text = std::make_unique_for_overwrite<char[]>(bytes);
  auto read_range = [&](size_t from, size_t to) {
    while (from < to) {
      const ssize_t got = ::pread(fd, text.get() + from, to - from, static_cast<off_t>(from));
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) return false;  // an error, or the file shrank since it was measured
      from += static_cast<size_t>(got);
    }
    return true;
  };
  bool ok = true;
  std::thread other;
  bool second = true;
  if (bytes >= kParallelBytes && threads != 1) {
    try {
      other = std::thread([&] { second = read_range(bytes / 2, bytes); });
    } catch (const std::system_error&) {
      // No thread to be had: this one reads it all.
    }
  }
  ok = read_range(0, other.joinable() ? bytes / 2 : bytes);
  if (other.joinable()) other.join();
  ok = ok && second;
  ::close(fd);
  if (ec || !ok) {
    diags.error_unlocated(fmt::format("cannot read '{}'", path));
    return nullptr;
  }
  return std::make_shared<const SourceFile>(path, std::move(text), bytes);
}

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
