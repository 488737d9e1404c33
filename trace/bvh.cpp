#include "trace/bvh.h"

#include <algorithm>
#include <array>
#include <thread>

namespace povc::trace {
namespace {

constexpr int kBins = 16;
constexpr uint32_t kMaxLeafItems = 4;
constexpr int kMaxDepth = 60;  // binary depth; the 4-wide tree is about half as deep

ir::Aabb empty_box() { return {Vec3(1e300), Vec3(-1e300)}; }
void grow(ir::Aabb& b, const ir::Aabb& o) {
  b.lo = glm::min(b.lo, o.lo);
  b.hi = glm::max(b.hi, o.hi);
}
double half_area(const ir::Aabb& b) {
  const Vec3 e = glm::max(b.hi - b.lo, Vec3(0.0));
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

struct Item {
  ir::Aabb box;
  uint32_t id;
  uint8_t bin;  // scratch: the SAH bin at the node being split

  // Not stored: 56 bytes an item rather than 80, less to move at every partition.
  Vec3 centroid() const { return 0.5 * (box.lo + box.hi); }
};

// The binary tree, before it is collapsed: depth-first, a node's first child follows it.
struct BinaryNode {
  ir::Aabb box;
  uint32_t index = 0;  // leaf: first item; inner: its second child
  uint32_t count = 0;  // leaf: number of items; inner: 0
};

struct Bounds {
  ir::Aabb box = empty_box();       // of the items' boxes
  ir::Aabb centroids = empty_box();  // of their centroids
};

Bounds measure(const std::vector<Item>& items, uint32_t begin, uint32_t end) {
  Bounds b;
  for (uint32_t k = begin; k < end; ++k) {
    grow(b.box, items[k].box);
    const Vec3 c = items[k].centroid();
    grow(b.centroids, {c, c});
  }
  return b;
}

// Above this many items the root's two halves are built on two threads.
constexpr uint32_t kParallelItems = 20000;

class BinaryBuilder {
 public:
  explicit BinaryBuilder(std::vector<Item>& items) : items_(items) {}
  std::vector<BinaryNode> nodes;

  // The subtree over items [begin, end), whose bounds are known (the parent's bins give them).
  uint32_t build(uint32_t begin, uint32_t end, const Bounds& bounds, int depth);

 private:
  // Appends another builder's nodes (a subtree built apart), fixing its inner nodes' links.
  void append(const std::vector<BinaryNode>& sub) {
    const uint32_t offset = static_cast<uint32_t>(nodes.size());
    for (BinaryNode n : sub) {
      if (n.count == 0) n.index += offset;
      nodes.push_back(n);
    }
  }
  std::vector<Item>& items_;
};

uint32_t BinaryBuilder::build(uint32_t begin, uint32_t end, const Bounds& bounds, int depth) {
  std::vector<Item>& items = items_;
  const uint32_t index = static_cast<uint32_t>(nodes.size());
  nodes.emplace_back();
  nodes[index].box = bounds.box;
  const ir::Aabb& centroids = bounds.centroids;
  const uint32_t n = end - begin;
  auto make_leaf = [&] {
    nodes[index].index = begin;
    nodes[index].count = n;
    return index;
  };
  if (n <= 1) return make_leaf();

  const Vec3 extent = centroids.hi - centroids.lo;
  const int axis = (extent.x >= extent.y && extent.x >= extent.z) ? 0 : (extent.y >= extent.z ? 1 : 2);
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
    const double scale = kBins / extent[axis];
    for (uint32_t k = begin; k < end; ++k) {
      Item& it = items[k];
      const Vec3 c = it.centroid();
      it.bin = static_cast<uint8_t>(std::min(kBins - 1, static_cast<int>((c[axis] - centroids.lo[axis]) * scale)));
      Bin& b = bins[it.bin];
      grow(b.b.box, it.box);
      grow(b.b.centroids, {c, c});
      ++b.count;
    }
    std::array<double, kBins - 1> left_cost{};
    ir::Aabb acc = empty_box();
    uint32_t count = 0;
    for (int i = 0; i < kBins - 1; ++i) {
      grow(acc, bins[i].b.box);
      count += bins[i].count;
      left_cost[i] = count ? half_area(acc) * count : 0;
    }
    acc = empty_box();
    count = 0;
    double best_cost = 1e300;
    int best_split = -1;
    for (int i = kBins - 1; i > 0; --i) {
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
                               [&](const Item& it) { return it.bin < best_split; });
      mid = static_cast<uint32_t>(m - items.data());
      split_found = mid > begin && mid < end;
      for (int i = 0; i < kBins; ++i) {
        Bounds& side = i < best_split ? left : right;
        grow(side.box, bins[i].b.box);
        grow(side.centroids, bins[i].b.centroids);
      }
    }
  }
  if (!split_found) {
    if (n <= kMaxLeafItems) return make_leaf();
    // All centroids together: split by order along the axis.
    mid = begin + n / 2;
    std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end,
                     [&](const Item& a, const Item& b) { return a.centroid()[axis] < b.centroid()[axis]; });
    left = measure(items, begin, mid);
    right = measure(items, mid, end);
  }
  if (depth >= kMaxDepth) return make_leaf();
  uint32_t second;
  if (depth == 0 && n >= kParallelItems) {
    // The halves own disjoint item ranges: one is built on another thread, then both are
    // appended in depth-first order.
    BinaryBuilder first_half(items), second_half(items);
    first_half.nodes.reserve(2 * (mid - begin));
    second_half.nodes.reserve(2 * (end - mid));
    std::thread worker([&] { first_half.build(begin, mid, left, depth + 1); });
    second_half.build(mid, end, right, depth + 1);
    worker.join();
    nodes.reserve(nodes.size() + first_half.nodes.size() + second_half.nodes.size());
    append(first_half.nodes);
    first_half.nodes = {};
    second = static_cast<uint32_t>(nodes.size());
    append(second_half.nodes);
  } else {
    build(begin, mid, left, depth + 1);
    second = build(mid, end, right, depth + 1);
  }
  nodes[index].index = second;
  nodes[index].count = 0;
  return index;
}

// Collapses binary node `b` (inner) and the levels below it into 4-wide nodes appended to `out`:
// the child with the largest surface is opened until there are four (or only leaves are left).
uint32_t collapse(const std::vector<BinaryNode>& bin, uint32_t b, std::vector<BvhNode4>& out) {
  const uint32_t index = static_cast<uint32_t>(out.size());
  out.emplace_back();
  std::array<uint32_t, 4> kids{};
  int n = 0;
  if (bin[b].count != 0) {
    kids[n++] = b;  // a leaf at the root: one child
  } else {
    kids[n++] = b + 1;
    kids[n++] = bin[b].index;
    while (n < 4) {
      int open = -1;
      for (int c = 0; c < n; ++c)
        if (bin[kids[c]].count == 0 && (open < 0 || half_area(bin[kids[c]].box) > half_area(bin[kids[open]].box)))
          open = c;
      if (open < 0) break;
      const uint32_t k = kids[open];
      kids[open] = k + 1;
      kids[n++] = bin[k].index;
    }
  }
  for (int c = 0; c < 4; ++c) {
    const ir::Aabb box = c < n ? bin[kids[c]].box : ir::Aabb{Vec3(1e300), Vec3(-1e300)};
    for (int a = 0; a < 3; ++a) {
      out[index].bounds[a][c] = box.lo[a];
      out[index].bounds[a + 3][c] = box.hi[a];
    }
    uint32_t child = 0, count = 0;
    if (c < n) {
      const BinaryNode& k = bin[kids[c]];
      if (k.count != 0) {
        child = k.index;
        count = k.count;
      } else {
        child = collapse(bin, kids[c], out);  // may move `out`: index, not a reference
      }
    }
    out[index].child[c] = child;
    out[index].count[c] = count;
  }
  return index;
}

}  // namespace

void Bvh::build(const std::vector<ir::Aabb>& boxes) {
  nodes_.clear();
  order_.clear();
  if (boxes.empty()) return;
  std::vector<Item> items;
  items.reserve(boxes.size());
  for (size_t k = 0; k < boxes.size(); ++k) {
    // A hair of padding, so that rounding never lets a ray slip past the box of a surface it hits.
    ir::Aabb b = boxes[k];
    const Vec3 pad = 1e-9 * (Vec3(1.0) + glm::abs(b.lo) + glm::abs(b.hi));
    b.lo -= pad;
    b.hi += pad;
    items.push_back({b, static_cast<uint32_t>(k), 0});
  }
  BinaryBuilder builder(items);
  if (items.size() < kParallelItems) builder.nodes.reserve(2 * items.size());
  builder.build(0, static_cast<uint32_t>(items.size()), measure(items, 0, static_cast<uint32_t>(items.size())), 0);
  nodes_.reserve(builder.nodes.size() / 2 + 1);
  collapse(builder.nodes, 0, nodes_);
  order_.reserve(items.size());
  for (const Item& it : items) order_.push_back(it.id);
}

}  // namespace povc::trace
