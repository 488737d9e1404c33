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
  double bounds[6] = {0, 0, 0, 0, 0, 0};  // lo.x, lo.y, lo.z, hi.x, hi.y, hi.z
  uint32_t index = 0;                     // leaf: first entry in Bvh::items(); inner node: its second child
  uint16_t count = 0;                     // number of items in a leaf; 0 for an inner node
  uint16_t axis = 0;                      // inner node: the split axis
};

// What the slab test needs of a ray, computed once per ray: for each axis the offset into
// BvhNode::bounds of the plane the ray meets first, so the test has no branches.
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

// The slab test: whether the ray meets the box within (tmin, tmax), and where it enters. Written
// so that a NaN (0 * inf, a ray lying in a slab's plane) leaves the interval as it was.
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
  // boxes[k] bounds item ids[k].
  void build(const std::vector<ir::Aabb>& boxes, const std::vector<uint32_t>& ids);

  const std::vector<BvhNode>& nodes() const { return nodes_; }
  const std::vector<uint32_t>& items() const { return items_; }

  // Calls visit(item, tmax) for every item in a leaf whose box the ray enters within
  // (tmin, tmax); visit may shrink tmax (closest hit) and returns true to stop (any hit).
  // Children are tested at their parent and the nearer one is entered first; the farther waits
  // on the stack with its entry distance, and is dropped if a hit has come closer meanwhile.
  template <class Visit>
  void traverse(const Ray& ray, double tmin, double& tmax, uint64_t& box_tests, Visit&& visit) const {
    if (nodes_.empty()) return;
    const RaySlabs slabs(ray);
    double enter;
    ++box_tests;
    if (!ray_enters_box(nodes_[0].bounds, slabs, tmin, tmax, enter)) return;
    struct Pending {
      uint32_t node;
      double enter;
    } stack[64];
    int top = 0;
    uint32_t current = 0;
    for (;;) {
      const BvhNode& node = nodes_[current];
      if (node.count == 0) {
        const uint32_t a = current + 1, b = node.index;
        double ta, tb;
        const bool hit_a = ray_enters_box(nodes_[a].bounds, slabs, tmin, tmax, ta);
        const bool hit_b = ray_enters_box(nodes_[b].bounds, slabs, tmin, tmax, tb);
        box_tests += 2;
        if (hit_a && hit_b) {
          if (tb < ta) {
            stack[top++] = {a, ta};
            current = b;
          } else {
            stack[top++] = {b, tb};
            current = a;
          }
          continue;
        }
        if (hit_a || hit_b) {
          current = hit_a ? a : b;
          continue;
        }
      } else {
        for (uint32_t k = node.index; k < node.index + node.count; ++k)
          if (visit(items_[k], tmax)) return;
      }
      // Next: the nearest waiting node the ray can still reach before its current tmax.
      for (;;) {
        if (top == 0) return;
        const Pending& p = stack[--top];
        if (p.enter <= tmax) {
          current = p.node;
          break;
        }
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
