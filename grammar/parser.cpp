#include "grammar/parser.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "grammar/actions.h"
#include "grammar/errors.h"
#include "grammar/report.h"

namespace povc::grammar {

const ErrorInfo block_comment::unterminated{"unterminated comment: this '/*' is never closed by '*/'"};
const ErrorInfo block_comment::unterminated_nested{
    "unterminated comment: this '/*' is never closed by '*/'",
    nullptr,
    {},
    "comments nest: each '/*' inside a comment needs its own '*/'"};

namespace {

// must_if's idea with our own exception: a rule with a table entry raises when it fails.
template <typename Rule>
struct control : pegtl::normal<Rule> {
  template <typename ParseInput, typename... States>
  static void failure(const ParseInput& in, States&&... st) {
    if constexpr (error_for<Rule>::value != nullptr) raise(in, st...);
  }

  template <typename ParseInput, typename... States>
  [[noreturn]] static void raise(const ParseInput& in, States&&...) {
    static constexpr ErrorInfo generic{"unexpected text here"};
    const ErrorInfo* info = error_for<Rule>::value != nullptr ? error_for<Rule>::value : &generic;
    throw SyntaxError{in.current(), info};
  }
};

}  // namespace

std::shared_ptr<const SourceFile> read_source(const std::string& path, Diagnostics& diags) {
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
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    diags.error_unlocated(fmt::format("cannot open '{}': {}", path, std::strerror(errno)));
    return nullptr;
  }
  // Read straight into the string: a 100 MB scene should not be copied through a stream buffer.
  std::string s(ec ? 0 : static_cast<size_t>(size), '\0');
  f.read(s.data(), static_cast<std::streamsize>(s.size()));
  if (ec || static_cast<size_t>(f.gcount()) != s.size()) {
    diags.error_unlocated(fmt::format("cannot read '{}'", path));
    return nullptr;
  }
  return std::make_shared<const SourceFile>(path, std::move(s));
}

namespace {

// Skips white space and comments from p; stops at the first other byte (or an unterminated
// comment, which the grammar reports).
const char* skip_blank(const char* p, const char* end) {
  while (p < end) {
    if (std::isspace(static_cast<unsigned char>(*p))) {
      ++p;
    } else if (p + 1 < end && p[0] == '/' && p[1] == '/') {
      while (p < end && *p != '\n') ++p;
    } else if (p + 1 < end && p[0] == '/' && p[1] == '*') {
      p = block_comment_end(p, end);
      if (!p) return end;
    } else {
      break;
    }
  }
  return p;
}

struct Chunk {
  Builder builder;
  std::optional<SyntaxError> error;
};

void parse_chunk(const char* begin, const char* end, const std::string& path, Chunk& chunk) {
  pegtl::memory_input<pegtl::tracking_mode::lazy> in(begin, end, path);
  try {
    pegtl::parse<scene, action, control>(in, chunk.builder);
  } catch (const SyntaxError& e) {
    chunk.error = e;
  }
}

// Below this size a scene is parsed on one thread: starting another costs more than it saves.
constexpr size_t kParallelBytes = size_t{4} << 20;

}  // namespace

namespace detail {

// Points where the text can be cut into `parts` runs of whole statements: just after a '}'
// that closes a top-level block (and its optional ';'). One linear scan that skips comments
// and strings; if the braces do not balance it gives up, and the whole file is parsed in one
// piece, which reports the error properly.
std::vector<const char*> split_points(const std::string& text, size_t parts) {
  std::vector<const char*> cuts;
  const char* p = text.data();
  const char* end = p + text.size();
  size_t depth = 0;
  size_t next = 1;
  while (p < end && next < parts) {
    const char c = *p;
    if (c == '/' || std::isspace(static_cast<unsigned char>(c))) {
      const char* q = skip_blank(p, end);
      p = q > p ? q : p + 1;
    } else if (c == '"') {
      p = static_cast<const char*>(std::memchr(p + 1, '"', static_cast<size_t>(end - p - 1)));
      if (!p) return {};
      ++p;
    } else if (c == '{') {
      ++depth;
      ++p;
    } else if (c == '}') {
      if (depth == 0) return {};
      ++p;
      if (--depth == 0 && static_cast<size_t>(p - text.data()) >= next * text.size() / parts) {
        const char* q = skip_blank(p, end);
        if (q < end && *q == ';') p = q + 1;
        cuts.push_back(p);
        ++next;
      }
    } else {
      ++p;
    }
  }
  return cuts;
}

}  // namespace detail

std::optional<ast::Scene> parse(std::shared_ptr<const SourceFile> file, Diagnostics& diags,
                                unsigned threads) {
  const uint32_t id = diags.add_file(file);
  const std::string& text = file->text();
  if (threads == 0) threads = std::clamp(std::thread::hardware_concurrency(), 1u, 8u);
  const std::vector<const char*> cuts = text.size() >= kParallelBytes && threads > 1
                                            ? detail::split_points(text, threads)
                                            : std::vector<const char*>{};

  // The file is cut into runs of whole statements, parsed side by side; the grammar is
  // context-free, so each run parses alone exactly as it would in one pass.
  std::vector<const char*> bounds{text.data()};
  bounds.insert(bounds.end(), cuts.begin(), cuts.end());
  bounds.push_back(text.data() + text.size());
  std::vector<std::unique_ptr<Chunk>> chunks;
  for (size_t i = 0; i + 1 < bounds.size(); ++i) {
    chunks.push_back(std::make_unique<Chunk>(Chunk{Builder(id, text.data()), std::nullopt}));
    // Growing a vector of large statements by doubling copies them again and again; a scene
    // has roughly one statement per 100 bytes at most.
    chunks.back()->builder.scene.statements.reserve(static_cast<size_t>(bounds[i + 1] - bounds[i]) / 100 +
                                                    16);
  }
  std::vector<std::thread> workers;
  for (size_t i = 1; i < chunks.size(); ++i) {
    workers.emplace_back(parse_chunk, bounds[i], bounds[i + 1], std::cref(file->path()),
                         std::ref(*chunks[i]));
  }
  parse_chunk(bounds[0], bounds[1], file->path(), *chunks[0]);
  for (auto& w : workers) w.join();

  // Report in file order, up to the first syntax error (a one-pass parse stops there).
  bool ok = true;
  for (auto& chunk : chunks) {
    for (Diagnostic& d : chunk->builder.reported) {
      diags.error(d.range, std::move(d.message)).help = std::move(d.help);
      ok = false;
    }
    if (chunk->error) {
      SyntaxError e = *chunk->error;
      e.offset = static_cast<uint32_t>(e.at - text.data());
      report_syntax_error(e, chunk->builder.open, *file, id, diags);
      return std::nullopt;
    }
  }
  if (!ok) return std::nullopt;
  ast::Scene scene = std::move(chunks[0]->builder.scene);
  scene.file = id;
  for (size_t i = 1; i < chunks.size(); ++i) {
    auto& more = chunks[i]->builder.scene.statements;
    scene.statements.insert(scene.statements.end(), std::make_move_iterator(more.begin()),
                            std::make_move_iterator(more.end()));
  }
  return scene;
}

}  // namespace povc::grammar
