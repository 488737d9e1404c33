#include "trace/bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include "trace/parallel.h"
#include "trace/simd.h"
#include "trace/uninitialised.h"

#if POVC_X86_SIMD
#include <emmintrin.h>  // SSE2, part of every x86-64
#endif

namespace povc::trace {
namespace {

// The build works in single precision, three lanes of four per box corner: it only chooses the
// tree's shape and its boxes, and the boxes are rounded outwards, so they still contain every
// object (the nodes keep these boxes). Half the bytes to move at every partition, and one
// instruction grows a box.
constexpr int kBins = 16;
constexpr uint32_t kMaxLeafItems = 4;

// Four float lanes: an SSE register, or (POVC_SIMD off) four floats that the functions below
// treat lane by lane as SSE does, NaNs included.
#if POVC_X86_SIMD
using Lanes = __m128;
Lanes splat(float f) { return _mm_set1_ps(f); }
Lanes load(const float* p) { return _mm_load_ps(p); }  // p aligned to 16
// Lanes 0-2 from p; lane 3 is whatever follows p[2] (it takes part in no box operation).
Lanes load3(const float* p) { return _mm_loadu_ps(p); }
void store(float* p, Lanes v) { _mm_store_ps(p, v); }  // p aligned to 16
Lanes min(Lanes a, Lanes b) { return _mm_min_ps(a, b); }
Lanes max(Lanes a, Lanes b) { return _mm_max_ps(a, b); }
Lanes add(Lanes a, Lanes b) { return _mm_add_ps(a, b); }
Lanes sub(Lanes a, Lanes b) { return _mm_sub_ps(a, b); }
Lanes xyz(Lanes a) { return _mm_and_ps(a, _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1))); }  // lane 3: +0
#else
struct Lanes {
  float v[4];
};
Lanes splat(float f) { return {{f, f, f, f}}; }
Lanes load(const float* p) { return {{p[0], p[1], p[2], p[3]}}; }
Lanes load3(const float* p) { return {{p[0], p[1], p[2], 0.0f}}; }
void store(float* p, Lanes a) { std::copy_n(a.v, 4, p); }
template <class Op>
Lanes each(Lanes a, Lanes b, Op op) {
  return {{op(a.v[0], b.v[0]), op(a.v[1], b.v[1]), op(a.v[2], b.v[2]), op(a.v[3], b.v[3])}};
}
// minps and maxps: the second operand where the first does not win, a NaN in either included.
Lanes min(Lanes a, Lanes b) {
  return each(a, b, [](float x, float y) { return x < y ? x : y; });
}
Lanes max(Lanes a, Lanes b) {
  return each(a, b, [](float x, float y) { return x > y ? x : y; });
}
Lanes add(Lanes a, Lanes b) {
  return each(a, b, [](float x, float y) { return x + y; });
}
Lanes sub(Lanes a, Lanes b) {
  return each(a, b, [](float x, float y) { return x - y; });
}
Lanes xyz(Lanes a) { return {{a.v[0], a.v[1], a.v[2], 0.0f}}; }
#endif

struct Box {
  Lanes lo, hi;  // lanes x, y, z; lane 3 is not part of the box
};

Box empty_box() {
  return {splat(std::numeric_limits<float>::infinity()), splat(-std::numeric_limits<float>::infinity())};
}
void grow(Box& b, const Box& o) {
  b.lo = min(b.lo, o.lo);
  b.hi = max(b.hi, o.hi);
}
void grow(Box& b, Lanes p) {
  b.lo = min(b.lo, p);
  b.hi = max(b.hi, p);
}
float lane(Lanes v, int axis) {
  alignas(16) float f[4];
  store(f, v);
  return f[axis];
}
double half_area(const Box& b) {
  alignas(16) float e[4];
  store(e, max(sub(b.hi, b.lo), splat(0.0f)));
  return static_cast<double>(e[0]) * e[1] + static_cast<double>(e[1]) * e[2] +
         static_cast<double>(e[2]) * e[0];
}

// An object's box, 32 bytes; lane 3 of `lo` holds the object's number (as bits).
struct Item {
  alignas(16) float lo[4];
  alignas(16) float hi[4];

  Box box() const { return {load(lo), load(hi)}; }
  // Twice the centroid (the factor cancels wherever centroids are compared); lane 3 is cleared
  // first, so that the number's bits never take part in arithmetic.
  Lanes centre2() const { return add(xyz(load(lo)), load(hi)); }
  uint32_t id() const {
    uint32_t v;
    std::memcpy(&v, &lo[3], sizeof v);
    return v;
  }
};

using Items = std::vector<Item, UninitialisedAllocator<Item>>;

// The binary tree, before it is collapsed: depth-first, a node's first child follows it. 32
// bytes, not the 48 a Box and two words would take: its box is kept as six floats.
struct BinaryNode {
  float lo[3], hi[3];
  uint32_t index = 0;  // leaf: first item; inner: its second child
  uint32_t count = 0;  // leaf: number of items; inner: 0

  void set_box(const Box& b) {
    alignas(16) float l[4], h[4];
    store(l, b.lo);
    store(h, b.hi);
    for (int a = 0; a < 3; ++a) {
      lo[a] = l[a];
      hi[a] = h[a];
    }
  }
  // Lane 3 of each corner is whatever follows it (hi.x, index): no box operation reads it.
  Box box() const { return {load3(lo), load3(hi)}; }
};
static_assert(sizeof(BinaryNode) == 32);

struct Bounds {
  Box box = empty_box();      // of the items' boxes
  Box centres = empty_box();  // of their (doubled) centroids
};

Bounds measure(const Items& items, uint32_t begin, uint32_t end) {
  Bounds b;
  for (uint32_t k = begin; k < end; ++k) {
    grow(b.box, items[k].box());
    grow(b.centres, items[k].centre2());
  }
  return b;
}

// The binary tree over items [begin, end) has at most 2 (end - begin) - 1 nodes (a leaf holds
// at least one item), so each subtree's nodes go into a range of that size reserved for it in
// one array: the two halves of the root fill theirs at once, on two threads, and no subtree is
// ever copied. Unused slots are never written (nor, in a large array, their pages touched).
using BinaryNodes = std::vector<BinaryNode, UninitialisedAllocator<BinaryNode>>;

class BinaryBuilder {
 public:
  BinaryBuilder(Items& items, BinaryNodes& nodes, uint32_t first, Workers* workers)
      : items_(items), nodes_(nodes), next_(first), workers_(workers) {}

  // The subtree over items [begin, end), whose bounds are known (the parent's bins give them).
  uint32_t build(uint32_t begin, uint32_t end, const Bounds& bounds, int depth);

 private:
  Items& items_;
  BinaryNodes& nodes_;
  uint32_t next_;     // the next free slot of this builder's range
  Workers* workers_;  // for the root's halves; none below it
};

uint32_t BinaryBuilder::build(uint32_t begin, uint32_t end, const Bounds& bounds, int depth) {
  Items& items = items_;
  BinaryNodes& nodes = nodes_;
  const uint32_t index = next_++;
  nodes[index].set_box(bounds.box);
  const uint32_t n = end - begin;
  auto make_leaf = [&] {
    nodes[index].index = begin;
    nodes[index].count = n;
    return index;
  };
  if (n <= 1) return make_leaf();

  alignas(16) float lo[4], extent[4];
  store(lo, bounds.centres.lo);
  store(extent, sub(bounds.centres.hi, bounds.centres.lo));
  const int axis = (extent[0] >= extent[1] && extent[0] >= extent[2]) ? 0 : (extent[1] >= extent[2] ? 1 : 2);
  uint32_t mid = begin + n / 2;
  bool split_found = false;
  Bounds left, right;
  if (extent[axis] > 0) {
    // Binned SAH: cost of a split = (area_left * count_left + area_right * count_right) / area.
    struct Bin {
      Bounds b;
      uint32_t count = 0;
    };
    std::array<Bin, kBins> bins;
    // A small node needs no more bins than items: the sweeps over the bins cost more than the
    // binning there.
    const int bin_count = static_cast<int>(std::min<uint32_t>(kBins, n));
    const float origin = lo[axis], scale = bin_count / extent[axis];
    // f >= 1 also sends a NaN (a box reaching infinity) to bin 0 rather than to undefined behaviour.
    auto bin_at = [&](Lanes c) {
      const float f = (lane(c, axis) - origin) * scale;
      return f >= 1 ? static_cast<int>(std::min(f, static_cast<float>(bin_count - 1))) : 0;
    };
    auto bin_of = [&](const Item& it) { return bin_at(it.centre2()); };
    for (uint32_t k = begin; k < end; ++k) {
      const Item& it = items[k];
      const Lanes c = it.centre2();
      Bin& b = bins[bin_at(c)];
      grow(b.b.box, it.box());
      grow(b.b.centres, c);
      ++b.count;
    }
    std::array<double, kBins - 1> left_cost{};
    Box acc = empty_box();
    uint32_t count = 0;
    for (int i = 0; i < bin_count - 1; ++i) {
      grow(acc, bins[i].b.box);
      count += bins[i].count;
      left_cost[i] = count ? half_area(acc) * count : 0;
    }
    acc = empty_box();
    count = 0;
    double best_cost = 1e300;
    int best_split = -1;
    for (int i = bin_count - 1; i > 0; --i) {
      grow(acc, bins[i].b.box);
      count += bins[i].count;
      const double cost = left_cost[i - 1] + (count ? half_area(acc) * count : 0);
      if (count > 0 && count < n && cost < best_cost) {
        best_cost = cost;
        best_split = i;
      }
    }
    const double leaf_cost = half_area(bounds.box) * n;
    // Traversal is taken to cost about one object test.
    if (n <= kMaxLeafItems && best_cost + half_area(bounds.box) >= leaf_cost) return make_leaf();
    if (best_split > 0) {
      Item* m = std::partition(items.data() + begin, items.data() + end,
                               [&](const Item& it) { return bin_of(it) < best_split; });
      mid = static_cast<uint32_t>(m - items.data());
      split_found = mid > begin && mid < end;
      for (int i = 0; i < bin_count; ++i) {
        Bounds& side = i < best_split ? left : right;
        grow(side.box, bins[i].b.box);
        grow(side.centres, bins[i].b.centres);
      }
    }
  }
  if (!split_found) {
    if (n <= kMaxLeafItems) return make_leaf();
    // All centroids together: split by order along the axis.
    mid = begin + n / 2;
    std::nth_element(
        items.begin() + begin, items.begin() + mid, items.begin() + end,
        [&](const Item& a, const Item& b) { return lane(a.centre2(), axis) < lane(b.centre2(), axis); });
    left = measure(items, begin, mid);
    right = measure(items, mid, end);
  }
  if (depth >= Bvh::kMaxDepth) return make_leaf();
  uint32_t second;
  if (depth == 0 && n >= Bvh::kParallelItems && workers_ && workers_->size() > 1) {
    // The halves own disjoint item ranges and node ranges: the first follows this node (the
    // tree stays depth-first), the second starts past the most the first can take.
    second = next_ + 2 * (mid - begin) - 1;
    BinaryBuilder first_half(items, nodes, next_, nullptr), second_half(items, nodes, second, nullptr);
    workers_->run(2, [&](int k) {
      if (k == 0) {
        second_half.build(mid, end, right, depth + 1);
      } else {
        first_half.build(begin, mid, left, depth + 1);
      }
    });
  } else {
    build(begin, mid, left, depth + 1);
    second = build(mid, end, right, depth + 1);
  }
  nodes[index].index = second;
  nodes[index].count = 0;
  return index;
}

// Collapses binary node `b` (inner) and the levels below it into 8-wide nodes appended to `out`:
// the child with the largest surface is opened until there are W (or only leaves are left).
uint32_t collapse(const BinaryNodes& bin, uint32_t b, std::vector<BvhNode>& out) {
  constexpr int W = BvhNode::kWidth;
  const uint32_t index = static_cast<uint32_t>(out.size());
  out.emplace_back();
  std::array<uint32_t, W> kids{};
  // Each kid's surface, or -1 for a leaf (which is never opened): computed once per kid.
  std::array<double, W> area{};
  int n = 0;
  auto add = [&](int slot, uint32_t k) {
    kids[slot] = k;
    area[slot] = bin[k].count != 0 ? -1.0 : half_area(bin[k].box());
  };
  if (bin[b].count != 0) {
    add(n++, b);  // a leaf at the root: one child
  } else {
    add(n++, b + 1);
    add(n++, bin[b].index);
    while (n < W) {
      int open = -1;
      for (int c = 0; c < n; ++c)
        if (area[c] >= 0 && (open < 0 || area[c] > area[open])) open = c;
      if (open < 0) break;
      const uint32_t k = kids[open];
      add(open, k + 1);
      add(n++, bin[k].index);
    }
  }
  for (int c = 0; c < W; ++c) {
    // Empty: inverted to infinity, which no ray without a NaN can enter, however far out it
    // starts (a finite inverted box, such as +-1e30, is entered from beyond it in float).
    constexpr float kInf = std::numeric_limits<float>::infinity();
    float lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};
    if (c < n) {
      const BinaryNode& k = bin[kids[c]];
      std::copy_n(k.lo, 3, lo);
      std::copy_n(k.hi, 3, hi);
    }
    for (int a = 0; a < 3; ++a) {
      out[index].bounds[a][c] = lo[a];
      out[index].bounds[a + 3][c] = hi[a];
    }
    uint32_t child = BvhNode::kEmptyChild, count = BvhNode::kEmptyCount;
    if (c < n) {
      const BinaryNode& k = bin[kids[c]];
      if (k.count != 0) {
        child = k.index;
        count = k.count;
      } else {
        child = collapse(bin, kids[c], out);  // may move `out`: index, not a reference
        count = 0;
      }
    }
    out[index].child[c] = child;
    out[index].count[c] = count;
  }
  return index;
}

}  // namespace

void Bvh::build(const std::function<ir::Aabb(uint32_t)>& box_of, std::span<const uint32_t> ids,
                Workers& workers) {
  nodes_.clear();
  order_.clear();
  if (ids.empty()) return;
  Items items(ids.size());  // each written once, by the part that makes it
  auto make_item = [&](uint32_t k) {
    // A hair of padding, so that rounding never lets a ray slip past the box of a surface it
    // hits; then outwards to float.
    const ir::Aabb b = box_of(ids[k]);
    const Vec3 pad = 1e-9 * (Vec3(1.0) + glm::abs(b.lo) + glm::abs(b.hi));
    Item& it = items[k];
    // A bound beyond float's range, or a NaN (an overflow upstream), becomes float's largest
    // value, on the side that keeps the box around the object: the build orders items by their
    // boxes' centres, and an infinity or a NaN there (inf - inf) would leave them unordered.
    constexpr float kMax = std::numeric_limits<float>::max();
    for (int a = 0; a < 3; ++a) {
      const float lo = float_below(b.lo[a] - pad[a]), hi = float_above(b.hi[a] + pad[a]);
      it.lo[a] = lo >= -kMax ? std::min(lo, kMax) : -kMax;
      it.hi[a] = hi <= kMax ? std::max(hi, -kMax) : kMax;
    }
    std::memcpy(&it.lo[3], &k, sizeof k);
    it.hi[3] = 0;
  };
  parallel_parts(workers, static_cast<uint32_t>(ids.size()), kParallelItems,
                 [&](uint32_t begin, uint32_t end, int) {
                   for (uint32_t k = begin; k < end; ++k) make_item(k);
                 });
  BinaryNodes nodes(2 * items.size() - 1);
  BinaryBuilder builder(items, nodes, 0, &workers);
  builder.build(0, static_cast<uint32_t>(items.size()),
                measure(items, 0, static_cast<uint32_t>(items.size())), 0);
  // Room for what the collapsed tree will likely need (more than it, untouched, costs nothing).
  nodes_.reserve(items.size() / 4 + 1);
  collapse(nodes, 0, nodes_);
  order_.reserve(items.size());
  for (const Item& it : items) order_.push_back(it.id());
}

}  // namespace povc::trace
