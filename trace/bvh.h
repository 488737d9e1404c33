// A bounding volume hierarchy over the finite objects' world boxes. Built as a binary tree with
// the binned surface area heuristic, then collapsed into a 4-wide tree: each node holds the boxes
// of its (up to) four children side by side, so one ray meets all four with a handful of vector
// operations. Traversal enters the children nearest first; the others wait on a stack with their
// entry distance, and are dropped once a hit has come closer.
//
// Items are numbered by their position in order(): a leaf covers a run of consecutive positions,
// so the caller lays its objects out in that order and a leaf's objects sit together in memory.
#pragma once

#include <immintrin.h>  // SSE2 (part of every x86-64), AVX where the build targets it

#include <cstdint>
#include <vector>

#include "trace/ir.h"
#include "trace/ray.h"

namespace povc::trace {

struct alignas(32) BvhNode4 {
  // bounds[0..2]: lo.x, lo.y, lo.z; bounds[3..5]: hi.x, hi.y, hi.z; lane k is child k. An empty
  // slot has an inverted box (lo > hi) that no ray enters.
  double bounds[6][4];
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

// The slab test on a node's four children at once: bit c of the result is set if the ray
// enters child c within (tmin, tmax), at enter[c]. max/min take their second operand when either
// is a NaN, which leaves the interval as it was, like the scalar test. Four lanes in one AVX
// register where the build targets AVX, else two SSE2 halves: the same arithmetic either way.
inline unsigned slab_test4(const BvhNode4& n, const RaySlabs& r, double tmin, double tmax, double enter[4]) {
#ifdef __AVX__
  __m256d lo = _mm256_set1_pd(tmin), hi = _mm256_set1_pd(tmax);
  for (int a = 0; a < 3; ++a) {
    const __m256d o = _mm256_set1_pd(r.origin[a]), inv = _mm256_set1_pd(r.inv_dir[a]);
    const __m256d tn = _mm256_mul_pd(_mm256_sub_pd(_mm256_load_pd(n.bounds[r.near[a]]), o), inv);
    const __m256d tf = _mm256_mul_pd(_mm256_sub_pd(_mm256_load_pd(n.bounds[r.far[a]]), o), inv);
    lo = _mm256_max_pd(tn, lo);
    hi = _mm256_min_pd(tf, hi);
  }
  _mm256_storeu_pd(enter, lo);
  return static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(lo, hi, _CMP_LE_OQ)));
#else
  unsigned bits = 0;
  for (int half = 0; half < 4; half += 2) {
    __m128d lo = _mm_set1_pd(tmin), hi = _mm_set1_pd(tmax);
    for (int a = 0; a < 3; ++a) {
      const __m128d o = _mm_set1_pd(r.origin[a]), inv = _mm_set1_pd(r.inv_dir[a]);
      const __m128d tn = _mm_mul_pd(_mm_sub_pd(_mm_load_pd(&n.bounds[r.near[a]][half]), o), inv);
      const __m128d tf = _mm_mul_pd(_mm_sub_pd(_mm_load_pd(&n.bounds[r.far[a]][half]), o), inv);
      lo = _mm_max_pd(tn, lo);
      hi = _mm_min_pd(tf, hi);
    }
    _mm_storeu_pd(enter + half, lo);
    bits |= static_cast<unsigned>(_mm_movemask_pd(_mm_cmple_pd(lo, hi))) << half;
  }
  return bits;
#endif
}

class Bvh {
 public:
  // boxes[k] bounds item k. Afterwards item positions p refer to item order()[p].
  void build(const std::vector<ir::Aabb>& boxes);

  const std::vector<BvhNode4>& nodes() const { return nodes_; }
  const std::vector<uint32_t>& order() const { return order_; }

  // Calls visit(position, tmax) for every item in a leaf whose box the ray enters within
  // (tmin, tmax); visit may shrink tmax (closest hit) and returns true to stop (any hit).
  // kOrdered: visit nearer boxes first (what a closest-hit search wants).
  template <bool kOrdered = true, class Visit>
  void traverse(const Ray& ray, double tmin, double& tmax, uint64_t& box_tests, Visit&& visit) const;

 private:
  std::vector<BvhNode4> nodes_;
  std::vector<uint32_t> order_;
};

template <bool kOrdered, class Visit>
void Bvh::traverse(const Ray& ray, double tmin, double& tmax, uint64_t& box_tests, Visit&& visit) const {
  if (nodes_.empty()) return;
  const RaySlabs r(ray);
  struct Pending {
    uint32_t index, count;  // as BvhNode4::child and count
    double enter;
  } stack[256];
  int top = 0;
  Pending current{0, 0, tmin};
  uint64_t nodes_tested = 0;  // counted here, not through box_tests, which visit() may alias
  for (;;) {
    if (current.count != 0) {
      for (uint32_t k = current.index; k < current.index + current.count; ++k)
        if (visit(k, tmax)) {
          box_tests += 4 * nodes_tested;
          return;
        }
    } else {
      const BvhNode4& n = nodes_[current.index];
      ++nodes_tested;
      // The four children's entry distances, and which of them the ray enters.
      double enter[4];
      const unsigned hit = slab_test4(n, r, tmin, tmax, enter);
      if (hit != 0) {
        auto child = [&](int c) { return Pending{n.child[c], n.count[c], enter[c]}; };
        const int first = __builtin_ctz(hit);
        unsigned rest = hit & (hit - 1);
        if (!kOrdered || rest == 0) {
          // An any-hit search takes the children as they come; a lone child needs no sorting.
          for (; rest != 0; rest &= rest - 1) stack[top++] = child(__builtin_ctz(rest));
          current = child(first);
          continue;
        }
        const int second = __builtin_ctz(rest);
        rest &= rest - 1;
        if (rest == 0) {
          // Two (the commonest case after one): the nearer now, the farther waits.
          const bool swap = enter[second] < enter[first];
          stack[top++] = child(swap ? first : second);
          current = child(swap ? second : first);
          continue;
        }
        // Three or four, nearest first: an insertion sort, the farthest pushed first.
        Pending found[4];
        int m = 0;
        for (unsigned bits = hit; bits != 0; bits &= bits - 1) {
          const Pending p = child(__builtin_ctz(bits));
          int j = m++;
          for (; j > 0 && found[j - 1].enter > p.enter; --j) found[j] = found[j - 1];
          found[j] = p;
        }
        for (int j = m - 1; j > 0; --j) stack[top++] = found[j];
        current = found[0];
        continue;
      }
    }
    // Next: the nearest waiting child the ray can still reach before its current tmax.
    for (;;) {
      if (top == 0) {
        box_tests += 4 * nodes_tested;
        return;
      }
      current = stack[--top];
      if (current.enter <= tmax) break;
    }
  }
}

}  // namespace povc::trace
