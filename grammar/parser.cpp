#include "grammar/parser.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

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
    throw SyntaxError{static_cast<uint32_t>(in.current() - in.begin()), info};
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

std::optional<ast::Scene> parse(std::shared_ptr<const SourceFile> file, Diagnostics& diags) {
  const uint32_t id = diags.add_file(file);
  const std::string& text = file->text();
  Builder b(diags, id, text.data());
  // Growing a vector of large statements by doubling copies them again and again; a scene
  // has roughly one statement per 100 bytes at most.
  b.scene.statements.reserve(text.size() / 100 + 16);
  const size_t errors_before = diags.error_count();
  pegtl::memory_input<pegtl::tracking_mode::lazy> in(text.data(), text.size(), file->path());
  try {
    pegtl::parse<scene, action, control>(in, b);
  } catch (const SyntaxError& e) {
    report_syntax_error(e, b.open, *file, id, diags);
    return std::nullopt;
  }
  if (diags.error_count() > errors_before) return std::nullopt;
  b.scene.file = id;
  return std::move(b.scene);
}

}  // namespace povc::grammar
