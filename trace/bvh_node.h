// The BVH's node and the slab test that meets a ray with all of its children at once.
//
// 8 children a node in single precision, conservative (it never rejects a box the exact test in
// double enters): fewer levels for a ray to descend than with 4 children in double, in the same
// few vector operations a node.
#pragma once

#include <bit>
#include <cstdint>

#include "trace/ray.h"
#include "trace/simd.h"

#if POVC_X86_SIMD
#include <immintrin.h>  // SSE2 (part of every x86-64), AVX where the build targets it
#endif

namespace povc::trace {

struct alignas(32) BvhNode {
  static constexpr int kWidth = 8;
  // bounds[0..2]: lo.x, lo.y, lo.z; bounds[3..5]: hi.x, hi.y, hi.z, rounded outwards to float;
  // lane k is child k. An empty slot has a box inverted to infinity, which no ray enters unless
  // it holds a NaN (the slab test then enters every slot); so that such a walk still ends, the
  // slot is also a leaf of no items: positions [kEmptyChild, kEmptyChild + kEmptyCount), a
  // range that wraps round to empty in 32 bits. (As an inner child it would be the root.)
  float bounds[6][8];
  uint32_t child[8];  // inner child: its node index; leaf child: its first item position
  uint32_t count[8];  // leaf child: number of items (> 0); inner child: 0
  static constexpr uint32_t kEmptyChild = 1, kEmptyCount = ~uint32_t{0};
};
static_assert(BvhNode::kEmptyChild + BvhNode::kEmptyCount == 0,
              "an empty slot's range of positions is empty");

// The nearest float at or below / at or above x. Bit steps rather than std::nextafter (a library
// call), and no branches: whether the rounding overshot, and the sign, are as good as random over
// a scene's boxes, and a branch on each was most of the cost of making the BVH's items. In the
// bits b of a float one step away from zero is b + 1 and one towards it b - 1; so -0 steps down
// to -denorm_min and +0 up to +denorm_min. (+0 never overshoots x, nor -0 falls short of it: a
// rounding keeps the sign.)
inline float float_below(double x) {
  const float f = static_cast<float>(x);
  const uint32_t b = std::bit_cast<uint32_t>(f);
  const uint32_t over = static_cast<double>(f) > x ? ~0u : 0u;  // all ones: step down
  const uint32_t down = (b >> 31) != 0 ? 1u : ~0u;              // +1 or -1 in the bits
  return std::bit_cast<float>(b + (down & over));
}
inline float float_above(double x) {
  const float f = static_cast<float>(x);
  const uint32_t b = std::bit_cast<uint32_t>(f);
  const uint32_t under = static_cast<double>(f) < x ? ~0u : 0u;  // all ones: step up
  const uint32_t up = (b >> 31) != 0 ? ~0u : 1u;
  return std::bit_cast<float>(b + (up & under));
}

// What the slab test needs of a ray, computed once per ray: for each axis which of a box's
// bounds the ray meets first, so the test has no branches. The test must never say "no" where
// the exact test in double says "yes": the origin is rounded to float in the direction that can
// only bring each plane's t earlier (near planes) or later (far planes). The rest of the error
// (one subtraction, one product and the direction's inverse in float, tmin and tmax in float)
// is a few parts in 2^24 of each t: kEarlier and kLater widen the interval by 2^-20 of itself.
struct RaySlabs {
  float origin_near[3], origin_far[3], inv_dir[3];
  int near[3], far[3];
  int near_at[3], far_at[3];  // the same rows as offsets into a BvhNode's bounds, in floats

  static constexpr float kEarlier = 1.0f - 0x1p-20f, kLater = 1.0f + 0x1p-20f;

  explicit RaySlabs(const Ray& ray) {
    for (int a = 0; a < 3; ++a) {
      const double inv = 1.0 / ray.direction[a];
      const bool negative = inv < 0;
      near[a] = negative ? a + 3 : a;
      far[a] = negative ? a : a + 3;
      near_at[a] = 8 * near[a];  // an index the load's addressing scales itself (a row is 32 bytes)
      far_at[a] = 8 * far[a];
      // t = (plane - o) * inv: a larger o brings t earlier when inv > 0, later when inv < 0.
      origin_near[a] = negative ? float_below(ray.origin[a]) : float_above(ray.origin[a]);
      origin_far[a] = negative ? float_above(ray.origin[a]) : float_below(ray.origin[a]);
      inv_dir[a] = static_cast<float>(inv);
    }
  }
};

// The slab test on one box (lo.xyz, hi.xyz), rounded outwards: whether the ray may meet it
// within (tmin, tmax), where tmin > 0, and a t no later than where it enters. Written so that a
// NaN (0 * inf, a ray lying in a slab's plane) leaves the interval as it was. The node test does
// the same arithmetic eight lanes at a time.
inline bool ray_enters_box(const float* b, const RaySlabs& r, double tmin, double tmax, float& enter) {
  float lo = static_cast<float>(tmin), hi = static_cast<float>(tmax);
  for (int a = 0; a < 3; ++a) {
    const float t0 = (b[r.near[a]] - r.origin_near[a]) * r.inv_dir[a];
    const float t1 = (b[r.far[a]] - r.origin_far[a]) * r.inv_dir[a];
    lo = t0 > lo ? t0 : lo;
    hi = t1 < hi ? t1 : hi;
  }
  lo *= RaySlabs::kEarlier;
  hi *= RaySlabs::kLater;
  enter = lo;
  return lo <= hi;
}

// The slab test on a node's children at once: bit c of the result is set if the ray enters (may
// enter) child c within (tmin, tmax), at enter[c]. max/min take their second operand when either
// is a NaN, which leaves the interval as it was, like the scalar test. One AVX register a node
// where the build targets AVX, else two SSE halves, else (POVC_SIMD off, or not x86) a loop over
// the lanes: the same arithmetic every way.
inline unsigned slab_test(const BvhNode& n, const RaySlabs& r, double tmin, double tmax, float enter[8]) {
  const float tmin_f = static_cast<float>(tmin), tmax_f = static_cast<float>(tmax);
#if !POVC_X86_SIMD
  unsigned bits = 0;
  for (int c = 0; c < BvhNode::kWidth; ++c) {
    float lo = tmin_f, hi = tmax_f;
    for (int a = 0; a < 3; ++a) {
      const float tn = (n.bounds[r.near[a]][c] - r.origin_near[a]) * r.inv_dir[a];
      const float tf = (n.bounds[r.far[a]][c] - r.origin_far[a]) * r.inv_dir[a];
      lo = tn > lo ? tn : lo;  // maxps(tn, lo)
      hi = tf < hi ? tf : hi;  // minps(tf, hi)
    }
    lo *= RaySlabs::kEarlier;
    hi *= RaySlabs::kLater;
    enter[c] = lo;
    bits |= static_cast<unsigned>(lo <= hi) << c;
  }
  return bits;
#elif defined(__AVX__)
  __m256 lo = _mm256_set1_ps(tmin_f), hi = _mm256_set1_ps(tmax_f);
  for (int a = 0; a < 3; ++a) {
    const __m256 inv = _mm256_set1_ps(r.inv_dir[a]);
    const __m256 tn = _mm256_mul_ps(
        _mm256_sub_ps(_mm256_load_ps(&n.bounds[0][0] + r.near_at[a]), _mm256_set1_ps(r.origin_near[a])), inv);
    const __m256 tf = _mm256_mul_ps(
        _mm256_sub_ps(_mm256_load_ps(&n.bounds[0][0] + r.far_at[a]), _mm256_set1_ps(r.origin_far[a])), inv);
    lo = _mm256_max_ps(tn, lo);
    hi = _mm256_min_ps(tf, hi);
  }
  lo = _mm256_mul_ps(lo, _mm256_set1_ps(RaySlabs::kEarlier));
  hi = _mm256_mul_ps(hi, _mm256_set1_ps(RaySlabs::kLater));
  _mm256_storeu_ps(enter, lo);
  return static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(lo, hi, _CMP_LE_OQ)));
#else
  unsigned bits = 0;
  for (int half = 0; half < 8; half += 4) {
    __m128 lo = _mm_set1_ps(tmin_f), hi = _mm_set1_ps(tmax_f);
    for (int a = 0; a < 3; ++a) {
      const __m128 inv = _mm_set1_ps(r.inv_dir[a]);
      const __m128 tn =
          _mm_mul_ps(_mm_sub_ps(_mm_load_ps(&n.bounds[r.near[a]][half]), _mm_set1_ps(r.origin_near[a])), inv);
      const __m128 tf =
          _mm_mul_ps(_mm_sub_ps(_mm_load_ps(&n.bounds[r.far[a]][half]), _mm_set1_ps(r.origin_far[a])), inv);
      lo = _mm_max_ps(tn, lo);
      hi = _mm_min_ps(tf, hi);
    }
    lo = _mm_mul_ps(lo, _mm_set1_ps(RaySlabs::kEarlier));
    hi = _mm_mul_ps(hi, _mm_set1_ps(RaySlabs::kLater));
    _mm_storeu_ps(enter + half, lo);
    bits |= static_cast<unsigned>(_mm_movemask_ps(_mm_cmple_ps(lo, hi))) << half;
  }
  return bits;
#endif
}

}  // namespace povc::trace
