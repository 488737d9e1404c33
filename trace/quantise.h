// From a linear colour channel to an output sample (docs/SEMANTICS.md, Output).
#pragma once

namespace povc::trace {

// floor(clamp(c, 0, 1) * max + 0.5); 0 for NaN. Truncation is floor here (the sum is never
// negative), and the selects keep the loop over an image free of branches.
inline unsigned quantise(double c, unsigned max) {
  const double clamped = c > 0 ? (c < 1 ? c : 1.0) : 0.0;
  return static_cast<unsigned>(clamped * max + 0.5);
}

}  // namespace povc::trace
