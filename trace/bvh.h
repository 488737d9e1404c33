// A bounding volume hierarchy over the finite objects' world boxes. Built as a binary tree with
// the binned surface area heuristic, then collapsed into a 4-wide tree: each node holds the boxes
// of its (up to) four children side by side, so one ray meets all four with a handful of vector
// operations. Traversal enters the children nearest first; the others wait on a stack with their
// entry distance, and are dropped once a hit has come closer.
//
// Items are numbered by their position in order(): a leaf covers a run of consecutive positions,
// so the caller lays its objects out in that order and a leaf's objects sit together in memory.
#pragma once

#include <cstdint>
#include <vector>

#include "trace/ir.h"
#include "trace/ray.h"

namespace povc::trace {

// Four doubles, one per child: GCC's vector extension (two SSE2 or one AVX operation each).
typedef double Lanes __attribute__((vector_size(32)));
typedef int64_t LaneMask __attribute__((vector_size(32)));

struct alignas(32) BvhNode4 {
  // bounds[0..2]: lo.x, lo.y, lo.z; bounds[3..5]: hi.x, hi.y, hi.z; lane k is child k. An empty
  // slot has an inverted box (lo > hi) that no ray enters.
  Lanes bounds[6];
  uint32_t child[4];  // inner child: its node index; leaf child: its first item position
  uint32_t count[4];  // leaf child: number of items (> 0); inner child: 0
};

// What the slab test needs of a ray, computed once per ray: for each axis the offset into the
// bounds of the plane the ray meets first, so the test has no branches.
struct RaySlabs {
  Vec3 origin, inv_dir;
  int near[3], far[3];

  explicit RaySlabs(const Ray& ray) : origin(ray.origin), inv_dir(Vec3(1.0) / ray.direction) {
    for (int a = 0; a < 3; ++a) {
      near[a] = inv_dir[a] < 0 ? a + 3 : a;
      far[a] = inv_dir[a] < 0 ? a : a + 3;
    }
  }
};

// The slab test on one box (lo.xyz, hi.xyz): whether the ray meets it within (tmin, tmax), and
// where it enters. Written so that a NaN (0 * inf, a ray lying in a slab's plane) leaves the
// interval as it was. BvhNode4 does the same arithmetic four lanes at a time.
inline bool ray_enters_box(const double* b, const RaySlabs& r, double tmin, double tmax, double& enter) {
  for (int a = 0; a < 3; ++a) {
    const double t0 = (b[r.near[a]] - r.origin[a]) * r.inv_dir[a];
    const double t1 = (b[r.far[a]] - r.origin[a]) * r.inv_dir[a];
    tmin = t0 > tmin ? t0 : tmin;
    tmax = t1 < tmax ? t1 : tmax;
  }
  enter = tmin;
  return tmin <= tmax;
}

class Bvh {
 public:
  // boxes[k] bounds item k. Afterwards item positions p refer to item order()[p].
  void build(const std::vector<ir::Aabb>& boxes);

  const std::vector<BvhNode4>& nodes() const { return nodes_; }
  const std::vector<uint32_t>& order() const { return order_; }

  // Calls visit(position, tmax) for every item in a leaf whose box the ray enters within
  // (tmin, tmax); visit may shrink tmax (closest hit) and returns true to stop (any hit).
  template <class Visit>
  void traverse(const Ray& ray, double tmin, double& tmax, uint64_t& box_tests, Visit&& visit) const;

 private:
  std::vector<BvhNode4> nodes_;
  std::vector<uint32_t> order_;
};

template <class Visit>
void Bvh::traverse(const Ray& ray, double tmin, double& tmax, uint64_t& box_tests, Visit&& visit) const {
  if (nodes_.empty()) return;
  const RaySlabs r(ray);
  const Lanes ox = r.origin.x - Lanes{}, oy = r.origin.y - Lanes{}, oz = r.origin.z - Lanes{};
  const Lanes ix = r.inv_dir.x + Lanes{}, iy = r.inv_dir.y + Lanes{}, iz = r.inv_dir.z + Lanes{};
  const Lanes lane_tmin = tmin + Lanes{};
  struct Pending {
    uint32_t index, count;  // as BvhNode4::child and count
    double enter;
  } stack[256];
  int top = 0;
  Pending current{0, 0, tmin};
  for (;;) {
    if (current.count != 0) {
      for (uint32_t k = current.index; k < current.index + current.count; ++k)
        if (visit(k, tmax)) return;
    } else {
      const BvhNode4& n = nodes_[current.index];
      box_tests += 4;
      Lanes lo = lane_tmin, hi = tmax + Lanes{};
      // Per axis: the near plane's distance raises the entry, the far plane's lowers the exit; a
      // NaN compares false and changes nothing.
      const Lanes nx = (n.bounds[r.near[0]] - ox) * ix, fx = (n.bounds[r.far[0]] - ox) * ix;
      lo = nx > lo ? nx : lo;
      hi = fx < hi ? fx : hi;
      const Lanes ny = (n.bounds[r.near[1]] - oy) * iy, fy = (n.bounds[r.far[1]] - oy) * iy;
      lo = ny > lo ? ny : lo;
      hi = fy < hi ? fy : hi;
      const Lanes nz = (n.bounds[r.near[2]] - oz) * iz, fz = (n.bounds[r.far[2]] - oz) * iz;
      lo = nz > lo ? nz : lo;
      hi = fz < hi ? fz : hi;
      const LaneMask hit = lo <= hi;
      // The children entered, nearest first (insertion sort of at most four).
      Pending found[4];
      int m = 0;
      for (int c = 0; c < 4; ++c) {
        if (!hit[c]) continue;
        const Pending p{n.child[c], n.count[c], lo[c]};
        int j = m++;
        for (; j > 0 && found[j - 1].enter > p.enter; --j) found[j] = found[j - 1];
        found[j] = p;
      }
      if (m > 0) {
        for (int j = m - 1; j > 0; --j) stack[top++] = found[j];
        current = found[0];
        continue;
      }
    }
    // Next: the nearest waiting child the ray can still reach before its current tmax.
    for (;;) {
      if (top == 0) return;
      current = stack[--top];
      if (current.enter <= tmax) break;
    }
  }
}

}  // namespace povc::trace
