// The height field as POV-Ray 3.7 traces it, in grid units (x and z one per cell, y 65536 per
// unit): the ray is clipped to the box of the heights (its bottom raised to the water level),
// then the cells it crosses are visited in order, blocks of cells first so that whole blocks
// above or below the ray are passed over, and the first cell with a hit gives the crossing.
// POV-Ray's tolerances are kept: a triangle is hit within 1e-4 of its edges, and smooth normals
// are stored, as POV-Ray stores them, in 16-bit fixed point.
#include "trace/shape/height_field.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "trace/function.h"

namespace povc::trace {
namespace {

constexpr double kHfEpsilon = 1e-10;   // POV-Ray's EPSILON
constexpr double kHfOffset = 0.001;    // the box's margin above and below the heights
constexpr double kHfTolerance = 1e-6;  // the least depth of a crossing
constexpr double kFullHeight = 65536;  // the unit height in grid units
constexpr int kBlock = 16;             // cells per side of a block

struct Span {
  double t0, t1;
};

// A walk over a grid of n cells of size `size` along x and z, from t = ta to t = tb, calling
// visit(ix, iz, t_in, t_out) until it returns true. Bounded by the number of cells crossed.
template <class Visit>
bool walk(const Vec3& o, const Vec3& d, double size, int nx, int nz, int x0, int z0, double ta, double tb,
          Visit&& visit) {
  const double inf = std::numeric_limits<double>::infinity();
  const Vec3 p = o + ta * d;
  int ix = std::clamp(static_cast<int>(std::floor(p.x / size)), x0, x0 + nx - 1);
  int iz = std::clamp(static_cast<int>(std::floor(p.z / size)), z0, z0 + nz - 1);
  const int sx = d.x > 0 ? 1 : -1, sz = d.z > 0 ? 1 : -1;
  const bool moves_x = std::abs(d.x) > kHfEpsilon, moves_z = std::abs(d.z) > kHfEpsilon;
  double next_x = moves_x ? ((ix + (sx > 0 ? 1 : 0)) * size - o.x) / d.x : inf;
  double next_z = moves_z ? ((iz + (sz > 0 ? 1 : 0)) * size - o.z) / d.z : inf;
  const double step_x = moves_x ? size / std::abs(d.x) : inf, step_z = moves_z ? size / std::abs(d.z) : inf;
  double t = ta;
  for (int guard = 0; guard < nx + nz + 2; ++guard) {
    const double out = std::min({next_x, next_z, tb});
    if (visit(ix, iz, t, out)) return true;
    if (out >= tb) return false;
    t = out;
    if (next_x <= next_z) {
      ix += sx;
      next_x += step_x;
    } else {
      iz += sz;
      next_z += step_z;
    }
    if (ix < x0 || ix >= x0 + nx || iz < z0 || iz >= z0 + nz) return false;
  }
  return false;
}

std::string describe_water(double w) { return w > 0 ? fmt::format(" water_level {}", w) : std::string(); }

class HeightField final : public ir::ShapeModel {
 public:
  HeightField(HeightGrid grid, bool smooth, double water, std::string source,
              std::shared_ptr<const ir::Function> function)
      : w_(grid.width),
        h_(grid.depth),
        smooth_(smooth),
        water_level_(water),
        source_(std::move(source)),
        function_(std::move(function)) {
    // Row z of the map is the image's row depth - 1 - z: the image's top row lies at z = 1.
    map_.resize(static_cast<size_t>(w_) * h_);
    uint16_t lo = 65535, hi = 0;
    for (int z = 0; z < h_; ++z)
      for (int x = 0; x < w_; ++x) {
        const uint16_t v = grid.heights[static_cast<size_t>(h_ - 1 - z) * w_ + x];
        map_[static_cast<size_t>(z) * w_ + x] = v;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    water_ = std::max(static_cast<double>(lo), kFullHeight * water) - kHfOffset;
    top_ = hi + kHfOffset;
    build_blocks();
    if (smooth_) build_normals();
  }

  std::string_view keyword() const override { return "height_field"; }

  ir::Aabb bounds() const override {
    return {Vec3(0, water_ / kFullHeight, 0), Vec3(1, top_ / kFullHeight, 1)};
  }

  bool intersect(const Vec3& origin, const Vec3& direction, double tmin, double tmax,
                 ShapeHit& hit) const override {
    const Vec3 scale = grid_scale();
    const Vec3 o = origin * scale, d = direction * scale;
    Span box;
    if (!clip_to_box(o, d, box)) return false;
    if (box.t0 < kHfTolerance) {
      box.t0 = kHfTolerance;
      if (box.t0 > box.t1) return false;
    }
    const double lo = std::max(box.t0, tmin), hi = std::min(box.t1, tmax);
    if (!(lo <= hi)) return false;
    const int nx = w_ - 1, nz = h_ - 1;
    double best = std::numeric_limits<double>::infinity();
    int best_part = 0;
    auto cell = [&](int x, int z, double, double) {
      return hit_cell(x, z, o, d, box.t0, box.t1, lo, hi, best, best_part);
    };
    if (std::abs(d.x) < kHfEpsilon && std::abs(d.z) < kHfEpsilon) {
      // Straight up or down: one cell.
      const Vec3 p = o + box.t0 * d;
      cell(std::clamp(static_cast<int>(p.x), 0, nx - 1), std::clamp(static_cast<int>(p.z), 0, nz - 1), 0, 0);
    } else {
      const int bx = (nx + kBlock - 1) / kBlock, bz = (nz + kBlock - 1) / kBlock;
      walk(o, d, kBlock, bx, bz, 0, 0, box.t0, box.t1, [&](int x, int z, double t0, double t1) {
        const Block& b = blocks_[static_cast<size_t>(z) * bx + x];
        const double y0 = o.y + t0 * d.y, y1 = o.y + t1 * d.y;
        if (std::max(y0, y1) < b.lo - kHfOffset || std::min(y0, y1) > b.hi + kHfOffset) return false;
        const int cx = x * kBlock, cz = z * kBlock;
        return walk(o, d, 1.0, std::min(kBlock, nx - cx), std::min(kBlock, nz - cz), cx, cz, t0, t1, cell);
      });
    }
    if (!std::isfinite(best)) return false;
    hit.t = best;
    hit.part = best_part;
    return true;
  }

  Vec3 normal(const Vec3& p, const ShapeHit& hit) const override {
    const Vec3 scale = grid_scale();
    if (smooth_) return smooth_normal(p * scale);
    const int cells = (w_ - 1) * (h_ - 1);
    int part = hit.part;
    if (part < 0 || part >= 2 * cells) part = locate(p * scale);
    const int c = part / 2, x = c % (w_ - 1), z = c / (w_ - 1);
    // The triangle's grid normal, then to object space (the inverse transpose of the scale).
    return triangle_normal(x, z, part % 2) * scale;
  }

  bool inside(const Vec3& point) const override {
    const Vec3 p = point * grid_scale();
    if (p.x < 0 || p.x >= w_ - 1 || p.z < 0 || p.z >= h_ - 1) return false;
    if (p.y >= top_) return false;
    if (p.y < water_) return true;
    const int px = std::clamp(static_cast<int>(p.x), 0, w_ - 2),
              pz = std::clamp(static_cast<int>(p.z), 0, h_ - 2);
    const double fx = p.x - px, fz = p.z - pz;
    auto y = [&](int x, int z) { return std::max(height(x, z), water_); };
    Vec3 corner, n;
    if (fx + fz < 1) {
      corner = Vec3(px, y(px, pz), pz);
      n = Vec3(y(px, pz) - y(px + 1, pz), 1, y(px, pz) - y(px, pz + 1));
    } else {
      corner = Vec3(px + 1, y(px + 1, pz + 1), pz + 1);
      n = Vec3(y(px, pz + 1) - y(px + 1, pz + 1), 1, y(px + 1, pz) - y(px + 1, pz + 1));
    }
    return glm::dot(p, n) < glm::dot(corner, n);
  }

  std::string describe() const override {
    return fmt::format("height_field {} {}x{}{}{}", source_, w_, h_, smooth_ ? " smooth" : "",
                       describe_water(water_level_));
  }
  std::string sdl() const override {
    std::string source = source_;
    if (function_) {
      // A pigment function's grey, as POV-Ray's function image takes it.
      const std::string body = function_->kind == ir::FunctionKind::Pigment
                                   ? ir::sdl_function_name(*function_) + "(x, y, z).gray"
                                   : ir::function_expression(*function_, {"x", "y", "z"}, ir::sdl_function_name);
      source = fmt::format("function {}, {} {{ {} }}", w_, h_, body);
    }
    return fmt::format("height_field {{ {}{}{}", source, smooth_ ? " smooth" : "", describe_water(water_level_));
  }
  std::vector<std::shared_ptr<const ir::Function>> functions() const override {
    if (!function_) return {};
    return {function_};
  }
  std::vector<double> values() const override {
    return {water_level_, water_ / kFullHeight, top_ / kFullHeight};
  }

  // POV-Ray normalises a smooth field's vertex normals in world space before it blends them:
  // under a transform that is not a rotation and uniform scale that differs, so the field
  // keeps the transform's normal map (a copy, made only then).
  ir::ModelRef placed(const ir::Mat4& to_world) const override {
    if (!smooth_) return nullptr;
    const glm::dmat3 l(to_world);
    const double a = glm::dot(l[0], l[0]), b = glm::dot(l[1], l[1]), c = glm::dot(l[2], l[2]);
    const double tol = 1e-12 * std::max({a, b, c});
    if (std::abs(a - b) <= tol && std::abs(a - c) <= tol && std::abs(glm::dot(l[0], l[1])) <= tol &&
        std::abs(glm::dot(l[0], l[2])) <= tol && std::abs(glm::dot(l[1], l[2])) <= tol)
      return nullptr;
    auto copy = std::make_shared<HeightField>(*this);
    copy->world_normal_ = glm::transpose(glm::inverse(l));
    copy->object_normal_ = glm::inverse(copy->world_normal_);
    return copy;
  }

 private:
  struct Block {
    double lo, hi;
  };

  Vec3 grid_scale() const { return Vec3(w_ - 1, kFullHeight, h_ - 1); }
  double height(int x, int z) const { return map_[static_cast<size_t>(z) * w_ + x]; }

  // The ray's span inside the box [0, w-1] x [water, top] x [0, h-1].
  bool clip_to_box(const Vec3& o, const Vec3& d, Span& s) const {
    const Vec3 lo(0, water_, 0), hi(w_ - 1, top_, h_ - 1);
    double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      if (std::abs(d[a]) < kHfEpsilon) {
        if (o[a] < lo[a] || o[a] > hi[a]) return false;
        continue;
      }
      double u = (lo[a] - o[a]) / d[a], v = (hi[a] - o[a]) / d[a];
      if (u > v) std::swap(u, v);
      t0 = std::max(t0, u);
      t1 = std::min(t1, v);
    }
    if (t0 > t1 || t1 < kHfTolerance) return false;
    s = {t0, t1};
    return true;
  }

  // Both triangles of cell (x, z), as POV-Ray's intersect_pixel tests them; the nearest hit in
  // [lo, hi] and within the box's span updates `best`. True once the cell has a hit.
  bool hit_cell(int x, int z, const Vec3& o, const Vec3& d, double mindist, double maxdist, double lo,
                double hi, double& best, int& part) const {
    const double y1 = height(x, z), y2 = height(x + 1, z), y3 = height(x, z + 1), y4 = height(x + 1, z + 1);
    bool found = false;
    for (int tri = 0; tri < 2; ++tri) {
      const Vec3 corner = tri == 0 ? Vec3(x, y1, z) : Vec3(x + 1, y4, z + 1);
      const Vec3 n = triangle_normal(x, z, tri);
      const double dn = glm::dot(n, d);
      if (!(dn > kHfEpsilon || dn < -kHfEpsilon)) continue;
      const double t = glm::dot(n, corner - o) / dn;
      if (!(t >= mindist && t <= maxdist)) continue;
      const double s = o.x + t * d.x - x, r = o.z + t * d.z - z;
      const bool in = tri == 0 ? (s >= -0.0001 && r >= -0.0001 && s + r <= 1.0001)
                               : (s <= 1.0001 && r <= 1.0001 && s + r >= 0.9999);
      if (!in || !(t > lo && t < hi)) continue;
      found = true;
      if (t < best) {
        best = t;
        part = ((z * (w_ - 1)) + x) * 2 + tri;
      }
    }
    (void)y2;
    (void)y3;
    return found;
  }

  // The grid normal of a triangle: the lower one (x, z), (x+1, z), (x, z+1), or the upper one.
  Vec3 triangle_normal(int x, int z, int tri) const {
    const double y1 = height(x, z), y2 = height(x + 1, z), y3 = height(x, z + 1), y4 = height(x + 1, z + 1);
    return tri == 0 ? Vec3(y1 - y2, 1, y1 - y3) : Vec3(y3 - y4, 1, y2 - y4);
  }

  // Which triangle holds a grid point (its cell clamped into the grid).
  int locate(const Vec3& p) const {
    const int px = std::clamp(static_cast<int>(p.x), 0, w_ - 2),
              pz = std::clamp(static_cast<int>(p.z), 0, h_ - 2);
    const int tri = (p.x - px) + (p.z - pz) <= 1 ? 0 : 1;
    return (pz * (w_ - 1) + px) * 2 + tri;
  }

  // POV-Ray's smooth normal: the four vertex normals of the cell, each taken to object space and
  // normalised, blended bilinearly.
  Vec3 smooth_normal(const Vec3& p) const {
    const int px = std::clamp(static_cast<int>(p.x), 0, w_ - 2),
              pz = std::clamp(static_cast<int>(p.z), 0, h_ - 2);
    const double fx = p.x - px, fz = p.z - pz;
    const Vec3 scale = grid_scale();
    auto vertex = [&](int x, int z) {
      const auto& n = normals_[static_cast<size_t>(z) * w_ + x];
      return glm::normalize(world_normal_ * (Vec3(n[0], n[1], n[2]) * scale));
    };
    const Vec3 world = (1 - fz) * ((1 - fx) * vertex(px, pz) + fx * vertex(px + 1, pz)) +
                       fz * ((1 - fx) * vertex(px, pz + 1) + fx * vertex(px + 1, pz + 1));
    return object_normal_ * world;  // the tracer maps it back to world_normal_ * this
  }

  void build_blocks() {
    const int nx = w_ - 1, nz = h_ - 1;
    const int bx = (nx + kBlock - 1) / kBlock, bz = (nz + kBlock - 1) / kBlock;
    blocks_.assign(static_cast<size_t>(bx) * bz, Block{1e30, -1e30});
    for (int z = 0; z < bz; ++z)
      for (int x = 0; x < bx; ++x) {
        Block& b = blocks_[static_cast<size_t>(z) * bx + x];
        for (int j = z * kBlock; j <= std::min((z + 1) * kBlock, nz); ++j)
          for (int i = x * kBlock; i <= std::min((x + 1) * kBlock, nx); ++i) {
            b.lo = std::min(b.lo, height(i, j));
            b.hi = std::max(b.hi, height(i, j));
          }
      }
  }

  // Each vertex's normal: the mean of the unit normals of the (up to four) triangles fanned
  // around it to its grid neighbours, stored as POV-Ray does in 16-bit fixed point.
  void build_normals() {
    normals_.resize(map_.size());
    const int xs = w_ - 1, zs = h_ - 1;
    auto add = [&](int x0, int z0, int x1, int z1, int x2, int z2, Vec3& sum) {
      if (x0 < 0 || z0 < 0 || x1 < 0 || z1 < 0 || x2 < 0 || z2 < 0 || x0 > xs || z0 > zs || x1 > xs ||
          z1 > zs || x2 > xs || z2 > zs)
        return;
      const Vec3 v0(x0, height(x0, z0), z0), v1(x1, height(x1, z1), z1), v2(x2, height(x2, z2), z2);
      Vec3 n = glm::normalize(glm::cross(v2 - v0, v1 - v0));
      if (n.y < 0) n = -n;
      sum += n;
    };
    for (int i = 0; i <= zs; ++i)
      for (int j = 0; j <= xs; ++j) {
        Vec3 n(0.0);
        add(j, i, j + 1, i, j, i + 1, n);
        add(j, i, j, i + 1, j - 1, i, n);
        add(j, i, j - 1, i, j, i - 1, n);
        add(j, i, j, i - 1, j + 1, i, n);
        n = glm::normalize(n);
        normals_[static_cast<size_t>(i) * w_ + j] = {static_cast<int16_t>(32767 * n.x),
                                                     static_cast<int16_t>(32767 * n.y),
                                                     static_cast<int16_t>(32767 * n.z)};
      }
  }

  int w_, h_;
  bool smooth_;
  double water_level_;
  std::string source_;
  std::shared_ptr<const ir::Function> function_;
  std::vector<uint16_t> map_;
  double water_ = 0, top_ = 0;  // the box's bottom and top in grid units
  std::vector<Block> blocks_;
  std::vector<std::array<int16_t, 3>> normals_;
  glm::dmat3 world_normal_{1.0}, object_normal_{1.0};  // a placed smooth field's normal map and its inverse
};

}  // namespace

ir::ModelRef make_height_field(HeightGrid grid, bool smooth, double water_level, std::string source,
                               std::shared_ptr<const ir::Function> function) {
  return std::make_shared<HeightField>(std::move(grid), smooth, water_level, std::move(source), std::move(function));
}

}  // namespace povc::trace
