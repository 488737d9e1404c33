// The progress line on stderr: pixels done, percent, rays traced, elapsed and estimated
// remaining time, redrawn in place a few times a second. The ray count keeps it moving while a
// pixel of a huge ray tree takes minutes.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace povc::trace {

class ProgressLine {
 public:
  explicit ProgressLine(uint64_t total);
  // Redraws if enough time has passed since the last redraw.
  void update(uint64_t done, uint64_t rays);
  // Draws the final state and ends the line.
  void finish(uint64_t done, uint64_t rays);
  // Ends the line as it stands, so that a message can follow on a line of its own (the next
  // redraw starts a new one).
  void end_line();

 private:
  void draw(uint64_t done, uint64_t rays);

  uint64_t total_;
  std::chrono::steady_clock::time_point start_, last_;
  bool drawn_ = false;  // a line is on the screen, not yet ended
};

// "40 s", "12 minutes", "3.5 hours", "9 days", "2e+05 years": a long time, roughly.
std::string rough_duration(double seconds);

}  // namespace povc::trace
