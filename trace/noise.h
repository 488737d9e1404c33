// POV-Ray 3.7's solid noise, the source of its bozo/bumps/granite/... patterns, of turbulence
// and of the scene language's vturbulence(). Same lattice, tables and order of operations as
// POV-Ray 3.7.0.10, so a pattern built on it takes POV-Ray's values.
#pragma once

#include <glm/glm.hpp>

namespace povc::trace {

// global_settings { noise_generator N }: 1 is POV-Ray 3.1's lattice noise, 2 (POV-Ray 3.7's
// default) the same with its range stretched to [0, 1], 3 Perlin's gradient noise.
inline constexpr int kDefaultNoiseGenerator = 2;

// POV-Ray's Noise(): a value in [0, 1] (clamped). Generators other than 2 and 3 act as 1.
double noise(const glm::dvec3& p, int generator);

// POV-Ray's DNoise(): a vector-valued lattice noise, each component roughly in [-1, 1] and not
// clamped. It takes no generator: POV-Ray uses the lattice noise whatever the setting.
glm::dvec3 dnoise(const glm::dvec3& p);

// POV-Ray's Hash3d(): the lattice's permutation applied to each integer coordinate's low 12
// bits in turn, a number in 0..4095 (the crackle and cells patterns pick their random values by it).
int lattice_hash(int x, int y, int z);

// The fractal sum turbulence makes of octaves of noise, each scaled by lambda in frequency and by
// omega in amplitude from the one before. POV-Ray keeps lambda and omega in single precision,
// which shows in the results' seventh digit, so they are floats here too.
struct TurbulenceParams {
  float lambda = 2.0f;
  float omega = 0.5f;
  int octaves = 6;
};

// POV-Ray's Turbulence(): the scalar sum (generators 2 and 3 remap each octave to 2 n - 0.5).
// Written from POV-Ray's algorithm but not yet compared with its output (no scene prints it alone).
double turbulence(const glm::dvec3& p, const TurbulenceParams& params, int generator);

// POV-Ray's DTurbulence(): the vector sum of dnoise() octaves (what `turbulence` displaces by).
glm::dvec3 dturbulence(const glm::dvec3& p, const TurbulenceParams& params);

}  // namespace povc::trace
