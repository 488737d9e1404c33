// The mesh as POV-Ray 3.7.0.10's mesh.cpp traces it: the ray taken into the mesh's space with its
// direction normalised, each triangle's plane met, then the hit point tested against its three
// edges in the projection that drops the normal's largest axis; the vertices, the face normal,
// its distance and the smoothing frame in single precision, as POV-Ray stores them.
#include "trace/shape/mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "trace/bvh.h"
#include "trace/parallel.h"
#include "trace/ray.h"

namespace povc::trace {
namespace {

using FVec3 = glm::vec3;

// POV-Ray's mesh DEPTH_TOLERANCE, in the mesh's own units.
constexpr double kMeshDepthTolerance = 1e-6;

int largest_axis(const Vec3& v) {
  const double x = std::abs(v.x), y = std::abs(v.y), z = std::abs(v.z);
  return (x > y) ? ((x > z) ? 0 : 2) : ((y > z) ? 1 : 2);
}

struct Triangle {
  uint32_t p[3];
  int32_t n[3];
  FVec3 normal;    // unit
  float distance;  // -normal . p1
  FVec3 perp;      // (P - p1) . perp: 0 at p1, 1 on the edge p2 p3
  uint8_t axis, v_axis;
  bool smooth;
};

class Mesh final : public ir::ShapeModel {
 public:
  explicit Mesh(MeshInput in) : mesh2_(in.mesh2), inside_vector_(in.inside_vector) {
    vertices_.reserve(in.vertices.size());
    for (const Vec3& v : in.vertices) vertices_.emplace_back(v);
    normals_.reserve(in.normals.size());
    for (const Vec3& n : in.normals) normals_.emplace_back(n);
    triangles_.reserve(in.faces.size());
    for (size_t k = 0; k < in.faces.size(); ++k) {
      const MeshFace& f = in.faces[k];
      // POV-Ray's Compute_Mesh_Triangle: mesh from the corners as written, mesh2 from the
      // stored (single-precision) vertices.
      Vec3 c[3];
      for (int i = 0; i < 3; ++i) c[i] = in.written.empty() ? Vec3(vertices_[f.p[i]]) : in.written[k][i];
      triangles_.push_back(make(f, c));
    }
    lo_ = Vec3(std::numeric_limits<double>::infinity());
    hi_ = -lo_;
    for (const Triangle& t : triangles_)
      for (uint32_t v : t.p) {
        lo_ = glm::min(lo_, Vec3(vertices_[v]));
        hi_ = glm::max(hi_, Vec3(vertices_[v]));
      }
    std::vector<uint32_t> ids(triangles_.size());
    for (uint32_t k = 0; k < ids.size(); ++k) ids[k] = k;
    Workers one(1);
    tree_.build([&](uint32_t k) { return box(triangles_[k]); }, ids, one);
  }

  std::string_view keyword() const override { return mesh2_ ? "mesh2" : "mesh"; }
  ir::Aabb bounds() const override { return {lo_, hi_}; }

  bool intersect(const Vec3& o, const Vec3& d, double tmin, double tmax, ShapeHit& hit) const override {
    const double len = glm::length(d);
    if (!(len > 0)) return false;
    const Ray local{o, d / len};
    double best = tmax * len;
    int found = -1;
    uint64_t box_tests = 0;
    const double lo = std::max(tmin * len, 0.0);
    tree_.traverse<true>(local, lo, best, box_tests, [&](uint32_t position, double& limit) {
      const uint32_t k = tree_.order()[position];
      double depth = 0;
      if (crosses(triangles_[k], local, depth) && depth > lo && depth < limit) {
        limit = depth;
        best = depth;
        found = static_cast<int>(k);
      }
      return false;
    });
    if (found < 0) return false;
    hit.t = best / len;
    hit.part = found;
    return true;
  }

  Vec3 normal(const Vec3& p, const ShapeHit& hit) const override {
    const Triangle& t = triangles_[static_cast<size_t>(hit.part)];
    if (!t.smooth) return Vec3(t.normal);
    // Smooth_Mesh_Normal: the vertex normals interpolated across the face.
    const Vec3 p1(vertices_[t.p[0]]), p2(vertices_[t.p[1]]), p3(vertices_[t.p[2]]);
    const Vec3 n1(normals_[static_cast<size_t>(t.n[0])]), n2(normals_[static_cast<size_t>(t.n[1])]),
        n3(normals_[static_cast<size_t>(t.n[2])]);
    const Vec3 from_p1 = p - p1;
    const double u = glm::dot(from_p1, Vec3(t.perp));
    if (u < kEpsilon) return n1;
    const int k = t.v_axis;
    const double v = (from_p1[k] / u + p1[k] - p2[k]) / (p3[k] - p2[k]);
    return n1 + u * (n2 - n1 + v * (n3 - n2));
  }

  bool inside(const Vec3& p) const override {
    if (!inside_vector_) return false;
    const Ray r{p, glm::normalize(*inside_vector_)};
    double far = std::numeric_limits<double>::infinity();
    uint64_t box_tests = 0;
    unsigned crossings = 0;
    tree_.traverse<false>(r, 0.0, far, box_tests, [&](uint32_t position, double&) {
      double depth = 0;
      if (crosses(triangles_[tree_.order()[position]], r, depth)) ++crossings;
      return false;
    });
    return (crossings & 1) != 0;
  }

  std::string describe() const override {
    size_t smooth = 0;
    for (const Triangle& t : triangles_) smooth += t.smooth;
    std::string out = fmt::format("{} triangles {} smooth {} vertices {}", keyword(), triangles_.size(), smooth,
                                  vertices_.size());
    if (inside_vector_)
      out += fmt::format(" inside_vector <{:g}, {:g}, {:g}>", inside_vector_->x, inside_vector_->y, inside_vector_->z);
    return out;
  }

  // As a mesh of the stored vertices and normals, each triangle's corners in their stored order
  // (POV-Ray then makes the same planes: the corners it reads are the stored values).
  std::string sdl() const override {
    auto v3 = [](const FVec3& v) { return fmt::format("<{}, {}, {}>", double(v.x), double(v.y), double(v.z)); };
    std::string out = "mesh {";
    for (const Triangle& t : triangles_) {
      if (t.smooth) {
        out += " smooth_triangle {";
        for (int i = 0; i < 3; ++i)
          out += fmt::format(" {}, {}{}", v3(vertices_[t.p[i]]), v3(normals_[static_cast<size_t>(t.n[i])]),
                             i < 2 ? "," : "");
      } else {
        out += fmt::format(" triangle {{ {}, {}, {}", v3(vertices_[t.p[0]]), v3(vertices_[t.p[1]]),
                           v3(vertices_[t.p[2]]));
      }
      out += " }";
    }
    if (inside_vector_)
      out += fmt::format(" inside_vector <{}, {}, {}>", inside_vector_->x, inside_vector_->y, inside_vector_->z);
    return out;
  }

  std::vector<double> values() const override { return {lo_.x, lo_.y, lo_.z, hi_.x, hi_.y, hi_.z}; }

 private:
  // Compute_Mesh_Triangle: the plane from the corners `c`, p1 and p2 swapped so that the three
  // edge tests agree in sign, and the smoothing frame.
  Triangle make(const MeshFace& f, Vec3 c[3]) const {
    Triangle t{};
    for (int i = 0; i < 3; ++i) {
      t.p[i] = f.p[i];
      t.n[i] = f.n[i];
    }
    t.smooth = f.n[0] >= 0 && f.n[1] >= 0 && f.n[2] >= 0;
    Vec3 n = glm::cross(c[2] - c[0], c[1] - c[0]);
    n /= glm::length(n);
    t.normal = FVec3(n);
    t.distance = static_cast<float>(-glm::dot(n, c[0]));
    t.axis = static_cast<uint8_t>(largest_axis(n));
    const int i = t.axis == 0 ? 1 : 0, j = t.axis == 2 ? 1 : 2;
    const Vec3 &p1 = c[0], &p2 = c[1], &p3 = c[2];
    if ((p2[i] - p3[i]) * (p2[j] - p1[j]) < (p2[j] - p3[j]) * (p2[i] - p1[i])) {
      std::swap(t.p[0], t.p[1]);
      std::swap(c[0], c[1]);
      if (t.smooth) std::swap(t.n[0], t.n[1]);
    }
    const Vec3 p3_minus_p2 = c[2] - c[1];
    t.v_axis = static_cast<uint8_t>(largest_axis(p3_minus_p2));
    Vec3 along = glm::normalize(c[1] - c[2]);
    const Vec3 to_p1 = c[0] - c[2];
    along *= glm::dot(to_p1, along);
    const FVec3 perp = FVec3(glm::normalize(along - to_p1));
    t.perp = FVec3(Vec3(perp) / -glm::dot(to_p1, Vec3(perp)));
    return t;
  }

  ir::Aabb box(const Triangle& t) const {
    const Vec3 a(vertices_[t.p[0]]), b(vertices_[t.p[1]]), c(vertices_[t.p[2]]);
    return {glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c))};
  }

  // intersect_mesh_triangle, for a unit direction.
  bool crosses(const Triangle& t, const Ray& r, double& depth) const {
    const Vec3 n(t.normal);
    const double n_dot_d = glm::dot(n, r.direction);
    if (std::abs(n_dot_d) < kEpsilon) return false;
    depth = -(double(t.distance) + glm::dot(n, r.origin)) / n_dot_d;
    if (depth < kMeshDepthTolerance || depth > kMaxDistance) return false;
    const Vec3 p1(vertices_[t.p[0]]), p2(vertices_[t.p[1]]), p3(vertices_[t.p[2]]);
    const int i = t.axis == 0 ? 1 : 0, j = t.axis == 2 ? 1 : 2;
    const double s = r.origin[i] + depth * r.direction[i], u = r.origin[j] + depth * r.direction[j];
    if ((p2[i] - s) * (p2[j] - p1[j]) < (p2[j] - u) * (p2[i] - p1[i])) return false;
    if ((p3[i] - s) * (p3[j] - p2[j]) < (p3[j] - u) * (p3[i] - p2[i])) return false;
    if ((p1[i] - s) * (p1[j] - p3[j]) < (p1[j] - u) * (p1[i] - p3[i])) return false;
    return true;
  }

  bool mesh2_;
  std::optional<Vec3> inside_vector_;
  std::vector<FVec3> vertices_, normals_;
  std::vector<Triangle> triangles_;
  Vec3 lo_{0.0}, hi_{0.0};
  Bvh tree_;
};

}  // namespace

bool mesh_degenerate(const Vec3& a, const Vec3& b, const Vec3& c) {
  return glm::length(glm::cross(a - b, c - b)) == 0.0;
}

ir::ModelRef make_mesh(MeshInput input) { return std::make_shared<Mesh>(std::move(input)); }

}  // namespace povc::trace
