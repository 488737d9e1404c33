// read_source(): a scene read into memory, for the parser (declared in grammar/parser.h).
//
// Whatever the file is, it is read to its end: a regular file's size is only where to start
// (files under /proc say they hold 0 bytes; a file may grow while it is read), and pipes, the
// standard input ("-") and devices say nothing of their size. The text is read on the calling
// thread whatever `threads` says: a 25.8 MB scene took 13.0 ms on one thread and 13.5 ms split
// over two (medians of 25 alternating runs, 2 vCPUs, povc's allocator), so a second thread did
// not pay for itself.
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <memory>

#include "grammar/parser.h"

namespace povc::grammar {

namespace {

constexpr size_t kMaxBytes = size_t{1} << 31;
// The first buffer of a file that does not say its size; it doubles as it fills.
constexpr size_t kFirstBuffer = size_t{64} << 10;

// The text read so far, in memory nothing zeroes first (the copy's first touch of fresh memory
// costs more than the copy on a virtual machine).
struct Text {
  std::unique_ptr<char[]> bytes;
  size_t size = 0, capacity = 0;

  void reserve(size_t n) {
    auto more = std::make_unique_for_overwrite<char[]>(n);
    if (size) std::memcpy(more.get(), bytes.get(), size);
    bytes = std::move(more);
    capacity = n;
  }
};

// Reads fd to its end into `text`. Returns 0, or the errno of a failed read; EFBIG past
// kMaxBytes (2 GiB exactly is still read).
int read_all(int fd, Text& text) {
  for (;;) {
    if (text.size == text.capacity) {
      if (text.capacity >= kMaxBytes + 1) return EFBIG;
      text.reserve(std::min(kMaxBytes + 1, std::max(kFirstBuffer, 2 * text.capacity)));
    }
    const ssize_t got = ::read(fd, text.bytes.get() + text.size, text.capacity - text.size);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return errno;
    if (got == 0) return 0;
    text.size += static_cast<size_t>(got);
  }
}

}  // namespace

std::shared_ptr<const SourceFile> read_source(const std::string& path, Diagnostics& diags) {
  const bool standard_input = path == "-";
  const std::string name = standard_input ? "<stdin>" : path;
  const int fd = standard_input ? STDIN_FILENO : ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    diags.error_unlocated(errno == ENOENT ? fmt::format("cannot open '{}': no such file", path)
                                          : fmt::format("cannot open '{}': {}", path, std::strerror(errno)));
    return nullptr;
  }
  struct stat st {};
  if (fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    diags.error_unlocated(fmt::format("'{}' is a directory, not a scene file", name));
    if (!standard_input) ::close(fd);
    return nullptr;
  }
  Text text;
  int error = 0;
  if (S_ISREG(st.st_mode) && static_cast<uint64_t>(st.st_size) > kMaxBytes) {
    error = EFBIG;  // known without reading it
  } else {
    // A regular file's size, and a byte more: the read that finds the end then takes no second
    // buffer, and one that finds more goes on from there.
    if (S_ISREG(st.st_mode) && st.st_size > 0) text.reserve(static_cast<size_t>(st.st_size) + 1);
    error = read_all(fd, text);
  }
  if (!standard_input) ::close(fd);
  if (error != 0) {
    diags.error_unlocated(error == EFBIG
                              ? fmt::format("'{}' is larger than 2 GiB; povc reads scenes up to 2 GiB", name)
                              : fmt::format("cannot read '{}': {}", name, std::strerror(error)));
    return nullptr;
  }
  return std::make_shared<const SourceFile>(name, std::move(text.bytes), text.size);
}

}  // namespace povc::grammar
