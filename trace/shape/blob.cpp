// The blob as POV-Ray 3.7 traces it. Each component becomes one or more elements (a cylinder is
// its body and two half spheres). Along a ray every element is active over one interval; the
// sorted ends of those intervals split the ray into pieces on each of which the density is one
// quartic in the ray parameter, the sum of the active elements' quartics, solved there with
// Sturm sequences. POV-Ray's tolerances are kept: hits nearer than 0.01 are not surfaces, a
// point is inside when the density is above the threshold less 1e-6.
#include "trace/shape/blob.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "trace/shape/polynomial.h"

namespace povc::trace {
namespace {

// POV-Ray's constants (frame.h and blob.cpp).
constexpr double kBlobEpsilon = 1e-10;
constexpr double kSmallTolerance = 1e-3;
constexpr double kDepthTolerance = 1e-2;
constexpr double kInsideTolerance = 1e-6;
constexpr double kMaxDistance = 1e7;
constexpr double kBoundHuge = 2e10;

enum class ElementKind { Sphere, Ellipsoid, Cylinder, BaseCap, ApexCap };

// One element: density c0 r^4 + c1 r^2 + c2 where r^2 < rad2, r measured in the element's own
// space (local = lin * p + off), from `center` (spheres), the z axis (cylinder) or the ends.
struct Element {
  ElementKind kind = ElementKind::Sphere;
  Vec3 center{0.0};
  double rad2 = 1, len = 0;
  double c0 = 0, c1 = 0, c2 = 0;
  glm::dmat3 lin{1.0};
  Vec3 off{0.0};
  Vec3 bound_center{0.0};  // POV-Ray's bounding sphere, in blob space
  double bound_r2 = 0;

  Vec3 local(const Vec3& p) const { return lin * p + off; }
};

// Where along P + t D (D of unit length) the element is active: [t0, t1], ends nearer than
// `mindist` moved to 0, as POV-Ray's determine_influences does.
bool sphere_interval(const Vec3& v, const Vec3& d, double rad2, double scale, double mindist, double& t0,
                     double& t1) {
  const double b = glm::dot(v, d);
  double disc = b * b - glm::dot(v, v) + rad2;
  if (disc < kBlobEpsilon) return false;
  disc = std::sqrt(disc);
  t1 = (-b + disc) / scale;
  t0 = (-b - disc) / scale;
  if (t1 < mindist) t1 = 0;
  if (t0 < mindist) t0 = 0;
  if (t0 == t1) return false;
  if (t1 < t0) std::swap(t0, t1);
  return true;
}

// A half sphere (base: z <= 0; apex: z >= 0 after the shift by len), cut at its plane.
bool cap_interval(const Element& e, const Vec3& p, const Vec3& d, double mindist, double& t0, double& t1) {
  Vec3 pp = e.local(p);
  Vec3 dd = e.lin * d;
  const double l = glm::length(dd);
  dd /= l;
  const bool apex = e.kind == ElementKind::ApexCap;
  if (apex) pp.z -= e.len;
  const double b = glm::dot(pp, dd);
  double disc = b * b - glm::dot(pp, pp) + e.rad2;
  if (disc < kBlobEpsilon) return false;
  disc = std::sqrt(disc);
  t1 = -b + disc;
  t0 = -b - disc;
  const double z0 = pp.z + t0 * dd.z, z1 = pp.z + t1 * dd.z;
  // The side of the plane the half sphere lies on: for the base z < 0, for the apex z > 0.
  const bool in0 = apex ? z0 > 0 : z0 < 0;
  const bool in1 = apex ? z1 > 0 : z1 < 0;
  if (!in0 && !in1) return false;
  if (!(in0 && in1)) {
    const double t = -pp.z / dd.z;
    if (!in0)
      t0 = t < mindist ? 0 : t;
    else
      t1 = t < mindist ? 0 : t;
  }
  t0 /= l;
  t1 /= l;
  return true;
}

bool cylinder_interval(const Element& e, const Vec3& p, const Vec3& d, double mindist, double& t0,
                       double& t1) {
  const Vec3 pp = e.local(p);
  Vec3 dd = e.lin * d;
  const double l = glm::length(dd);
  dd /= l;
  double lo = kBoundHuge, hi = -kBoundHuge;
  auto take = [&](double t) {
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  };
  const double a = dd.x * dd.x + dd.y * dd.y;
  if (a > kBlobEpsilon) {
    const double b = pp.x * dd.x + pp.y * dd.y;
    const double c = pp.x * pp.x + pp.y * pp.y - e.rad2;
    double disc = b * b - a * c;
    if (disc > kBlobEpsilon) {
      disc = std::sqrt(disc);
      for (const double t : {(-b + disc) / a, (-b - disc) / a}) {
        const double w = pp.z + t * dd.z;
        if (w >= 0 && w <= e.len) take(t);
      }
    }
  }
  if (std::abs(dd.z) > kBlobEpsilon) {
    for (const double z : {0.0, e.len}) {
      const double t = (z - pp.z) / dd.z;
      const double u = pp.x + t * dd.x, v = pp.y + t * dd.y;
      if (u * u + v * v <= e.rad2) take(t);
    }
  }
  t0 = lo / l;
  t1 = hi / l;
  if (t0 < mindist) t0 = 0;
  if (t1 < mindist) t1 = 0;
  return t0 < t1;
}

bool element_interval(const Element& e, const Vec3& p, const Vec3& d, double& t0, double& t1) {
  switch (e.kind) {
    case ElementKind::Sphere: return sphere_interval(p - e.center, d, e.rad2, 1.0, kDepthTolerance, t0, t1);
    case ElementKind::Ellipsoid: {
      Vec3 dd = e.lin * d;
      const double l = glm::length(dd);
      return sphere_interval(e.local(p) - e.center, dd / l, e.rad2, l, kDepthTolerance, t0, t1);
    }
    case ElementKind::Cylinder: return cylinder_interval(e, p, d, kDepthTolerance, t0, t1);
    default: return cap_interval(e, p, d, kDepthTolerance, t0, t1);
  }
}

// The element's quartic in t along P + t D: with r^2 = t2 t^2 + 2 t1 t + t0 the density
// c0 r^4 + c1 r^2 + c2, highest power first.
void element_quartic(const Element& e, const Vec3& p, const Vec3& d, double out[5]) {
  double t0, t1, t2;
  if (e.kind == ElementKind::Sphere) {
    const Vec3 v = p - e.center;
    t0 = glm::dot(v, v);
    t1 = glm::dot(v, d);
    t2 = glm::dot(d, d);
  } else {
    Vec3 pp = e.local(p);
    const Vec3 dd = e.lin * d;
    if (e.kind == ElementKind::Ellipsoid) pp -= e.center;
    if (e.kind == ElementKind::ApexCap) pp.z -= e.len;
    if (e.kind == ElementKind::Cylinder) {
      t0 = pp.x * pp.x + pp.y * pp.y;
      t1 = pp.x * dd.x + pp.y * dd.y;
      t2 = dd.x * dd.x + dd.y * dd.y;
    } else {
      t0 = glm::dot(pp, pp);
      t1 = glm::dot(pp, dd);
      t2 = glm::dot(dd, dd);
    }
  }
  out[0] = e.c0 * t2 * t2;
  out[1] = 4.0 * e.c0 * t1 * t2;
  out[2] = 2.0 * e.c0 * (2.0 * t1 * t1 + t0 * t2) + e.c1 * t2;
  out[3] = 2.0 * t1 * (2.0 * e.c0 * t0 + e.c1);
  out[4] = t0 * (e.c0 * t0 + e.c1) + e.c2;
}

// The element's r^2 at a blob-space point and the vector whose multiple is its gradient, if the
// point is where the element acts.
bool element_at(const Element& e, const Vec3& p, double& r2, Vec3& v) {
  switch (e.kind) {
    case ElementKind::Sphere:
      v = p - e.center;
      r2 = glm::dot(v, v);
      return r2 < e.rad2;
    case ElementKind::Ellipsoid:
      v = e.local(p) - e.center;
      r2 = glm::dot(v, v);
      return r2 < e.rad2;
    case ElementKind::BaseCap:
      v = e.local(p);
      r2 = glm::dot(v, v);
      return v.z <= 0 && r2 <= e.rad2;
    case ElementKind::ApexCap:
      v = e.local(p);
      v.z -= e.len;
      r2 = glm::dot(v, v);
      return v.z >= 0 && r2 <= e.rad2;
    case ElementKind::Cylinder:
      v = e.local(p);
      r2 = v.x * v.x + v.y * v.y;
      if (!(v.z >= 0 && v.z <= e.len && r2 <= e.rad2)) return false;
      v.z = 0;
      return true;
  }
  return false;
}

struct Event {
  double bound;
  uint32_t element;
  bool entering;
};

std::string vec(const Vec3& v) { return fmt::format("<{}, {}, {}>", v.x + 0.0, v.y + 0.0, v.z + 0.0); }

class Blob final : public ir::ShapeModel {
 public:
  Blob(double threshold, std::vector<BlobComponent> components, bool sturm)
      : threshold_(threshold), components_(std::move(components)), sturm_(sturm) {
    for (const BlobComponent& c : components_) add_elements(c);
    bool any = false;
    for (const Element& e : elements_) {
      if (!(e.c2 > 0)) continue;  // POV-Ray's box holds the positive components only
      const double r = std::sqrt(e.bound_r2);
      const ir::Aabb b{e.bound_center - r, e.bound_center + r};
      box_ = any ? ir::Aabb{glm::min(box_.lo, b.lo), glm::max(box_.hi, b.hi)} : b;
      any = true;
    }
  }

  std::string_view keyword() const override { return "blob"; }
  ir::Aabb bounds() const override { return box_; }

  bool intersect(const Vec3& origin, const Vec3& direction, double tmin, double tmax,
                 ShapeHit& hit) const override {
    const double len = glm::length(direction);
    if (!(len > 0)) return false;
    Vec3 d = direction / len;
    Vec3 p = origin;
    thread_local std::vector<Event> events;
    thread_local std::vector<double> quartics;
    events.clear();
    for (uint32_t k = 0; k < elements_.size(); ++k) {
      double t0, t1;
      if (!element_interval(elements_[k], p, d, t0, t1)) continue;
      events.push_back({t0, k, true});
      events.push_back({t1, k, false});
    }
    if (events.empty()) return false;
    std::stable_sort(events.begin(), events.end(),
                     [](const Event& a, const Event& b) { return a.bound < b.bound; });
    // Start at the first interval and scale the ray so that the intervals lie within [0, 1]:
    // fewer digits are lost for distant blobs.
    double start = events.front().bound;
    if (start < kSmallTolerance) start = 0;
    double scale = 0;
    for (Event& e : events) {
      e.bound -= start;
      scale = std::max(scale, e.bound);
    }
    p += start * d;
    if (scale != 0) {
      d *= scale;
      for (Event& e : events) e.bound /= scale;
    } else {
      scale = 1;
    }
    quartics.resize(elements_.size() * 5);
    double sum[5] = {0, 0, 0, 0, -threshold_};
    int active = 0;
    const size_t n = events.size();
    for (size_t i = 0; i < n; ++i) {
      double* q = &quartics[events[i].element * 5];
      if (events[i].entering) {
        ++active;
        element_quartic(elements_[events[i].element], p, d, q);
        for (int j = 0; j < 5; ++j) sum[j] += q[j];
      } else {
        for (int j = 0; j < 5; ++j) sum[j] -= q[j];
        if (--active == 0) continue;
      }
      if (i + 1 >= n || std::abs(events[i].bound - events[i + 1].bound) < kBlobEpsilon) continue;
      const double lo = events[i].bound, hi = events[i + 1].bound;
      if (!may_cross(sum, lo, hi - lo)) continue;
      double roots[4];
      const int count = real_roots(sum, 4, lo, hi, roots);
      for (int j = 0; j < count; ++j) {
        const double t = (roots[j] * scale + start) / len;
        if (t > kDepthTolerance && t < kMaxDistance && t > tmin && t < tmax) {
          hit.t = t;
          return true;
        }
      }
    }
    return false;
  }

  // The density's gradient, negated (outward), as POV-Ray sums it.
  Vec3 normal(const Vec3& p, const ShapeHit&) const override {
    Vec3 n(0.0);
    for (const Element& e : elements_) {
      double r2;
      Vec3 v;
      if (!element_at(e, p, r2, v)) continue;
      const double weight = -2.0 * e.c0 * r2 - e.c1;
      n += weight * (e.kind == ElementKind::Sphere ? v : glm::transpose(e.lin) * v);
    }
    if (glm::dot(n, n) == 0) return Vec3(1, 0, 0);
    return n;
  }

  bool inside(const Vec3& p) const override { return density(p) > threshold_ - kInsideTolerance; }

  std::string describe() const override {
    return fmt::format("blob threshold {:g} components {} elements {} sturm {}", threshold_,
                       components_.size(), elements_.size(), sturm_ ? "yes" : "no");
  }

  std::string sdl() const override {
    std::string s = fmt::format("blob {{ threshold {}", threshold_);
    for (const BlobComponent& c : components_) {
      if (c.kind == BlobComponent::Kind::Sphere)
        s += fmt::format(" sphere {{ {}, {}, {}", vec(c.a), c.radius, c.strength);
      else
        s += fmt::format(" cylinder {{ {}, {}, {}, {}", vec(c.a), vec(c.b), c.radius, c.strength);
      if (c.transformed) {
        const ir::Mat4& m = c.to_world;
        s +=
            fmt::format(" matrix <{}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}>", m[0][0], m[0][1], m[0][2],
                        m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2], m[3][0], m[3][1], m[3][2]);
      }
      s += " }";
    }
    return s + (sturm_ ? " sturm" : "");
  }

  std::vector<double> values() const override {
    std::vector<double> v{threshold_};
    for (const BlobComponent& c : components_) {
      for (const Vec3& p : {c.a, c.b}) v.insert(v.end(), {p.x, p.y, p.z});
      v.insert(v.end(), {c.radius, c.strength});
    }
    return v;
  }

 private:
  // Whether the quartic can be zero on [l, l + w]: the control points of its Bernstein form on
  // that piece hold the curve in their hull, so all of one sign means no root (POV-Ray's test).
  static bool may_cross(const double c[5], double l, double w) {
    const double w2 = w * w;
    const double a0 = c[0] * w2 * w2;
    const double a1 = (c[1] + 4.0 * c[0] * l) * w2 * w;
    const double a2 = (3.0 * l * (2.0 * c[0] * l + c[1]) + c[2]) * w2;
    const double a3 = (2.0 * l * (2.0 * l * (c[0] * l + 0.75 * c[1]) + c[2]) + c[3]) * w;
    const double a4 = l * (l * (l * (c[0] * l + c[1]) + c[2]) + c[3]) + c[4];
    const double k[5] = {a4, a4 + 0.25 * a3, a4 + 0.5 * (a3 + a2 / 3.0),
                         a4 + 0.5 * (1.5 * a3 + a2 + 0.5 * a1), a4 + a3 + a2 + a1 + a0};
    bool all_pos = true, all_neg = true;
    for (const double x : k) {
      all_pos &= x >= 0;
      all_neg &= x <= 0;
    }
    return !(all_pos || all_neg);
  }

  double density(const Vec3& p) const {
    double sum = 0;
    for (const Element& e : elements_) {
      double r2;
      Vec3 v;
      if (element_at(e, p, r2, v)) sum += r2 * (r2 * e.c0 + e.c1) + e.c2;
    }
    return sum;
  }

  void add_elements(const BlobComponent& c) {
    Element e;
    e.rad2 = c.radius * c.radius;
    e.c0 = c.strength / (e.rad2 * e.rad2);
    e.c1 = -2.0 * c.strength / e.rad2;
    e.c2 = c.strength;
    if (c.kind == BlobComponent::Kind::Sphere) {
      e.center = c.a;
      if (c.transformed) {
        e.kind = ElementKind::Ellipsoid;
        set_frame(e, c.to_world);
      }
      bound(e, c.transformed ? &c.to_world : nullptr, c.a, e.rad2);
      elements_.push_back(e);
      return;
    }
    // A cylinder's frame: z along the axis from a. The density is the same about the axis, but
    // POV-Ray's box depends on the frame, so it is POV-Ray's: the rotation about z x axis that
    // takes z to the axis.
    const Vec3 axis = c.b - c.a;
    e.len = glm::length(axis);
    const Vec3 w = axis / e.len;
    ir::Mat4 frame(1.0);
    if (std::abs(w.z) > 1.0 - kBlobEpsilon) {
      if (w.z < 0) frame = glm::rotate(ir::Mat4(1.0), M_PI, Vec3(1, 0, 0));
    } else {
      frame = glm::rotate(ir::Mat4(1.0), std::acos(w.z), glm::normalize(Vec3(-w.y, w.x, 0)));
    }
    frame[3] = glm::dvec4(c.a, 1);
    const ir::Mat4 to_world = c.to_world * frame;
    set_frame(e, to_world);
    for (const ElementKind k : {ElementKind::Cylinder, ElementKind::BaseCap, ElementKind::ApexCap}) {
      e.kind = k;
      const double half = 0.5 * e.len;
      if (k == ElementKind::Cylinder)
        bound(e, &to_world, Vec3(0, 0, half), e.rad2 + half * half);
      else
        bound(e, &to_world, Vec3(0, 0, k == ElementKind::ApexCap ? e.len : 0), e.rad2);
      elements_.push_back(e);
    }
  }

  static void set_frame(Element& e, const ir::Mat4& to_world) {
    const ir::Mat4 to_local = glm::inverse(to_world);
    e.lin = glm::dmat3(to_local);
    e.off = Vec3(to_local[3]);
  }

  // POV-Ray's bounding sphere of an element: under a transform its centre moves and its radius
  // becomes the largest extent of the transformed cube [0, r]^3.
  static void bound(Element& e, const ir::Mat4* to_world, const Vec3& center, double r2) {
    if (!to_world) {
      e.bound_center = center;
      e.bound_r2 = r2;
      return;
    }
    const double r = std::sqrt(r2);
    e.bound_center = Vec3(*to_world * glm::dvec4(center, 1));
    const glm::dmat3 m(*to_world);
    double extent = 0;
    for (int axis = 0; axis < 3; ++axis)
      extent = std::max(extent, r * (std::abs(m[0][axis]) + std::abs(m[1][axis]) + std::abs(m[2][axis])));
    e.bound_r2 = extent * extent + kBlobEpsilon;
  }

  double threshold_;
  std::vector<BlobComponent> components_;
  bool sturm_;
  std::vector<Element> elements_;
  ir::Aabb box_{};
};

}  // namespace

ir::ModelRef make_blob(double threshold, std::vector<BlobComponent> components, bool sturm) {
  return std::make_shared<Blob>(threshold, std::move(components), sturm);
}

}  // namespace povc::trace
