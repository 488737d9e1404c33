// Where the AST's many small nodes live. A 25 MB scene makes millions of expression nodes: one
// malloc each, and the page faults of their scattered memory, cost more than parsing itself.
// Nodes come from size-class pools carved from large chunks (ast/arena.h): the current
// ArenaScope's arena when one is open on the thread, else the thread's own pool, which is kept
// for the process.
#pragma once

#include <cstddef>
#include <vector>

#include "ast/arena.h"

namespace povc::ast {

void* pool_allocate(std::size_t size);
void pool_free(void* p, std::size_t size) noexcept;

// Makes `arena` the target of this thread's pooled nodes, Lists and Optionals (all sizes) until
// the scope closes; scopes nest. A node made in an arena must be destroyed, if at all, while
// that arena is current: outside, its memory would be handed to the thread's pool or the heap.
// The intended use destroys nothing: the arena is released with everything in it.
class ArenaScope {
 public:
  explicit ArenaScope(Arena& arena);
  ~ArenaScope();
  ArenaScope(const ArenaScope&) = delete;
  ArenaScope& operator=(const ArenaScope&) = delete;

  // The arena of the innermost scope open on this thread, or null.
  static Arena* current();

 private:
  Arena* previous_;
};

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
