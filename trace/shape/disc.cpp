// The disc as POV-Ray 3.7 traces it: the ray meets the disc's plane at one point, which counts
// when its squared distance from the centre lies within [hole^2, radius^2]. POV-Ray works in a
// frame where the disc lies in z = 0; that frame is a rigid motion, so the same test is made
// here in object space with the normal.
#include "trace/shape/disc.h"

#include <fmt/format.h>

#include <cmath>

namespace povc::trace {
namespace {

std::string vec(const Vec3& v) { return fmt::format("<{}, {}, {}>", v.x + 0.0, v.y + 0.0, v.z + 0.0); }

class Disc final : public ir::ShapeModel {
 public:
  Disc(const Vec3& center, const Vec3& normal, double radius, double hole)
      : center_(center), normal_(normal), radius_(radius), hole_(hole) {}

  std::string_view keyword() const override { return "disc"; }

  // The disc's extent along each axis, thickened by POV-Ray's 0.001 either side of its plane.
  ir::Aabb bounds() const override {
    const Vec3 reach = radius_ * glm::sqrt(glm::max(Vec3(0.0), Vec3(1.0) - normal_ * normal_));
    const Vec3 thick = 1e-3 * glm::abs(normal_);
    return {center_ - reach - thick, center_ + reach + thick};
  }

  bool intersect(const Vec3& o, const Vec3& d, double tmin, double tmax, ShapeHit& hit) const override {
    const double dn = glm::dot(d, normal_);
    if (!(std::abs(dn) > kEpsilon)) return false;  // along the plane
    const double t = glm::dot(center_ - o, normal_) / dn;
    if (!(t > tmin && t < tmax)) return false;
    const Vec3 q = o + t * d - center_;
    const double r2 = glm::dot(q, q);
    if (r2 < hole_ * hole_ || r2 > radius_ * radius_) return false;
    hit.t = t;
    return true;
  }

  Vec3 normal(const Vec3&, const ShapeHit&) const override { return normal_; }

  bool inside(const Vec3& p) const override { return glm::dot(p - center_, normal_) < 0; }

  std::string describe() const override {
    return fmt::format("disc center {} normal {} radius {:g} hole {:g}", vec(center_), vec(normal_), radius_,
                       hole_);
  }
  std::string sdl() const override {
    return fmt::format("disc {{ {}, {}, {}, {}", vec(center_), vec(normal_), radius_, hole_);
  }
  std::vector<double> values() const override { return {center_.x, center_.y, center_.z, radius_, hole_}; }

 private:
  Vec3 center_, normal_;
  double radius_, hole_;
};

}  // namespace

ir::ModelRef make_disc(const Vec3& center, const Vec3& normal, double radius, double hole) {
  return std::make_shared<Disc>(center, normal, radius, hole);
}

}  // namespace povc::trace
