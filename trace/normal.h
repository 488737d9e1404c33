// POV-Ray 3.7's surface normal patterns: how `normal { ... }` tilts the normal a surface is shaded
// with. The definitions follow POV-Ray 3.7.0.10's (its normal.cpp), value for value.
#pragma once

#include "trace/ir.h"

namespace povc::trace {

using Vec3 = ir::Vec3;

// The normal `n` (unit, facing the ray) tilted by the normal pattern normals[index] at the world
// point `point`; unit length. `number_of_waves` is the scene's (ripples and waves sum that many).
// A normal_map's entries are normals of the same list.
Vec3 perturb_normal(const std::vector<ir::Normal>& normals, uint32_t index, const Vec3& point, const Vec3& n,
                    int number_of_waves);

// The mirror direction of the unit ray direction `d` off the tilted normal `n`, kept on the
// ray's side of the surface's own normal `raw` as POV-Ray does (a tilted normal could send it
// into the surface); unit length.
Vec3 reflect_tilted(const Vec3& d, const Vec3& n, const Vec3& raw);

// POV-Ray's quilt_cubic: the quilted pattern's profile, 0 at t = 0 and 1 at t = 1.
double quilt_cubic(double t, double control0, double control1);

// A slope_map's height at the pattern value `v` (Hermite cubic between the entries around it).
double slope_map_value(const std::vector<ir::SlopeMapEntry>& map, double v);

}  // namespace povc::trace
