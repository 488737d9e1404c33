// POV-Ray 3.7's pigment patterns and the pigments built on them: a pattern's value at a point, and
// the colour a (possibly patterned) pigment gives a point. The definitions follow POV-Ray
// 3.7.0.10's (its pattern.cpp and pigment.cpp), value for value.
#pragma once

#include "trace/ir.h"

namespace povc::trace {

using Vec3 = ir::Vec3;

// sin(2 pi v), as POV-Ray's cycloidal() computes it.
double cycloidal(double v);
// 0 -> 1 -> 0 over each unit interval.
double triangle_wave(double v);

// The pattern's own value at q (pattern space, after the turbulence's displacement), before
// frequency, phase and wave.
double pattern_raw(const ir::Pattern& p, const Vec3& q);
// The value that picks the map's entries: the raw value through frequency, phase and wave (the
// discrete patterns, checker, hexagon and brick, give their index as it is).
double pattern_value(const ir::Pattern& p, const Vec3& q);
// Where a pattern is evaluated for a world point: its transform, then its turbulence.
Vec3 pattern_point(const ir::Pattern& p, const Vec3& world);

// The colour pigment `pigment` gives the world point `point` (a plain colour gives itself).
ir::Pigment evaluate_pigment(const ir::Scene& scene, const ir::Pigment& pigment, const Vec3& point);
// Whether any colour the pigment can give has a filter or transmit channel.
bool may_transmit(const ir::Scene& scene, const ir::Pigment& pigment);

// The colour of a ray that meets nothing: the sky_sphere's pigments at its direction, over the
// background.
Vec3 sky_colour(const ir::Scene& scene, const Vec3& direction);

// The scene's fogs over `colour`, seen along a ray from `origin` in the unit direction
// `direction` that went `depth` far.
Vec3 apply_fogs(const std::vector<ir::Fog>& fogs, const Vec3& origin, const Vec3& direction, double depth,
                const Vec3& colour);

}  // namespace povc::trace
