// The bicubic patch as POV-Ray 3.7.0.10's bezier.cpp traces it. POV-Ray moves the control points
// themselves (the splitting depends on the patch's size), so a placed patch is split in world
// space and the object-space ray taken there. Its sub-patches are the leaves of POV-Ray's
// bezier_tree_builder (type 0 splits the same way for each ray), each two triangles
// (corners 00 03 33 and 00 33 30); the nearest crossing of any of them is the hit.
#include "trace/shape/bicubic_patch.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <vector>

#include "trace/bvh.h"
#include "trace/parallel.h"

namespace povc::trace {
namespace {

using Patch = std::array<std::array<Vec3, 4>, 4>;
using Mat4 = ir::Mat4;

constexpr double kBezierEpsilon = 1e-10;
constexpr double kBezierTolerance = 1e-5;
constexpr double kPovEpsilon = 1e-10;

Vec3 half(const Vec3& a, const Vec3& b) { return 0.5 * (a + b); }

// bezier_split_left_right: the halves in u.
void split_u(const Patch& p, Patch& left, Patch& right) {
  for (int i = 0; i < 4; ++i) {
    Vec3 t1[4], t2[4];
    t1[0] = p[0][i];
    t1[1] = half(p[0][i], p[1][i]);
    const Vec3 h = half(p[1][i], p[2][i]);
    t1[2] = half(t1[1], h);
    t2[2] = half(p[2][i], p[3][i]);
    t2[1] = half(h, t2[2]);
    t1[3] = half(t1[2], t2[1]);
    t2[0] = t1[3];
    t2[3] = p[3][i];
    for (int j = 0; j < 4; ++j) {
      left[j][i] = t1[j];
      right[j][i] = t2[j];
    }
  }
}

// bezier_split_up_down: the halves in v.
void split_v(const Patch& p, Patch& bottom, Patch& top) {
  for (int i = 0; i < 4; ++i) {
    Vec3 t1[4], t2[4];
    t1[0] = p[i][0];
    t1[1] = half(p[i][0], p[i][1]);
    const Vec3 h = half(p[i][1], p[i][2]);
    t1[2] = half(t1[1], h);
    t2[2] = half(p[i][2], p[i][3]);
    t2[1] = half(h, t2[2]);
    t1[3] = half(t1[2], t2[1]);
    t2[0] = t1[3];
    t2[3] = p[i][3];
    for (int j = 0; j < 4; ++j) {
      bottom[i][j] = t1[j];
      top[i][j] = t2[j];
    }
  }
}

bool distinct(const Vec3& a, const Vec3& b) { return !(std::abs(glm::length(a - b)) < kPovEpsilon); }

// determine_subpatch_flatness: the farthest control point from the plane of three corners, or
// -1 when the corners are degenerate.
double flatness_of(const Patch& p) {
  Vec3 v0 = p[0][0], v1 = p[0][3], v2;
  if (!distinct(v0, v1)) {
    v1 = p[3][3];
    if (!distinct(v0, v1)) return -1;
    v2 = p[3][0];
    if (!distinct(v0, v1) || !distinct(v1, v2)) return -1;
  } else {
    v2 = p[3][0];
    if (!distinct(v0, v1)) {
      v2 = p[3][3];
      if (!distinct(v0, v2) || !distinct(v1, v2)) return -1;
    } else if (!distinct(v1, v2)) {
      return -1;
    }
  }
  // subpatch_normal
  const Vec3 a = v0 - v1, b = v2 - v1;
  Vec3 n = glm::cross(a, b);
  const double len2 = glm::dot(n, n);
  if (len2 <= kBezierEpsilon * glm::dot(a, a) * glm::dot(b, b)) return -1;
  n /= std::sqrt(len2);
  const double d = -glm::dot(n, v0);
  double dist = 0;
  for (const auto& row : p)
    for (const Vec3& q : row) {
      const double nl = glm::length(n);
      const double e = nl < kPovEpsilon ? 0.0 : (glm::dot(q, n) + d) / nl;
      dist = std::max(dist, std::abs(e));
    }
  return dist;
}

// bezier_value: the patch's unit normal at (u, v) (<1, 0, 0> where it has none).
Vec3 patch_normal(const Patch& cp, double u0, double v0) {
  constexpr double C[] = {1.0, 3.0, 3.0, 1.0};
  double u[4], uu[4], v[4], vv[4], du[4], duu[4], dv[4], dvv[4];
  u[0] = uu[0] = v[0] = vv[0] = 1.0;
  du[0] = duu[0] = dv[0] = dvv[0] = 0.0;
  for (int i = 1; i < 4; ++i) {
    u[i] = u[i - 1] * u0;
    uu[i] = uu[i - 1] * (1.0 - u0);
    v[i] = v[i - 1] * v0;
    vv[i] = vv[i - 1] * (1.0 - v0);
    du[i] = i * u[i - 1];
    duu[i] = -i * uu[i - 1];
    dv[i] = i * v[i - 1];
    dvv[i] = -i * vv[i - 1];
  }
  Vec3 U(0.0), V(0.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double c = C[i] * C[j];
      const double ut = u[i] * uu[3 - i], vt = v[j] * vv[3 - j];
      U += c * vt * (du[i] * uu[3 - i] + u[i] * duu[3 - i]) * cp[i][j];
      V += c * ut * (dv[j] * vv[3 - j] + v[j] * dvv[3 - j]) * cp[i][j];
    }
  const Vec3 n = glm::cross(U, V);
  const double t = glm::dot(n, n);
  if (t > kBezierEpsilon * glm::dot(U, U) * glm::dot(V, V)) return n / std::sqrt(t);
  return {1, 0, 0};
}

// One triangle of a sub-patch: corners, their (u, v), and what intersect_subpatch precomputes.
struct Tri {
  Vec3 p0, e1, e2;    // p0 and the edges to the other corners
  Vec3 f1, f2, n;     // the dual vectors of e1, e2 (barycentric a, b) and the unit normal
  double u[3], v[3];  // the corners' patch coordinates
  bool usable;
};

Tri make_tri(const Vec3& p0, const Vec3& p1, const Vec3& p2, const double (&u)[3], const double (&v)[3]) {
  Tri t{};
  t.p0 = p0;
  t.e1 = p1 - p0;
  t.e2 = p2 - p0;
  for (int k = 0; k < 3; ++k) {
    t.u[k] = u[k];
    t.v[k] = v[k];
  }
  const Vec3 c = glm::cross(t.e1, t.e2);
  const double d = glm::dot(c, c);
  t.usable = d > kBezierEpsilon * glm::dot(t.e2, t.e2) * glm::dot(t.e1, t.e1);
  if (!t.usable) return t;
  t.n = c / std::sqrt(d);
  const double det = glm::dot(t.e1, glm::cross(t.e2, t.n));
  if (std::abs(det) < kPovEpsilon) {
    t.usable = false;
    return t;
  }
  t.f1 = glm::cross(t.e2, t.n) / det;
  t.f2 = glm::cross(t.n, t.e1) / det;
  return t;
}

class BicubicPatch final : public ir::ShapeModel {
 public:
  BicubicPatch(const BicubicPatchParams& p, const Mat4& to_world) : p_(p), to_world_(to_world) {
    Patch world;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) world[i][j] = Vec3(to_world * glm::dvec4(p.points[i][j], 1.0));
    world_ = world;
    build(world, 0, 1, 0, 1, 0);
    std::vector<uint32_t> ids(tris_.size());
    for (uint32_t k = 0; k < ids.size(); ++k) ids[k] = k;
    Workers one(1);
    tree_.build(
        [&](uint32_t k) {
          const Tri& t = tris_[k];
          const Vec3 a = t.p0, b = t.p0 + t.e1, c = t.p0 + t.e2;
          return ir::Aabb{glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c))};
        },
        ids, one);
    lo_ = Vec3(std::numeric_limits<double>::infinity());
    hi_ = -lo_;
    for (const auto& row : p.points)
      for (const Vec3& q : row) {
        lo_ = glm::min(lo_, q);
        hi_ = glm::max(hi_, q);
      }
  }

  std::string_view keyword() const override { return "bicubic_patch"; }
  ir::Aabb bounds() const override { return {lo_, hi_}; }

  bool intersect(const Vec3& o, const Vec3& d, double tmin, double tmax, ShapeHit& hit) const override {
    const Ray world{Vec3(to_world_ * glm::dvec4(o, 1.0)), glm::dmat3(to_world_) * d};
    double best = tmax;
    int found = -1;
    uint64_t box_tests = 0;
    tree_.traverse<true>(world, tmin, best, box_tests, [&](uint32_t position, double& limit) {
      const uint32_t k = tree_.order()[position];
      double t = 0;
      if (crosses(tris_[k], world, t) && t > tmin && t < limit) {
        limit = best = t;
        found = static_cast<int>(k);
      }
      return false;
    });
    if (found < 0) return false;
    hit.t = best;
    hit.part = found;
    return true;
  }

  // The corners' patch normals blended by the hit's barycentric coordinates (intersect_subpatch),
  // in world space, then taken to object space so that the object's transform gives it back.
  Vec3 normal(const Vec3& p, const ShapeHit& hit) const override {
    const Tri& t = tris_[static_cast<size_t>(hit.part)];
    const Vec3 q = Vec3(to_world_ * glm::dvec4(p, 1.0)) - t.p0;
    const double a = glm::dot(q, t.f1), b = glm::dot(q, t.f2), r = 1.0 - a - b;
    Vec3 n = r * patch_normal(world_, t.u[0], t.v[0]) + a * patch_normal(world_, t.u[1], t.v[1]) +
             b * patch_normal(world_, t.u[2], t.v[2]);
    const double len2 = glm::dot(n, n);
    n = len2 > kBezierEpsilon ? n / std::sqrt(len2) : Vec3(1, 0, 0);
    return glm::transpose(glm::dmat3(to_world_)) * n;
  }

  bool inside(const Vec3&) const override { return false; }

  std::string describe() const override {
    return fmt::format("bicubic_patch type {} u_steps {} v_steps {} flatness {:g} triangles {}", p_.type, p_.u_steps,
                       p_.v_steps, p_.flatness, tris_.size());
  }
  std::string sdl() const override {
    std::string out = fmt::format("bicubic_patch {{ type {} u_steps {} v_steps {} flatness {}", p_.type, p_.u_steps,
                                  p_.v_steps, p_.flatness);
    for (const auto& row : p_.points)
      for (const Vec3& q : row) out += fmt::format(", <{}, {}, {}>", q.x, q.y, q.z);
    return out;
  }
  std::vector<double> values() const override {
    std::vector<double> out{p_.flatness};
    for (const auto& row : p_.points)
      for (const Vec3& q : row) out.insert(out.end(), {q.x, q.y, q.z});
    return out;
  }

  ir::ModelRef placed(const Mat4& to_world) const override {
    return std::make_shared<BicubicPatch>(p_, to_world);
  }

 private:
  // bezier_tree_builder: a leaf where the sub-patch is flat enough or split U and V times.
  void build(const Patch& p, double u0, double u1, double v0, double v1, int depth) {
    const double f = flatness_of(p);
    const bool flat = f >= 0 && f < p_.flatness;
    const bool u_done = depth >= p_.u_steps, v_done = depth >= p_.v_steps;
    if (flat || (u_done && v_done)) {
      leaf(p, u0, u1, v0, v1);
      return;
    }
    Patch a, b, c, d;
    if (u_done) {
      split_v(p, a, b);
      build(a, u0, u1, v0, (v0 + v1) / 2.0, depth + 1);
      build(b, u0, u1, (v0 + v1) / 2.0, v1, depth + 1);
    } else if (v_done) {
      split_u(p, a, b);
      build(a, u0, (u0 + u1) / 2.0, v0, v1, depth + 1);
      build(b, (u0 + u1) / 2.0, u1, v0, v1, depth + 1);
    } else {
      Patch left, right;
      split_u(p, left, right);
      split_v(left, a, b);
      split_v(right, c, d);
      const double um = (u0 + u1) / 2.0, vm = (v0 + v1) / 2.0;
      build(a, u0, um, v0, vm, depth + 1);
      build(b, u0, um, vm, v1, depth + 1);
      build(c, um, u1, v0, vm, depth + 1);
      build(d, um, u1, vm, v1, depth + 1);
    }
  }

  void leaf(const Patch& p, double u0, double u1, double v0, double v1) {
    const double ua[3] = {u0, u0, u1}, va[3] = {v0, v1, v1};
    const double ub[3] = {u0, u1, u1}, vb[3] = {v0, v1, v0};
    tris_.push_back(make_tri(p[0][0], p[0][3], p[3][3], ua, va));
    tris_.push_back(make_tri(p[0][0], p[3][3], p[3][0], ub, vb));
  }

  // intersect_subpatch's depth and inside test.
  static bool crosses(const Tri& t, const Ray& r, double& depth) {
    if (!t.usable) return false;
    const double d = glm::dot(r.direction, t.n);
    if (std::abs(d) < kBezierEpsilon) return false;
    depth = glm::dot(t.p0 - r.origin, t.n) / d;
    if (depth < kBezierTolerance) return false;
    const Vec3 q = r.origin + depth * r.direction - t.p0;
    const double a = glm::dot(q, t.f1), b = glm::dot(q, t.f2);
    return !(a < 0.0 || b < 0.0 || a + b > 1.0);
  }

  BicubicPatchParams p_;
  Mat4 to_world_;
  Patch world_{};
  std::vector<Tri> tris_;
  Vec3 lo_{0.0}, hi_{0.0};
  Bvh tree_;
};

}  // namespace

ir::ModelRef make_bicubic_patch(const BicubicPatchParams& params) {
  return std::make_shared<BicubicPatch>(params, Mat4(1.0));
}

}  // namespace povc::trace
