// Fixed-size block pools for the AST's many small nodes. A 25 MB scene makes millions of
// expression nodes: one malloc each, and the page faults of their scattered memory, cost
// more than parsing itself. Blocks come from large chunks (transparent huge pages where the
// kernel allows them) and go back to a free list on delete. Chunks are kept for the process.
#pragma once

#include <cstddef>
#include <vector>

namespace povc::ast {

void* pool_allocate(std::size_t size);
void pool_free(void* p, std::size_t size) noexcept;

// A std allocator on the pools, for the AST's many short lists (a vector's components, an
// object's modifiers): stateless, so lists compare and move like plain std::vectors.
template <typename T>
struct PoolAllocator {
  using value_type = T;
  PoolAllocator() = default;
  template <typename U>
  PoolAllocator(const PoolAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(pool_allocate(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { pool_free(p, n * sizeof(T)); }
  template <typename U>
  bool operator==(const PoolAllocator<U>&) const {
    return true;
  }
};

template <typename T>
using List = std::vector<T, PoolAllocator<T>>;

// Gives a node type pooled operator new/delete (as members, so the type stays an aggregate).
#define POVC_POOLED_NODE                                                                   \
  static void* operator new(std::size_t size) { return ::povc::ast::pool_allocate(size); } \
  static void operator delete(void* p, std::size_t size) noexcept { ::povc::ast::pool_free(p, size); }

}  // namespace povc::ast
