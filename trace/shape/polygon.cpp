// The polygon as POV-Ray 3.7.0.10's polygon.cpp traces it: its points taken into a frame of their
// own (origin at the first point, w normal to the plane), the ray met with the plane z = 0 there
// with a unit direction, then Eric Haines's crossings test of the hit in that plane, the
// sub-polygons one after another.
#include "trace/shape/polygon.h"

#include <fmt/format.h>

#include <cmath>

namespace povc::trace {
namespace {

// POV-Ray's polygon tolerances.
constexpr double kDepthTolerance = 1e-8;
constexpr double kZeroTolerance = 1e-10;
constexpr double kSmallTolerance = 1e-3;

class Polygon final : public ir::ShapeModel {
 public:
  Polygon(std::vector<Vec3> points, const Vec3& o, const Vec3& u, const Vec3& v, const Vec3& w)
      : points_(std::move(points)), o_(o), u_(u), v_(v), w_(w) {
    for (const Vec3& p : points_) {
      const Vec3 q = p - o_;
      flat_.push_back({glm::dot(q, u_), glm::dot(q, v_)});
    }
    lo_ = Vec3(std::numeric_limits<double>::infinity());
    hi_ = -lo_;
    for (const glm::dvec2& f : flat_) {
      const Vec3 p = o_ + f.x * u_ + f.y * v_;
      lo_ = glm::min(lo_, p);
      hi_ = glm::max(hi_, p);
    }
    for (int a = 0; a < 3; ++a)
      if (hi_[a] - lo_[a] < kSmallTolerance) {
        lo_[a] -= kSmallTolerance;
        hi_[a] += kSmallTolerance;
      }
  }

  std::string_view keyword() const override { return "polygon"; }
  ir::Aabb bounds() const override { return {lo_, hi_}; }

  bool intersect(const Vec3& origin, const Vec3& direction, double tmin, double tmax,
                 ShapeHit& hit) const override {
    // Into the polygon's frame.
    const Vec3 q = origin - o_;
    const Vec3 p(glm::dot(q, u_), glm::dot(q, v_), glm::dot(q, w_));
    Vec3 d(glm::dot(direction, u_), glm::dot(direction, v_), glm::dot(direction, w_));
    const double len = glm::length(d);
    if (!(len > 0)) return false;
    d /= len;
    if (std::abs(d.z) < kZeroTolerance) return false;
    const double depth = -p.z / d.z;
    if (depth < kDepthTolerance || depth > kMaxDistance) return false;
    if (!inside_2d(p.x + depth * d.x, p.y + depth * d.y)) return false;
    const double t = depth / len;
    if (!(t > tmin && t < tmax)) return false;
    hit.t = t;
    return true;
  }

  Vec3 normal(const Vec3&, const ShapeHit&) const override { return w_; }
  bool inside(const Vec3&) const override { return false; }

  std::string describe() const override { return fmt::format("polygon points {}", points_.size()); }
  std::string sdl() const override {
    std::string out = fmt::format("polygon {{ {}", points_.size());
    for (const Vec3& p : points_) out += fmt::format(", <{}, {}, {}>", p.x, p.y, p.z);
    return out;
  }
  std::vector<double> values() const override { return {lo_.x, lo_.y, lo_.z, hi_.x, hi_.y, hi_.z}; }

 private:
  // The crossings test along +x from (tx, ty); a point equal to a sub-polygon's first ends it.
  bool inside_2d(double tx, double ty) const {
    const size_t n = flat_.size();
    size_t first = 0, a = 0, b = 1;
    bool above_a = flat_[a].y >= ty;
    bool in = false;
    for (size_t i = 1; i < n;) {
      const bool above_b = flat_[b].y >= ty;
      if (above_a != above_b) {
        const glm::dvec2 &v0 = flat_[a], &v1 = flat_[b];
        if (((v1.y - ty) * (v0.x - v1.x) >= (v1.x - tx) * (v0.y - v1.y)) == above_b) in = !in;
      }
      if (i + 2 < n && flat_[b] == flat_[first]) {
        a = ++i;
        b = ++i;
        above_a = flat_[a].y >= ty;
        first = a;
      } else {
        a = b;
        b = ++i;
        above_a = above_b;
      }
    }
    return in;
  }

  std::vector<Vec3> points_;
  std::vector<glm::dvec2> flat_;
  Vec3 o_, u_, v_, w_;
  Vec3 lo_{0.0}, hi_{0.0};
};

}  // namespace

ir::ModelRef make_polygon(const std::vector<Vec3>& points) {
  // Compute_Polygon's frame: u along the first point that differs from the origin, w normal to the
  // first point after it off their line.
  const size_t n = points.size();
  const Vec3 o = points[0];
  Vec3 u(0.0), v(0.0), w(0.0);
  size_t i = 1;
  for (; i < n; ++i) {
    u = points[i] - o;
    if (glm::dot(u, u) > kEpsilon) break;
  }
  if (i == n) return nullptr;
  for (++i; i < n; ++i) {
    v = points[i] - o;
    w = glm::cross(u, v);
    if (glm::dot(v, v) > kEpsilon && glm::dot(w, w) > kEpsilon) break;
  }
  if (i >= n) return nullptr;
  u = glm::cross(v, w);
  v = glm::cross(w, u);
  u = glm::normalize(u);
  v = glm::normalize(v);
  w = glm::normalize(w);
  for (const Vec3& p : points)
    if (std::abs(glm::dot(p - o, w)) > kZeroTolerance) return nullptr;  // not in one plane
  return std::make_shared<Polygon>(points, o, u, v, w);
}

}  // namespace povc::trace
