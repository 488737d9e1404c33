// The plane curves of POV-Ray's prism and lathe: each segment a cubic A w^3 + B w^2 + C w + D
// (0 <= w <= 1) through the written points, with POV-Ray's coefficients for each spline kind.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "trace/shape/polynomial.h"

namespace povc::trace {

using Vec2 = glm::dvec2;

enum class SplineKind : uint8_t { Linear, Quadratic, Cubic, Bezier };

struct CurveSegment {
  Vec2 a{0.0}, b{0.0}, c{0.0}, d{0.0};
  Vec2 lo{0.0}, hi{0.0};  // its box, extremes between the ends included

  Vec2 at(double w) const { return ((a * w + b) * w + c) * w + d; }
  Vec2 tangent(double w) const { return (3.0 * a * w + 2.0 * b) * w + c; }
};

// How many points a segment of this kind reads from its first: 2, 3 or 4.
inline int points_per_segment(SplineKind k) {
  return k == SplineKind::Linear ? 2 : k == SplineKind::Quadratic ? 3 : 4;
}

// The segment whose points start at p[0]: linear from p[0] to p[1]; quadratic from p[1] to p[2]
// (p[0] sets the slope); cubic (Catmull-Rom) from p[1] to p[2]; bezier from p[0] to p[3] with
// p[1], p[2] as control points.
CurveSegment curve_segment(SplineKind kind, const Vec2* p);

// The segment's parameter at the point q of its curve (a hit's, for its normal).
double parameter_at(const CurveSegment& s, const Vec2& q);

// For the listings: the points as "<u, v>" joined by `separator`, and as flat numbers.
std::string points_text(const std::vector<Vec2>& points, std::string_view separator);
std::vector<double> point_values(const std::vector<Vec2>& points);

// Roots of c0 w^3 + c1 w^2 + c2 w + c3 (lower degrees where leading terms vanish) with
// 0 <= w <= 1, the ends included as in POV-Ray.
int roots_in_unit(double c0, double c1, double c2, double c3, double w[3]);

}  // namespace povc::trace
