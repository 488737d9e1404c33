// The torus as POV-Ray 3.7 traces it: along a unit direction the surface is a quartic in t,
// solved from a start moved up to the torus's bounding sphere (nearer roots lose fewer digits),
// distances then given back in the ray's own units.
#include "trace/shape/torus.h"

#include <fmt/format.h>

#include <cmath>

#include "trace/shape/polynomial.h"

namespace povc::trace {
namespace {

class Torus final : public ir::ShapeModel {
 public:
  Torus(double major, double minor, bool sturm) : major_(major), minor_(minor), sturm_(sturm) {}

  std::string_view keyword() const override { return "torus"; }

  ir::Aabb bounds() const override {
    const double r = major_ + minor_;
    return {Vec3(-r, -minor_, -r), Vec3(r, minor_, r)};
  }

  bool intersect(const Vec3& origin, const Vec3& direction, double tmin, double tmax,
                 ShapeHit& hit) const override {
    const double len = glm::length(direction);
    if (!(len > 0)) return false;
    const Vec3 d = direction / len;
    Vec3 p = origin;
    // Rays that pass the bounding sphere by miss.
    const double outer = major_ + minor_;
    const double along = -glm::dot(p, d);
    const Vec3 closest = p + along * d;
    if (glm::dot(closest, closest) > outer * outer) return false;
    // Start on a sphere a minor radius outside the bounding one, if the ray starts beyond it.
    const double start = outer + minor_;
    double moved = 0;
    const double dist2 = glm::dot(p, p);
    if (dist2 > start * start) {
      moved = std::sqrt(dist2) - start;
      p += moved * d;
    }
    const double R2 = major_ * major_, r2 = minor_ * minor_;
    const double py2 = p.y * p.y, dy2 = d.y * d.y, pdy = p.y * d.y;
    const double k1 = p.x * p.x + p.z * p.z + py2 - R2 - r2;
    const double k2 = p.x * d.x + p.z * d.z + pdy;
    const double c[5] = {1.0, 4.0 * k2, 2.0 * (k1 + 2.0 * (k2 * k2 + R2 * dy2)),
                         4.0 * (k2 * k1 + 2.0 * R2 * pdy), k1 * k1 + 4.0 * R2 * (py2 - r2)};
    double roots[4];
    // Unit-direction distances from the moved start that give tmin < t < tmax.
    const int n = real_roots(c, 4, tmin * len - moved, tmax * len - moved, roots);
    for (int i = 0; i < n; ++i) {
      const double t = (roots[i] + moved) / len;
      if (t > tmin && t < tmax) {
        hit.t = t;
        return true;
      }
    }
    return false;
  }

  // Away from the nearest point of the core circle.
  Vec3 normal(const Vec3& p, const ShapeHit&) const override {
    const double dist = std::sqrt(p.x * p.x + p.z * p.z);
    const Vec3 core = dist > kEpsilon ? Vec3(p.x, 0, p.z) * (major_ / dist) : Vec3(0.0);
    return p - core;
  }

  bool inside(const Vec3& p) const override {
    const double ring = std::sqrt(p.x * p.x + p.z * p.z) - major_;
    return p.y * p.y + ring * ring <= minor_ * minor_;
  }

  std::string describe() const override {
    return fmt::format("torus major {:g} minor {:g} sturm {}", major_, minor_, sturm_ ? "yes" : "no");
  }
  std::string sdl() const override {
    return fmt::format("torus {{ {}, {}{}", major_, minor_, sturm_ ? " sturm" : "");
  }
  std::vector<double> values() const override { return {major_, minor_}; }

 private:
  double major_, minor_;
  bool sturm_;
};

}  // namespace

ir::ModelRef make_torus(double major, double minor, bool sturm) {
  return std::make_shared<Torus>(major, minor, sturm);
}

}  // namespace povc::trace
