#include "ast/node_pool.h"

#include <new>

namespace povc::ast {

namespace {

thread_local Arena* scoped = nullptr;

// The thread's own pool for small blocks, outside any scope. Never released: the nodes a thread
// made may outlive it (the parser's workers make the statements the main thread lowers). A
// block freed on another thread joins that thread's free list, which is harmless for blocks of
// one size.
Arena& thread_pool() {
  thread_local Arena* pool = new Arena;
  return *pool;
}

}  // namespace

ArenaScope::ArenaScope(Arena& arena) : previous_(scoped) { scoped = &arena; }

ArenaScope::~ArenaScope() { scoped = previous_; }

Arena* ArenaScope::current() { return scoped; }

void* pool_allocate(std::size_t size) {
  if (scoped) return scoped->allocate(size);
  // A large block outside a scope (a long list) is the heap's, and freed back to it.
  if (size == 0 || size > Arena::kMaxBlock) return ::operator new(size);
  return thread_pool().allocate(size);
}

void pool_free(void* p, std::size_t size) noexcept {
  if (!p) return;
  if (scoped) {
    scoped->free(p, size);
    return;
  }
  if (size == 0 || size > Arena::kMaxBlock) {
    ::operator delete(p);
    return;
  }
  thread_pool().free(p, size);
}

}  // namespace povc::ast
