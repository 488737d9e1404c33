// read_source(): a scene file read into memory, for the parser (declared in grammar/parser.h).
#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <thread>

#include "grammar/parser.h"

namespace povc::grammar {

namespace {

// Below this size a scene is read on one thread: starting another costs more than it saves (the
// same size as parse()'s, in parser.cpp).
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

}  // namespace povc::grammar
