#include "trace/progress.h"

#include <fmt/format.h>

#include <cstdio>
#include <string>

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

// "812 rays", "4.1M rays", "3.2G rays".
std::string rays_text(uint64_t rays) {
  if (rays < 1000000) return fmt::format("{} rays", rays);
  if (rays < 1000000000) return fmt::format("{:.1f}M rays", rays / 1e6);
  return fmt::format("{:.1f}G rays", rays / 1e9);
}

}  // namespace

std::string rough_duration(double seconds) {
  if (!(seconds < 1e300)) return "for ever";
  if (seconds < 120) return fmt::format("{:.0f} s", seconds);
  if (seconds < 7200) return fmt::format("{:.0f} minutes", seconds / 60);
  if (seconds < 2 * 86400) return fmt::format("{:.1f} hours", seconds / 3600);
  if (seconds < 2 * 365.25 * 86400) return fmt::format("{:.0f} days", seconds / 86400);
  return fmt::format("{:.2g} years", seconds / (365.25 * 86400));
}

ProgressLine::ProgressLine(uint64_t total)
    : total_(total), start_(std::chrono::steady_clock::now()), last_(start_ - kInterval) {}

void ProgressLine::update(uint64_t done, uint64_t rays) {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < kInterval) return;
  last_ = now;
  draw(done, rays);
}

void ProgressLine::finish(uint64_t done, uint64_t rays) {
  draw(done, rays);
  end_line();
}

void ProgressLine::end_line() {
  if (!drawn_) return;
  std::fputc('\n', stderr);
  drawn_ = false;
}

void ProgressLine::draw(uint64_t done, uint64_t rays) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double fraction = total_ ? static_cast<double>(done) / total_ : 1.0;
  const std::string remaining = done > 0 ? clock_text(elapsed * (1.0 - fraction) / fraction) : "?";
  // Redrawn over itself with \r; the padding wipes what a longer earlier line left behind.
  const std::string line =
      fmt::format("rendering: {}/{} pixels, {:5.1f}%, {}, elapsed {}, remaining {}", done, total_,
                  100.0 * fraction, rays_text(rays), clock_text(elapsed), remaining);
  fmt::print(stderr, "\r{:<79}", line);
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace povc::trace
