// A bounding volume hierarchy over the finite objects' world boxes. Built as a binary tree with
// the binned surface area heuristic, then collapsed into an 8-wide tree: each node holds the
// boxes of its children side by side, so one ray meets them all with a handful of vector
// operations. Traversal enters the children nearest first; the others wait on a stack with their
// entry distance, and are dropped once a hit has come closer.
//
// The tree is in single precision, which only ever says "maybe": its boxes are rounded outwards
// and its slab test is conservative (RaySlabs), so a ray that meets an object always enters
// every box around it. The object tests decide, in double; the pictures are the same.
//
// Items are numbered by their position in order(): a leaf covers a run of consecutive positions,
// so the caller lays its objects out in that order and a leaf's objects sit together in memory.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "trace/bvh_node.h"
#include "trace/ir.h"
#include "trace/parallel.h"
#include "trace/ray.h"

namespace povc::trace {

class Bvh {
 public:
  // The deepest a leaf lies in the binary tree (the root at 0). A wide node's children lie at
  // least one binary level below it, so the wide tree is no deeper, and a walk's stack holds at
  // most W - 1 waiting children a level (a typical wide tree is a third as deep).
  static constexpr int kMaxDepth = 60;
  // From this many items up, the build shares its work out (its items' boxes, and the root's
  // two halves) among the threads it is given.
  static constexpr uint32_t kParallelItems = 4096;

  // Item k is bounded by box_of(ids[k]), asked once for each, from the threads of `workers` at
  // once; afterwards item positions p refer to item order()[p].
  void build(const std::function<ir::Aabb(uint32_t)>& box_of, std::span<const uint32_t> ids,
             Workers& workers);

  size_t node_count() const { return nodes_.size(); }
  const std::vector<uint32_t>& order() const { return order_; }

  // Calls visit(position, tmax) for every item in a leaf whose box the ray enters within
  // (tmin, tmax); visit may shrink tmax (closest hit) and returns true to stop (any hit).
  // kOrdered: visit nearer boxes first (what a closest-hit search wants). A ray with a NaN in
  // its origin or direction enters every box, and visits every item once (BvhNode: the walk
  // ends); none of them can be hit by it.
  template <bool kOrdered = true, class Visit>
  void traverse(const Ray& ray, double tmin, double& tmax, uint64_t& box_tests, Visit&& visit) const {
    if (!nodes_.empty()) walk<kOrdered>(nodes_, ray, tmin, tmax, box_tests, visit);
  }

  // Calls visit(position) for every item in a leaf whose box (as the tree holds it, around the
  // item's own) contains p: where a point query need not test every object.
  template <class Visit>
  void items_around(const Vec3& p, Visit&& visit) const {
    if (!nodes_.empty()) gather(nodes_, p, visit);
  }

 private:
  template <bool kOrdered, class Visit>
  static void walk(const std::vector<BvhNode>& nodes, const Ray& ray, double tmin, double& tmax,
                   uint64_t& box_tests, Visit& visit);

  template <class Visit>
  static void gather(const std::vector<BvhNode>& nodes, const Vec3& p, Visit& visit);

  std::vector<BvhNode> nodes_;
  std::vector<uint32_t> order_;
};

template <bool kOrdered, class Visit>
void Bvh::walk(const std::vector<BvhNode>& nodes, const Ray& ray, double tmin, double& tmax,
               uint64_t& box_tests, Visit& visit) {
  constexpr int W = BvhNode::kWidth;
  const RaySlabs r(ray);
  struct Pending {
    uint32_t index, count;  // as a node's child and count
    double enter;
  } stack[(W - 1) * (kMaxDepth + 1)];
  int top = 0;
  Pending current{0, 0, tmin};
  uint64_t nodes_tested = 0;  // counted here, not through box_tests, which visit() may alias
  for (;;) {
    if (current.count != 0) {
      for (uint32_t k = current.index; k < current.index + current.count; ++k)
        if (visit(k, tmax)) {
          box_tests += W * nodes_tested;
          return;
        }
    } else {
      const BvhNode& n = nodes[current.index];
      ++nodes_tested;
      // The children's entry distances, and which of them the ray may enter.
      float enter[W];
      const unsigned hit = slab_test(n, r, tmin, tmax, enter);
      if (hit != 0) {
        auto child = [&](int c) { return Pending{n.child[c], n.count[c], enter[c]}; };
        const int first = __builtin_ctz(hit);
        unsigned rest = hit & (hit - 1);
        if (rest == 0) {
          current = child(first);  // a lone child needs no sorting
          continue;
        }
        if (!kOrdered) {
          // An any-hit search takes the children as they come. Every slot is written and only
          // the entered ones kept: a loop as long as the number entered mispredicts its end.
          for (int c = 0; c < W; ++c) {
            stack[top] = child(c);
            top += (rest >> c) & 1;
          }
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
        // More, nearest first: an insertion sort, the farthest pushed first.
        Pending found[W];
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
        box_tests += W * nodes_tested;
        return;
      }
      current = stack[--top];
      if (current.enter <= tmax) break;
    }
  }
}

template <class Visit>
void Bvh::gather(const std::vector<BvhNode>& nodes, const Vec3& p, Visit& visit) {
  std::vector<uint32_t> pending{0};
  while (!pending.empty()) {
    const BvhNode& n = nodes[pending.back()];
    pending.pop_back();
    for (int c = 0; c < BvhNode::kWidth; ++c) {
      bool in = true;  // an empty slot's box is inverted: no point is in it
      for (int a = 0; a < 3; ++a) in = in && n.bounds[a][c] <= p[a] && p[a] <= n.bounds[a + 3][c];
      if (!in) continue;
      if (n.count[c] == 0)
        pending.push_back(n.child[c]);
      else
        for (uint32_t k = n.child[c]; k < n.child[c] + n.count[c]; ++k) visit(k);
    }
  }
}

}  // namespace povc::trace
