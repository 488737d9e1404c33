// A bounding volume hierarchy over the finite objects' world boxes: built with the binned surface
// area heuristic, stored as a flat array in depth-first order (a node's first child follows it),
// traversed near child first with a slab test on the precomputed inverse direction.
#pragma once

#include <cstdint>
#include <vector>

#include "trace/ir.h"
#include "trace/ray.h"

namespace povc::trace {

struct BvhNode {
  Vec3 lo{0.0}, hi{0.0};
  uint32_t index = 0;  // leaf: first entry in Bvh::items(); inner node: its second child
  uint16_t count = 0;  // number of items in a leaf; 0 for an inner node
  uint16_t axis = 0;   // inner node: the split axis, to visit the nearer child first
};

// The slab test. Written so that a NaN (0 * inf, a ray in a slab's plane) leaves the interval as
// it was instead of poisoning it.
inline bool ray_enters_box(const Vec3& lo, const Vec3& hi, const Vec3& origin, const Vec3& inv_dir,
                           double tmin, double tmax) {
  for (int a = 0; a < 3; ++a) {
    double t0 = (lo[a] - origin[a]) * inv_dir[a];
    double t1 = (hi[a] - origin[a]) * inv_dir[a];
    if (inv_dir[a] < 0) std::swap(t0, t1);
    tmin = t0 > tmin ? t0 : tmin;
    tmax = t1 < tmax ? t1 : tmax;
    if (tmin > tmax) return false;
  }
  return true;
}

class Bvh {
 public:
  // boxes[k] bounds item ids[k].
  void build(const std::vector<ir::Aabb>& boxes, const std::vector<uint32_t>& ids);

  const std::vector<BvhNode>& nodes() const { return nodes_; }
  const std::vector<uint32_t>& items() const { return items_; }

  // Calls visit(item, tmax) for every item in a leaf whose box the ray enters within
  // (tmin, tmax); visit may shrink tmax (closest hit) and returns true to stop (any hit).
  template <class Visit>
  void traverse(const Ray& ray, const Vec3& inv_dir, double tmin, double& tmax, uint64_t& box_tests,
                Visit&& visit) const {
    if (nodes_.empty()) return;
    uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    const bool negative[3] = {inv_dir.x < 0, inv_dir.y < 0, inv_dir.z < 0};
    while (top > 0) {
      const BvhNode& node = nodes_[stack[--top]];
      ++box_tests;
      if (!ray_enters_box(node.lo, node.hi, ray.origin, inv_dir, tmin, tmax)) continue;
      if (node.count > 0) {
        for (uint32_t k = node.index; k < node.index + node.count; ++k)
          if (visit(items_[k], tmax)) return;
        continue;
      }
      const uint32_t first = static_cast<uint32_t>(&node - nodes_.data()) + 1, second = node.index;
      // Push the far child first so the near one is visited first.
      if (negative[node.axis]) {
        stack[top++] = first;
        stack[top++] = second;
      } else {
        stack[top++] = second;
        stack[top++] = first;
      }
    }
  }

 private:
  struct Item {
    ir::Aabb box;
    Vec3 centroid;
    uint32_t id;
  };
  uint32_t build_node(std::vector<Item>& items, uint32_t begin, uint32_t end, int depth);

  std::vector<BvhNode> nodes_;
  std::vector<uint32_t> items_;
};

}  // namespace povc::trace
