#include "trace/progress.h"

#include <fmt/format.h>

#include <cstdio>

namespace povc::trace {
namespace {

constexpr auto kInterval = std::chrono::milliseconds(250);

// "4.2s" under a minute, "3:07" above.
std::string clock_text(double seconds) {
  if (seconds < 59.95) return fmt::format("{:.1f}s", seconds);
  const long s = static_cast<long>(seconds + 0.5);
  return s < 3600 ? fmt::format("{}:{:02}", s / 60, s % 60)
                  : fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
}

}  // namespace

ProgressLine::ProgressLine(uint64_t total)
    : total_(total), start_(std::chrono::steady_clock::now()), last_(start_ - kInterval) {}

void ProgressLine::update(uint64_t done) {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < kInterval) return;
  last_ = now;
  draw(done);
}

void ProgressLine::finish(uint64_t done) {
  draw(done);
  std::fputc('\n', stderr);
}

void ProgressLine::draw(uint64_t done) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double fraction = total_ ? static_cast<double>(done) / total_ : 1.0;
  const std::string remaining = done > 0 ? clock_text(elapsed * (1.0 - fraction) / fraction) : "?";
  // Redrawn over itself with \r; the padding wipes what a longer earlier line left behind.
  const std::string line = fmt::format("rendering: {}/{} pixels, {:5.1f}%, elapsed {}, remaining {}", done,
                                       total_, 100.0 * fraction, clock_text(elapsed), remaining);
  fmt::print(stderr, "\r{:<79}", line);
  std::fflush(stderr);
}

}  // namespace povc::trace
