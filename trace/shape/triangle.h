// Flat and smooth triangles, kept in world space. POV-Ray's method: intersect the plane, then test
// the point against the three edges in the projection that drops the normal's largest axis. A
// smooth triangle interpolates its vertex normals (barycentric, in POV-Ray's u/v form).
// Triangles have no inside.
#pragma once

#include <cmath>
#include <utility>

#include "trace/ray.h"
#include "trace/shape/shape_hit.h"

namespace povc::trace {

struct TriangleShape {
  Vec3 p1{0.0}, p2{1.0, 0.0, 0.0}, p3{0.0, 1.0, 0.0};
  Vec3 normal{0.0, 0.0, 1.0};  // unit
  double distance = 0;         // normal . P1
  int axis = 2;                // the normal's largest axis, dropped for the edge tests
  bool degenerate = false;     // zero area: never hit
};

// What a smooth triangle adds to its flat face: the vertex normals and how to interpolate them.
struct SmoothNormals {
  Vec3 n1{0.0}, n2{0.0}, n3{0.0};
  Vec3 perp{0.0};  // (P - p1) . perp goes from 0 at p1 to 1 on the edge p2 p3
  int v_axis = 0;  // the largest axis of p3 - p2
};

struct SmoothTriangleShape {
  TriangleShape flat;
  SmoothNormals normals;
};

namespace detail {
inline int largest_axis(const Vec3& v) {
  const double x = std::abs(v.x), y = std::abs(v.y), z = std::abs(v.z);
  return (x > y) ? ((x > z) ? 0 : 2) : ((y > z) ? 1 : 2);
}
// The two axes kept by the projection that drops `axis`.
inline std::pair<int, int> kept_axes(int axis) {
  return axis == 0 ? std::pair{1, 2} : axis == 1 ? std::pair{0, 2} : std::pair{0, 1};
}
// POV-Ray orders the vertices so that all three edge tests have the same sign; true if p1 and p2
// must be swapped for that.
inline bool needs_swap(const TriangleShape& t) {
  const auto [s, r] = kept_axes(t.axis);
  return (t.p2[s] - t.p3[s]) * (t.p2[r] - t.p1[r]) < (t.p2[r] - t.p3[r]) * (t.p2[s] - t.p1[s]);
}
}  // namespace detail

// swapped, if given, tells whether p1 and p2 were exchanged (see needs_swap).
inline TriangleShape make_triangle(const Vec3& a, const Vec3& b, const Vec3& c, bool* swapped = nullptr) {
  TriangleShape t{a, b, c};
  if (swapped) *swapped = false;
  const Vec3 n = glm::cross(a - b, c - b);
  const double len = glm::length(n);
  if (len == 0.0) {
    t.degenerate = true;
    return t;
  }
  t.normal = n / len;
  t.distance = glm::dot(t.normal, a);
  t.axis = detail::largest_axis(t.normal);
  if (detail::needs_swap(t)) {
    std::swap(t.p1, t.p2);
    if (swapped) *swapped = true;
  }
  return t;
}

// POV-Ray also calls a smooth triangle degenerate (and never hits it) when its vertex normals do
// not all lie on the same side of the face.
inline SmoothTriangleShape make_smooth_triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& na,
                                                const Vec3& nb, const Vec3& nc) {
  SmoothTriangleShape s;
  bool swapped = false;
  s.flat = make_triangle(a, b, c, &swapped);
  SmoothNormals& m = s.normals;
  m.n1 = swapped ? nb : na;
  m.n2 = swapped ? na : nb;
  m.n3 = nc;
  TriangleShape& t = s.flat;
  if (t.degenerate) return s;
  m.v_axis = detail::largest_axis(t.p3 - t.p2);
  const Vec3 edge = glm::normalize(t.p2 - t.p3);
  const Vec3 to_p1 = t.p1 - t.p3;
  const Vec3 perp = glm::normalize(edge * glm::dot(to_p1, edge) - to_p1);
  m.perp = perp / -glm::dot(to_p1, perp);
  const double x = glm::dot(t.normal, m.n1), y = glm::dot(t.normal, m.n2), z = glm::dot(t.normal, m.n3);
  if (!((x < 0 && y < 0 && z < 0) || (x > 0 && y > 0 && z > 0))) t.degenerate = true;
  return s;
}

inline bool intersect(const TriangleShape& t, const Vec3& o, const Vec3& d, double tmin, double tmax,
                      ShapeHit& hit) {
  if (t.degenerate) return false;
  const double n_dot_d = glm::dot(t.normal, d);
  if (std::abs(n_dot_d) < kEpsilon) return false;
  const double depth = (t.distance - glm::dot(t.normal, o)) / n_dot_d;
  if (!(depth > tmin && depth < tmax)) return false;
  const auto [i, j] = detail::kept_axes(t.axis);
  const double s = o[i] + depth * d[i], r = o[j] + depth * d[j];
  if ((t.p2[i] - s) * (t.p2[j] - t.p1[j]) < (t.p2[j] - r) * (t.p2[i] - t.p1[i])) return false;
  if ((t.p3[i] - s) * (t.p3[j] - t.p2[j]) < (t.p3[j] - r) * (t.p3[i] - t.p2[i])) return false;
  if ((t.p1[i] - s) * (t.p1[j] - t.p3[j]) < (t.p1[j] - r) * (t.p1[i] - t.p3[i])) return false;
  hit.t = depth;
  return true;
}

inline Vec3 normal(const TriangleShape& t, const Vec3&, const ShapeHit&) { return t.normal; }

// The interpolated (unnormalised) normal at p on the face.
inline Vec3 normal(const TriangleShape& flat, const SmoothNormals& t, const Vec3& p) {
  const Vec3 from_p1 = p - flat.p1;
  const double u = glm::dot(from_p1, t.perp);
  if (u < kEpsilon) return t.n1;
  const int k = t.v_axis;
  const double v = (from_p1[k] / u + flat.p1[k] - flat.p2[k]) / (flat.p3[k] - flat.p2[k]);
  return t.n1 + u * (t.n2 - t.n1 + v * (t.n3 - t.n2));
}

inline bool inside(const TriangleShape&, const Vec3&) { return false; }

}  // namespace povc::trace
