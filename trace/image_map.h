// Images mapped onto space as POV-Ray 3.7.0.10 maps them (its imageutil.cpp): image_map's
// colours, image_pattern's values and bump_map's normals, at a point in pattern space.
//
// The map types take the point to the unit square: planar (0) from x and y, spherical (1) from
// the direction's longitude about y (0 at +x, rising towards +z) and latitude, cylindrical (2)
// from that longitude and y, torus (5) from the angles around y and around the ring of radius
// 1. The square's y = 0 is the image's bottom row; it repeats, unless `once`.
#pragma once

#include "trace/ir.h"

namespace povc::trace {

using Vec3 = ir::Vec3;

// Where q falls on the image, in pixels (x right from the left edge, y down from the top), or
// false if it falls off the image (`once`, or a point the map type cannot place).
bool image_position(const ir::ImageMap& map, const Vec3& q, double& x, double& y);

// The colour at the image position (x, y), through the map's interpolation; `index` is the
// palette index there (interpolated and truncated), or -1 for an image without a palette.
ir::ImagePixel image_colour_at(const ir::ImageMap& map, double x, double y, int& index);

// image_map: the image's colour at q; off the image, clear (white, transmit 1).
ir::Pigment image_map_pigment(const ir::ImageMap& map, const Vec3& q);

// image_pattern: the grey (0.297 red + 0.589 green + 0.114 blue) at q, or with use_alpha the
// transparency (the red of an image without alpha); 0 off the image; clipped to 0..1.
double image_pattern_value(const ir::ImageMap& map, const Vec3& q);

// bump_map: the normal `n` (pattern space) replaced by the slope of the image's grey (or its
// index, with use_index) around q, `amount` (bump_size) high; `n` as it is off the image.
Vec3 bump_map_normal(const ir::ImageMap& map, double amount, const Vec3& q, const Vec3& n);

}  // namespace povc::trace
