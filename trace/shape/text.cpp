// The text object as POV-Ray 3.7 traces it (core/shape/truetype.cpp): each glyph is a solid of
// its own, its two faces where the even-odd crossing test puts a point inside the outline, its
// walls where the ray's projection on z = 0 crosses a segment of the outline and the crossing
// lies within 0 <= z <= thickness. The arithmetic follows POV-Ray's, step for step, so that
// rays grazing a segment's end are counted as it counts them. A string is a union of its
// glyphs; a small tree of glyph boxes keeps a long string from being tested glyph by glyph.
#include "trace/shape/text.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace povc::trace {
namespace {

constexpr double kTolerance = 1e-6;    // POV-Ray's TTF_Tolerance: nearer crossings are dropped
constexpr double kCoeffLimit = 1e-20;  // below this a quadratic's coefficient counts as zero
constexpr double kEmptyReach = 1e10;   // POV-Ray's box of an empty union (BOUND_HUGE / 2)

// The roots with lo <= s <= hi of a s^2 + b s + c (q = {a, b, c}), at most two, in POV-Ray's
// order (the root with +sqrt first). A discriminant below kEpsilon counts as no root.
int quadratic_roots(const double q[3], double lo, double hi, double s[2]) {
  const double a = q[0], b = -q[1], c = q[2];
  if (std::abs(a) < kCoeffLimit) {
    if (std::abs(b) < kCoeffLimit) return 0;
    const double r = c / b;
    if (r >= lo && r <= hi) {
      s[0] = r;
      return 1;
    }
    return 0;
  }
  double disc = b * b - 4.0 * a * c;
  if (disc < kEpsilon) return 0;
  disc = std::sqrt(disc);
  const double twice = 2.0 * a;
  int n = 0;
  const double r0 = (b + disc) / twice;
  if (r0 >= lo && r0 <= hi) s[n++] = r0;
  const double r1 = (b - disc) / twice;
  if (r1 >= lo && r1 <= hi) s[n++] = r1;
  return n;
}

GlyphSegment line(double x0, double y0, double x1, double y1) {
  GlyphSegment s;
  s.x0 = x0, s.y0 = y0, s.x1 = x1, s.y1 = y1;
  return s;
}

GlyphSegment quadratic(double x0, double y0, double x1, double y1, double x2, double y2) {
  GlyphSegment s;
  s.curve = true;
  s.x0 = x0, s.y0 = y0, s.x1 = x1, s.y1 = y1, s.x2 = x2, s.y2 = y2;
  s.xt2 = x0 - 2.0 * x1 + x2;
  s.xt1 = 2.0 * (x1 - x0);
  s.xt0 = x0;
  s.yt2 = y0 - 2.0 * y1 + y2;
  s.yt1 = 2.0 * (y1 - y0);
  s.yt0 = y0;
  return s;
}

// Crossings of the half-line from (x, y) towards +x with a straight segment.
int line_crossings(const GlyphSegment& s, double x, double y) {
  if (s.y0 == s.y1) return 0;
  if ((s.y0 < y) == (s.y1 < y)) return 0;
  const bool right0 = s.x0 > x, right1 = s.x1 > x;
  if (right0 && right1) return 1;
  if (!right0 && !right1) return 0;
  const double m = (s.y1 - s.y0) / (s.x1 - s.x0);
  const double b = (s.y1 - y) - m * (s.x1 - x);
  return (b / m) < kEpsilon ? 1 : 0;
}

// Crossings of the same half-line with a quadratic piece; a root at an end of the piece counts
// only where the curve goes on across y there.
int curve_crossings(const GlyphSegment& s, double x, double y) {
  if ((s.y0 < y && s.y1 < y && s.y2 < y) || (s.y0 > y && s.y1 > y && s.y2 > y)) return 0;
  const double q[3] = {s.y0 - 2.0 * s.y1 + s.y2, 2.0 * (s.y1 - s.y0), s.y0 - y};
  double roots[2];
  const int n = quadratic_roots(q, 0.0, 1.0, roots);
  int crossings = 0;
  for (int k = 0; k < n; ++k) {
    const double t = roots[k];
    if (t <= kEpsilon) {
      if ((y <= s.y0 && y < s.y1) || (y >= s.y0 && y > s.y1)) continue;
    } else if (t >= 1.0 - kEpsilon) {
      if ((y < s.y2 && y < s.y1) || (y > s.y2 && y > s.y1)) continue;
    }
    const double xc = (s.xt2 * t + s.xt1) * t + s.xt0;
    if (xc > x) ++crossings;
  }
  return crossings;
}

struct GlyphBox {
  Vec3 lo, hi;
};

// Whether the ray o + t d meets the box for some t in (lo, hi).
bool meets(const GlyphBox& b, const Vec3& o, const Vec3& d, double lo, double hi) {
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (o[a] < b.lo[a] || o[a] > b.hi[a]) return false;
      continue;
    }
    const double inv = 1.0 / d[a];
    double t0 = (b.lo[a] - o[a]) * inv, t1 = (b.hi[a] - o[a]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  return true;
}

class Text final : public ir::ShapeModel {
 public:
  Text(std::vector<PlacedGlyph> glyphs, double thickness, std::string sdl, std::string describe)
      : glyphs_(std::move(glyphs)),
        thickness_(thickness),
        sdl_(std::move(sdl)),
        describe_(std::move(describe)) {
    size_t most = 0;
    for (const PlacedGlyph& g : glyphs_) {
      most = std::max(most, g.outline->segments.size());
      // POV-Ray's glyph box: the outline's, 1e-6 deeper on both faces.
      const double z0 = -kTolerance, z1 = thickness_ + kTolerance;
      boxes_.push_back({Vec3(g.outline->x_min + g.x, g.outline->y_min + g.y, std::min(z0, z1)),
                        Vec3(g.outline->x_max + g.x, g.outline->y_max + g.y, std::max(z0, z1))});
    }
    stride_ = static_cast<int>(most) + 2;
    order_.resize(glyphs_.size());
    for (uint32_t k = 0; k < order_.size(); ++k) order_[k] = k;
    if (!glyphs_.empty()) build(0, static_cast<uint32_t>(order_.size()));
  }

  std::string_view keyword() const override { return "text"; }

  // The string's box: POV-Ray's text is a union, whose box (not its glyphs') it carries through
  // each transform, so min_extent() is this box carried to world space.
  ir::Aabb bounds() const override {
    if (glyphs_.empty()) return {Vec3(-kEmptyReach), Vec3(kEmptyReach)};
    return {nodes_[0].box.lo, nodes_[0].box.hi};
  }

  bool intersect(const Vec3& o, const Vec3& d, double tmin, double tmax, ShapeHit& hit) const override {
    if (glyphs_.empty()) return false;
    const double lo = std::max(tmin, kTolerance);
    double best = tmax;
    int best_part = -1;
    uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if (!meets(n.box, o, d, lo, best)) continue;
      if (n.count == 0) {
        // Both children fit: the tree is at most log2(glyphs) + 1 deep, far below 64.
        stack[top++] = n.left;
        stack[top++] = n.right;
        continue;
      }
      for (uint32_t k = n.first; k < n.first + n.count; ++k) {
        const uint32_t g = order_[k];
        if (!meets(boxes_[g], o, d, lo, best)) continue;
        const Vec3 p = o - Vec3(glyphs_[g].x, glyphs_[g].y, 0.0);
        int code = -1;
        if (glyph_hit(*glyphs_[g].outline, p, d, lo, best, code))
          best_part = static_cast<int>(g) * stride_ + code;
      }
    }
    if (best_part < 0) return false;
    hit.t = best;
    hit.part = best_part;
    return true;
  }

  // POV-Ray's normals: -z and +z on the faces, the outline's tangent turned clockwise on the
  // walls (the tracer turns every normal towards the ray).
  Vec3 normal(const Vec3& p, const ShapeHit& hit) const override {
    const int g = hit.part / stride_, code = hit.part % stride_;
    if (code == 0) return Vec3(0, 0, -1);
    if (code == 1) return Vec3(0, 0, 1);
    const GlyphSegment& s = glyphs_[g].outline->segments[code - 2];
    if (!s.curve) return Vec3(s.y1 - s.y0, -(s.x1 - s.x0), 0);
    const double u = parameter_at(s, p.x - glyphs_[g].x, p.y - glyphs_[g].y);
    return Vec3(2.0 * s.yt2 * u + s.yt1, -2.0 * s.xt2 * u - s.xt1, 0);
  }

  bool inside(const Vec3& p) const override {
    if (!(p.z >= 0 && p.z <= thickness_)) return false;
    for (size_t g = 0; g < glyphs_.size(); ++g) {
      const GlyphBox& b = boxes_[g];
      if (p.x < b.lo.x || p.x > b.hi.x || p.y < b.lo.y || p.y > b.hi.y) continue;
      if (inside_outline(*glyphs_[g].outline, p.x - glyphs_[g].x, p.y - glyphs_[g].y)) return true;
    }
    return false;
  }

  std::string describe() const override { return describe_; }
  std::string sdl() const override { return sdl_; }
  std::vector<double> values() const override {
    std::vector<double> v{thickness_};
    for (const PlacedGlyph& g : glyphs_) {
      v.push_back(g.x);
      v.push_back(g.y);
    }
    return v;
  }

 private:
  struct Node {
    GlyphBox box;
    uint32_t first = 0;            // a leaf's first entry of order_
    uint32_t count = 0;            // glyphs in a leaf; 0 for an inner node
    uint32_t left = 0, right = 0;  // an inner node's children
  };

  // The node for order_[begin, end): a leaf of at most two glyphs, or the two halves split at
  // the median along the axis where the glyphs' centres spread most.
  uint32_t build(uint32_t begin, uint32_t end) {
    const uint32_t index = static_cast<uint32_t>(nodes_.size());
    nodes_.push_back({});
    GlyphBox box{boxes_[order_[begin]].lo, boxes_[order_[begin]].hi};
    Vec3 clo = (box.lo + box.hi) * 0.5, chi = clo;
    for (uint32_t k = begin; k < end; ++k) {
      const GlyphBox& b = boxes_[order_[k]];
      box.lo = glm::min(box.lo, b.lo);
      box.hi = glm::max(box.hi, b.hi);
      const Vec3 c = (b.lo + b.hi) * 0.5;
      clo = glm::min(clo, c);
      chi = glm::max(chi, c);
    }
    nodes_[index].box = box;
    if (end - begin <= 2) {
      nodes_[index].first = begin;
      nodes_[index].count = end - begin;
      return index;
    }
    const Vec3 spread = chi - clo;
    const int axis = spread.x >= spread.y && spread.x >= spread.z ? 0 : (spread.y >= spread.z ? 1 : 2);
    const uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(
        order_.begin() + begin, order_.begin() + mid, order_.begin() + end, [&](uint32_t a, uint32_t b) {
          return boxes_[a].lo[axis] + boxes_[a].hi[axis] < boxes_[b].lo[axis] + boxes_[b].hi[axis];
        });
    const uint32_t left = build(begin, mid);
    const uint32_t right = build(mid, end);
    nodes_[index].left = left;
    nodes_[index].right = right;
    return index;
  }

  // The nearest crossing of one glyph (ray in the glyph's own space) with lo < t < best:
  // POV-Ray's GlyphIntersect, keeping the nearest instead of listing all.
  bool glyph_hit(const GlyphOutline& g, const Vec3& P, const Vec3& D, double lo, double& best,
                 int& code) const {
    bool found = false;
    auto take = [&](double t, int c) {
      if (t > lo && t < best) {
        best = t;
        code = c;
        found = true;
      }
    };
    if (std::abs(D.z) >= kEpsilon) {
      double t = -P.z / D.z;
      if (t > 0.0 && inside_outline(g, P.x + t * D.x, P.y + t * D.y)) take(t, 0);
      t += thickness_ / D.z;
      if (t > 0.0 && inside_outline(g, P.x + t * D.x, P.y + t * D.y)) take(t, 1);
    }
    bool along_x;
    if (std::abs(D.x) < kEpsilon) {
      if (std::abs(D.y) < kEpsilon) return found;  // along the walls
      along_x = false;
    } else {
      along_x = true;
    }
    const double a = D.y, b = -D.x, c = P.y * D.x - P.x * D.y;
    for (size_t k = 0; k < g.segments.size(); ++k) {
      const GlyphSegment& s = g.segments[k];
      if (!s.curve) {
        const double d0 = s.x1 - s.x0, d1 = s.y1 - s.y0;
        const double den = d1 * D.x - d0 * D.y;
        if (std::abs(den) < kEpsilon) continue;
        double t = (D.x * (P.y - s.y0) - D.y * (P.x - s.x0)) / den;
        if (t < 0.0 || t > 1.0) continue;
        t = along_x ? ((s.x0 + t * d0) - P.x) / D.x : ((s.y0 + t * d1) - P.y) / D.y;
        const double z = P.z + t * D.z;
        if (z >= 0 && z <= thickness_) take(t, static_cast<int>(k) + 2);
        continue;
      }
      const double q[3] = {a * s.xt2 + b * s.yt2, a * s.xt1 + b * s.yt1, a * s.xt0 + b * s.yt0 + c};
      double roots[2];
      const int n = quadratic_roots(q, 0.0, 1.0, roots);
      for (int r = 0; r < n; ++r) {
        const double u = roots[r];
        const double t = along_x ? ((u * u * s.xt2 + u * s.xt1 + s.xt0) - P.x) / D.x
                                 : ((u * u * s.yt2 + u * s.yt1 + s.yt0) - P.y) / D.y;
        const double z = P.z + t * D.z;
        if (z >= 0 && z <= thickness_) take(t, static_cast<int>(k) + 2);
      }
    }
    return found;
  }

  // The parameter of the point of a quadratic piece nearest (x, y), a point on it: the roots of
  // x(s) = x and y(s) = y, whichever lands nearest.
  static double parameter_at(const GlyphSegment& s, double x, double y) {
    double best_u = 0.5, best_d = std::numeric_limits<double>::infinity();
    const double qx[3] = {s.xt2, s.xt1, s.xt0 - x}, qy[3] = {s.yt2, s.yt1, s.yt0 - y};
    for (const double* q : {qx, qy}) {
      double roots[2];
      const int n = quadratic_roots(q, -1e-3, 1.0 + 1e-3, roots);
      for (int r = 0; r < n; ++r) {
        const double u = roots[r];
        const double dx = (s.xt2 * u + s.xt1) * u + s.xt0 - x, dy = (s.yt2 * u + s.yt1) * u + s.yt0 - y;
        if (dx * dx + dy * dy < best_d) {
          best_d = dx * dx + dy * dy;
          best_u = u;
        }
      }
    }
    return best_u;
  }

  std::vector<PlacedGlyph> glyphs_;
  double thickness_;
  std::string sdl_, describe_;
  std::vector<GlyphBox> boxes_;
  std::vector<uint32_t> order_;
  std::vector<Node> nodes_;
  int stride_ = 2;
};

}  // namespace

void add_contour(const std::vector<double>& x, const std::vector<double>& y,
                 const std::vector<bool>& on_curve, std::vector<GlyphSegment>& out) {
  const size_t n = x.size();
  if (n == 0) return;
  // Point n is point 0 again, closing the contour.
  auto px = [&](size_t j) { return x[j == n ? 0 : j]; };
  auto py = [&](size_t j) { return y[j == n ? 0 : j]; };
  auto on = [&](size_t j) { return on_curve[j == n ? 0 : j]; };
  double x0 = x[0], y0 = y[0];
  for (size_t j = 1; j <= n; ++j) {
    const double x1 = px(j), y1 = py(j);
    if (on(j)) {
      if (x1 != x0 || y1 != y0) out.push_back(line(x0, y0, x1, y1));
      x0 = x1, y0 = y1;
      continue;
    }
    double x2, y2;
    if (j == n) {
      x2 = x[0], y2 = y[0];
    } else {
      x2 = px(j + 1), y2 = py(j + 1);
      if (!on(j + 1)) x2 = 0.5 * (x1 + x2), y2 = 0.5 * (y1 + y2);
    }
    out.push_back(quadratic(x0, y0, x1, y1, x2, y2));
    x0 = x2, y0 = y2;
  }
}

bool inside_outline(const GlyphOutline& outline, double x, double y) {
  int crossings = 0;
  for (const GlyphSegment& s : outline.segments)
    crossings += s.curve ? curve_crossings(s, x, y) : line_crossings(s, x, y);
  return (crossings & 1) != 0;
}

ir::ModelRef make_text(std::vector<PlacedGlyph> glyphs, double thickness, std::string sdl,
                       std::string describe) {
  return std::make_shared<Text>(std::move(glyphs), thickness, std::move(sdl), std::move(describe));
}

}  // namespace povc::trace
