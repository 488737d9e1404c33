// Layered and patterned textures (ir::Texture) where no lighting is involved: what such a surface
// lets a shadow ray through, and whether it can let anything through at all. Their shading is
// the tracer's (trace/texture_shade.cpp).
#pragma once

#include "trace/ir.h"

namespace povc::trace {

using Vec3 = ir::Vec3;

// The entries of a texture pattern that the value `v` picks (as POV-Ray's blend map search: at or
// past the last entry the last, at or before the first the first, on an entry that entry, else
// the two around it): `b` with weight `wb` and `a` with 1 - wb (a == b when only one is picked).
struct TextureBlend {
  size_t a = 0, b = 0;
  double wb = 1;
};
TextureBlend texture_blend(const ir::Pattern& pattern, double v);

// What texture number `index` lets through at the point `q`, per channel: each layer's
// P.rgb * f + t multiplied together (POV-Ray's ComputeShadowTexture); a pattern's entries
// blended by the pattern, or averaged.
Vec3 texture_filter(const ir::Scene& scene, uint32_t index, const Vec3& q);

// Whether texture number `index` may let any light through anywhere: every layer may, or (a
// pattern) one of its entries may.
bool texture_may_transmit(const ir::Scene& scene, uint32_t index);

}  // namespace povc::trace
