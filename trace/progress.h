// The progress line on stderr: done, percent, elapsed and estimated remaining time, redrawn in
// place a few times a second.
#pragma once

#include <chrono>
#include <cstdint>

namespace povc::trace {

class ProgressLine {
 public:
  explicit ProgressLine(uint64_t total);
  // Redraws if enough time has passed since the last redraw.
  void update(uint64_t done);
  // Draws the final state and ends the line.
  void finish(uint64_t done);

 private:
  void draw(uint64_t done);

  uint64_t total_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace povc::trace
