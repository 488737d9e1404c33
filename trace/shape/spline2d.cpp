#include "trace/shape/spline2d.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace povc::trace {

CurveSegment curve_segment(SplineKind kind, const Vec2* p) {
  CurveSegment s;
  Vec2 ends[4];  // points whose box bounds the segment
  switch (kind) {
    case SplineKind::Linear:
      s.c = p[1] - p[0];
      s.d = p[0];
      ends[0] = ends[2] = p[0];
      ends[1] = ends[3] = p[1];
      break;
    case SplineKind::Quadratic:
      s.b = 0.5 * p[0] - p[1] + 0.5 * p[2];
      s.c = -0.5 * p[0] + 0.5 * p[2];
      s.d = p[1];
      ends[0] = ends[2] = p[1];
      ends[1] = ends[3] = p[2];
      break;
    case SplineKind::Cubic:
      s.a = -0.5 * p[0] + 1.5 * p[1] - 1.5 * p[2] + 0.5 * p[3];
      s.b = p[0] - 2.5 * p[1] + 2.0 * p[2] - 0.5 * p[3];
      s.c = -0.5 * p[0] + 0.5 * p[2];
      s.d = p[1];
      ends[0] = ends[2] = p[1];
      ends[1] = ends[3] = p[2];
      break;
    case SplineKind::Bezier:
      s.a = p[3] - 3.0 * p[2] + 3.0 * p[1] - p[0];
      s.b = 3.0 * p[2] - 6.0 * p[1] + 3.0 * p[0];
      s.c = 3.0 * p[1] - 3.0 * p[0];
      s.d = p[0];
      for (int k = 0; k < 4; ++k) ends[k] = p[k];  // the control points hold the curve
      break;
  }
  s.lo = glm::min(glm::min(ends[0], ends[1]), glm::min(ends[2], ends[3]));
  s.hi = glm::max(glm::max(ends[0], ends[1]), glm::max(ends[2], ends[3]));
  if (kind == SplineKind::Quadratic || kind == SplineKind::Cubic) {
    // The curve may bulge past its end points: add its extremes within the segment.
    for (int axis = 0; axis < 2; ++axis) {
      const double c[3] = {3.0 * s.a[axis], 2.0 * s.b[axis], s.c[axis]};
      double w[2];
      const int n = real_roots(c, 2, 0.0, 1.0, w);
      for (int r = 0; r < n; ++r) {
        const double v = s.at(w[r])[axis];
        s.lo[axis] = std::min(s.lo[axis], v);
        s.hi[axis] = std::max(s.hi[axis], v);
      }
    }
  }
  return s;
}

double parameter_at(const CurveSegment& s, const Vec2& q) {
  double best = 0, best_d = INFINITY;
  for (int axis = 0; axis < 2; ++axis) {
    double w[3];
    const int n = roots_in_unit(s.a[axis], s.b[axis], s.c[axis], s.d[axis] - q[axis], w);
    for (int k = 0; k < n; ++k) {
      const Vec2 e = s.at(w[k]) - q;
      const double dist = glm::dot(e, e);
      if (dist < best_d) {
        best_d = dist;
        best = w[k];
      }
    }
  }
  return best;
}

std::string points_text(const std::vector<Vec2>& points, std::string_view separator) {
  std::string out;
  for (const Vec2& q : points) out += fmt::format("{}<{}, {}>", separator, q.x + 0.0, q.y + 0.0);
  return out;
}

std::vector<double> point_values(const std::vector<Vec2>& points) {
  std::vector<double> v;
  v.reserve(2 * points.size());
  for (const Vec2& q : points) {
    v.push_back(q.x);
    v.push_back(q.y);
  }
  return v;
}

int roots_in_unit(double c0, double c1, double c2, double c3, double w[3]) {
  const double c[4] = {c0, c1, c2, c3};
  constexpr double kSlack = 1e-9;
  const int n = real_roots(c, 3, -kSlack, 1 + kSlack, w);
  for (int i = 0; i < n; ++i) w[i] = std::clamp(w[i], 0.0, 1.0);
  return n;
}

}  // namespace povc::trace
