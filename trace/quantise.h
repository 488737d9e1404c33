// From a linear colour channel to an output sample (docs/SEMANTICS.md, Output).
#pragma once

namespace povc::trace {

// floor(clamp(c, 0, 1) * max + 0.5); 0 for NaN. In single precision, as POV-Ray 3.7 encodes
// its float pixels: a channel of 0.7 is 178.5 so and 179, not 178 as in double. Truncation is
// floor here (the sum is never negative), and the selects keep the loop free of branches.
inline unsigned quantise(float c, unsigned max) {
  const float clamped = c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;
  return static_cast<unsigned>(clamped * static_cast<float>(max) + 0.5f);
}

}  // namespace povc::trace
