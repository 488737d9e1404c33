// text { ttf "font" "string" thickness, offset }: glyph outlines extruded from z = 0 to
// z = thickness, as POV-Ray 3.7 traces them. The font is read in lower/shape/font.cpp; this is
// the geometry of the outlines it gives, in em units (the font's em square is 1 unit).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "trace/ir.h"
#include "trace/ray.h"

namespace povc::trace {

// One piece of an outline, in the order POV-Ray walks a contour: a straight line from (x0, y0)
// to (x1, y1), or a quadratic Bezier from (x0, y0) through the control point (x1, y1) to
// (x2, y2), also held as x(s) = xt2 s^2 + xt1 s + xt0 (and y) for 0 <= s <= 1.
struct GlyphSegment {
  bool curve = false;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  double xt2 = 0, xt1 = 0, xt0 = 0, yt2 = 0, yt1 = 0, yt0 = 0;
};

// A glyph's outline (its closed contours as segments) and its box, both in em units.
struct GlyphOutline {
  std::vector<GlyphSegment> segments;
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;
};

// The segments of one closed contour as POV-Ray reads a TrueType contour: it starts at point 0
// (on the curve or not), an off-curve point is the control point of a quadratic whose far end
// is the next point, or the midpoint with it when that is off-curve too, and the contour closes
// back to point 0. Appended to `out`; zero-length lines are left out (they cross nothing).
void add_contour(const std::vector<double>& x, const std::vector<double>& y,
                 const std::vector<bool>& on_curve, std::vector<GlyphSegment>& out);

// A glyph where the layout puts it: its outline moved by (x, y).
struct PlacedGlyph {
  std::shared_ptr<const GlyphOutline> outline;
  double x = 0, y = 0;
};

// Whether (x, y) is inside the outline: POV-Ray's crossing count (even-odd), with its rules for
// crossings at the ends of segments.
bool inside_outline(const GlyphOutline& outline, double x, double y);

// `sdl` is the text's SDL up to its modifiers ("text { ttf \"timrom.ttf\" \"Hi\" 1, <0, 0, 0>"),
// `describe` its --dump-ir line.
ir::ModelRef make_text(std::vector<PlacedGlyph> glyphs, double thickness, std::string sdl,
                       std::string describe);

}  // namespace povc::trace
