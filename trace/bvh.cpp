#include "trace/bvh.h"

#include <algorithm>
#include <array>

namespace povc::trace {
namespace {

constexpr int kBins = 16;
constexpr uint32_t kMaxLeafItems = 4;
constexpr int kMaxDepth = 60;  // keeps the traversal stack (64) safe

ir::Aabb empty_box() { return {Vec3(1e300), Vec3(-1e300)}; }
void grow(ir::Aabb& b, const ir::Aabb& o) {
  b.lo = glm::min(b.lo, o.lo);
  b.hi = glm::max(b.hi, o.hi);
}
double half_area(const ir::Aabb& b) {
  const Vec3 e = glm::max(b.hi - b.lo, Vec3(0.0));
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

}  // namespace

void Bvh::build(const std::vector<ir::Aabb>& boxes, const std::vector<uint32_t>& ids) {
  nodes_.clear();
  items_.clear();
  if (ids.empty()) return;
  std::vector<Item> items;
  items.reserve(ids.size());
  for (size_t k = 0; k < ids.size(); ++k) {
    // A hair of padding, so that rounding never lets a ray slip past the box of a surface it hits.
    ir::Aabb b = boxes[k];
    const Vec3 pad = 1e-9 * (Vec3(1.0) + glm::abs(b.lo) + glm::abs(b.hi));
    b.lo -= pad;
    b.hi += pad;
    items.push_back({b, 0.5 * (b.lo + b.hi), ids[k]});
  }
  nodes_.reserve(2 * items.size());
  build_node(items, 0, static_cast<uint32_t>(items.size()), 0);
  items_.reserve(items.size());
  for (const Item& it : items) items_.push_back(it.id);
}

uint32_t Bvh::build_node(std::vector<Item>& items, uint32_t begin, uint32_t end, int depth) {
  const uint32_t index = static_cast<uint32_t>(nodes_.size());
  nodes_.emplace_back();
  ir::Aabb bounds = empty_box(), centroids = empty_box();
  for (uint32_t k = begin; k < end; ++k) {
    grow(bounds, items[k].box);
    grow(centroids, {items[k].centroid, items[k].centroid});
  }
  for (int a = 0; a < 3; ++a) {
    nodes_[index].bounds[a] = bounds.lo[a];
    nodes_[index].bounds[a + 3] = bounds.hi[a];
  }
  const uint32_t n = end - begin;
  auto make_leaf = [&] {
    nodes_[index].index = begin;
    nodes_[index].count = static_cast<uint16_t>(n);
    return index;
  };
  if (n <= 1) return make_leaf();

  const Vec3 extent = centroids.hi - centroids.lo;
  const int axis = (extent.x >= extent.y && extent.x >= extent.z) ? 0 : (extent.y >= extent.z ? 1 : 2);
  uint32_t mid = begin + n / 2;
  bool split_found = false;
  if (extent[axis] > 0) {
    // Binned SAH: cost of a split = (area_left * count_left + area_right * count_right) / area.
    struct Bin {
      ir::Aabb box = empty_box();
      uint32_t count = 0;
    };
    std::array<Bin, kBins> bins;
    const double scale = kBins / extent[axis];
    auto bin_of = [&](const Item& it) {
      return std::min(kBins - 1, static_cast<int>((it.centroid[axis] - centroids.lo[axis]) * scale));
    };
    for (uint32_t k = begin; k < end; ++k) {
      Bin& b = bins[bin_of(items[k])];
      grow(b.box, items[k].box);
      ++b.count;
    }
    std::array<double, kBins - 1> left_cost{};
    ir::Aabb acc = empty_box();
    uint32_t count = 0;
    for (int i = 0; i < kBins - 1; ++i) {
      grow(acc, bins[i].box);
      count += bins[i].count;
      left_cost[i] = count ? half_area(acc) * count : 0;
    }
    acc = empty_box();
    count = 0;
    double best_cost = 1e300;
    int best_split = -1;
    for (int i = kBins - 1; i > 0; --i) {
      grow(acc, bins[i].box);
      count += bins[i].count;
      const double cost = left_cost[i - 1] + (count ? half_area(acc) * count : 0);
      if (count > 0 && count < n && cost < best_cost) {
        best_cost = cost;
        best_split = i;
      }
    }
    const double leaf_cost = half_area(bounds) * n;
    // Traversal is taken to cost about one object test.
    if (n <= kMaxLeafItems && best_cost + half_area(bounds) >= leaf_cost) return make_leaf();
    if (best_split > 0) {
      Item* m = std::partition(items.data() + begin, items.data() + end,
                               [&](const Item& it) { return bin_of(it) < best_split; });
      mid = static_cast<uint32_t>(m - items.data());
      split_found = mid > begin && mid < end;
    }
  }
  if (!split_found) {
    if (n <= kMaxLeafItems) return make_leaf();
    // All centroids together: split by order along the axis.
    mid = begin + n / 2;
    std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end,
                     [&](const Item& a, const Item& b) { return a.centroid[axis] < b.centroid[axis]; });
  }
  if (depth >= kMaxDepth && n <= 0xFFFF) return make_leaf();
  build_node(items, begin, mid, depth + 1);
  const uint32_t second = build_node(items, mid, end, depth + 1);
  nodes_[index].index = second;
  nodes_[index].count = 0;
  nodes_[index].axis = static_cast<uint16_t>(axis);
  return index;
}

}  // namespace povc::trace
